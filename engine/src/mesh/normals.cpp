// computeNormals, computeTangents, triangleCount and validateMesh.
#include "hatch/mesh.hpp"
#include "mesh/skin.hpp"
#include "mesh/vec3.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <unordered_map>

namespace hatch {
namespace {

using detail::Vec3;

Vec3 load(const float (&v)[3]) {
    return {v[0], v[1], v[2]};
}
void store(Vec3 a, float* out) {
    out[0] = static_cast<float>(a.x);
    out[1] = static_cast<float>(a.y);
    out[2] = static_cast<float>(a.z);
}

bool validTriangle(const MeshData& mesh, size_t first) {
    const size_t n = mesh.vertices.size();
    return mesh.indices[first] < n && mesh.indices[first + 1] < n && mesh.indices[first + 2] < n;
}

/// For every vertex, the index of the first vertex with a bit-identical position (-0 == +0).
std::vector<uint32_t> weldByPosition(const std::vector<Vertex>& vertices) {
    struct Key {
        uint32_t bits[3];
        bool operator==(const Key& o) const {
            return bits[0] == o.bits[0] && bits[1] == o.bits[1] && bits[2] == o.bits[2];
        }
    };
    struct KeyHash {
        size_t operator()(const Key& k) const {
            uint64_t h = 1469598103934665603ull;
            for (uint32_t b : k.bits)
                h = (h ^ b) * 1099511628211ull;
            return static_cast<size_t>(h);
        }
    };
    std::unordered_map<Key, uint32_t, KeyHash> first;
    first.reserve(vertices.size());
    std::vector<uint32_t> representative(vertices.size());
    for (size_t v = 0; v < vertices.size(); ++v) {
        Key key{};
        for (int c = 0; c < 3; ++c) {
            const float value = vertices[v].position[c] == 0.0f ? 0.0f : vertices[v].position[c];
            std::memcpy(&key.bits[c], &value, sizeof(float));
        }
        representative[v] = first.try_emplace(key, static_cast<uint32_t>(v)).first->second;
    }
    return representative;
}

Vec3 anyPerpendicular(Vec3 n) {
    const Vec3 axis = std::abs(n.x) < 0.9 ? Vec3{1.0, 0.0, 0.0} : Vec3{0.0, 1.0, 0.0};
    const Vec3 t = cross(n, axis);
    const double len = length(t);
    return len > 0.0 ? (1.0 / len) * t : Vec3{1.0, 0.0, 0.0};
}

bool finite(const float* v, int count) {
    for (int i = 0; i < count; ++i)
        if (!std::isfinite(v[i]))
            return false;
    return true;
}

} // namespace

size_t triangleCount(const MeshData& mesh) {
    return mesh.indices.size() / 3;
}

void computeNormals(MeshData& mesh) {
    const std::vector<uint32_t> rep = weldByPosition(mesh.vertices);
    std::vector<Vec3> sum(mesh.vertices.size(), Vec3{0.0, 0.0, 0.0});
    for (size_t f = 0; f + 2 < mesh.indices.size(); f += 3) {
        if (!validTriangle(mesh, f))
            continue;
        const uint32_t* idx = &mesh.indices[f];
        const Vec3 p[3] = {load(mesh.vertices[idx[0]].position),
                           load(mesh.vertices[idx[1]].position),
                           load(mesh.vertices[idx[2]].position)};
        const Vec3 face = cross(p[1] - p[0], p[2] - p[0]);
        const double faceLength = length(face);
        if (!(faceLength > 0.0) || !std::isfinite(faceLength))
            continue;
        const Vec3 unitFace = (1.0 / faceLength) * face;
        for (int c = 0; c < 3; ++c) {
            // Weighted by the face's angle at this corner.
            const Vec3 e1 = p[(c + 1) % 3] - p[c];
            const Vec3 e2 = p[(c + 2) % 3] - p[c];
            const double angle = std::atan2(length(cross(e1, e2)), dot(e1, e2));
            sum[rep[idx[c]]] = sum[rep[idx[c]]] + angle * unitFace;
        }
    }
    for (size_t v = 0; v < mesh.vertices.size(); ++v) {
        const Vec3 s = sum[rep[v]];
        const double len = length(s);
        const Vec3 n = len > 0.0 && std::isfinite(len) ? (1.0 / len) * s : Vec3{0.0, 1.0, 0.0};
        store(n, mesh.vertices[v].normal);
    }
}

void computeTangents(MeshData& mesh) {
    std::vector<Vec3> uSum(mesh.vertices.size(), Vec3{0.0, 0.0, 0.0});
    std::vector<Vec3> vSum(mesh.vertices.size(), Vec3{0.0, 0.0, 0.0});
    for (size_t f = 0; mesh.hasUvs && f + 2 < mesh.indices.size(); f += 3) {
        if (!validTriangle(mesh, f))
            continue;
        const Vertex& a = mesh.vertices[mesh.indices[f]];
        const Vertex& b = mesh.vertices[mesh.indices[f + 1]];
        const Vertex& c = mesh.vertices[mesh.indices[f + 2]];
        const Vec3 e1 = load(b.position) - load(a.position);
        const Vec3 e2 = load(c.position) - load(a.position);
        const double du1 = double(b.uv[0]) - a.uv[0], dv1 = double(b.uv[1]) - a.uv[1];
        const double du2 = double(c.uv[0]) - a.uv[0], dv2 = double(c.uv[1]) - a.uv[1];
        const double det = du1 * dv2 - du2 * dv1;
        if (det == 0.0 || !std::isfinite(det))
            continue;
        // dP/du and dP/dv times |det|: weighted by uv area, and no division blows up.
        const double sign = det > 0.0 ? 1.0 : -1.0;
        const Vec3 dPdu = sign * (dv2 * e1 - dv1 * e2);
        const Vec3 dPdv = sign * (du1 * e2 - du2 * e1);
        for (uint32_t corner : {mesh.indices[f], mesh.indices[f + 1], mesh.indices[f + 2]}) {
            uSum[corner] = uSum[corner] + dPdu;
            vSum[corner] = vSum[corner] + dPdv;
        }
    }
    for (size_t v = 0; v < mesh.vertices.size(); ++v) {
        Vertex& vertex = mesh.vertices[v];
        const Vec3 n = load(vertex.normal);
        const Vec3 t = uSum[v] - dot(n, uSum[v]) * n;
        const double len = length(t);
        const bool usable = len > 1e-6 * length(uSum[v]) && len > 0.0 && std::isfinite(len);
        const Vec3 tangent = usable ? (1.0 / len) * t : anyPerpendicular(n);
        store(tangent, vertex.tangent);
        vertex.tangent[3] = usable && dot(cross(n, tangent), vSum[v]) < 0.0 ? -1.0f : 1.0f;
    }
}

namespace {

std::string validateColors(const MeshData& mesh) {
    if (mesh.colors.empty() || mesh.colors.size() == mesh.vertices.size())
        return {};
    return "colors has " + std::to_string(mesh.colors.size()) + " entries for " +
           std::to_string(mesh.vertices.size()) + " vertices";
}

std::string validatePatchCoords(const MeshData& mesh) {
    if (mesh.patchCoords.empty())
        return {};
    if (mesh.patchCoords.size() != mesh.vertices.size())
        return "patchCoords has " + std::to_string(mesh.patchCoords.size()) + " entries for " +
               std::to_string(mesh.vertices.size()) + " vertices";
    for (size_t v = 0; v < mesh.patchCoords.size(); ++v) {
        const VertexPatchCoords& p = mesh.patchCoords[v];
        const bool finite =
            std::all_of(p.coords, p.coords + 4, [](float x) { return std::isfinite(x); }) &&
            std::isfinite(p.weights[0]) && std::isfinite(p.weights[1]);
        if (!finite)
            return "vertex " + std::to_string(v) + " has non-finite patch coordinates";
        if (p.weights[0] < 0 || p.weights[1] < 0 || p.weights[0] + p.weights[1] <= 0)
            return "vertex " + std::to_string(v) + " has patch weights that are negative or both 0";
    }
    return {};
}

} // namespace

std::string validateMesh(const MeshData& mesh) {
    if (mesh.vertices.empty() || mesh.indices.empty())
        return "empty mesh: " + std::to_string(mesh.vertices.size()) + " vertices, " +
               std::to_string(mesh.indices.size()) + " indices";
    if (mesh.indices.size() % 3 != 0)
        return "index count " + std::to_string(mesh.indices.size()) + " is not a multiple of 3";
    for (size_t i = 0; i < mesh.indices.size(); ++i)
        if (mesh.indices[i] >= mesh.vertices.size())
            return "index " + std::to_string(i) + " is " + std::to_string(mesh.indices[i]) +
                   ", out of range for " + std::to_string(mesh.vertices.size()) + " vertices";
    auto problem = [](size_t v, const std::string& what) {
        return "vertex " + std::to_string(v) + " has " + what;
    };
    for (size_t v = 0; v < mesh.vertices.size(); ++v) {
        const Vertex& vertex = mesh.vertices[v];
        if (!finite(vertex.position, 3))
            return problem(v, "a non-finite position");
        if (!finite(vertex.normal, 3))
            return problem(v, "a non-finite normal");
        if (mesh.hasUvs && !finite(vertex.uv, 2))
            return problem(v, "a non-finite uv");
        const double len = length(load(vertex.normal));
        if (std::abs(len - 1.0) > 1e-3)
            return problem(v, "a normal of length " + std::to_string(len) + " (not unit)");
    }
    if (std::string skin = detail::validateSkin(mesh); !skin.empty())
        return skin;
    if (std::string colors = validateColors(mesh); !colors.empty())
        return colors;
    return validatePatchCoords(mesh);
}

} // namespace hatch
