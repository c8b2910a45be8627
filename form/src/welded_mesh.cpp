#include "welded_mesh.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <unordered_map>

namespace hatch::form::detail {

namespace {

struct PositionKey {
    uint32_t bits[3];
    bool operator==(const PositionKey& o) const {
        return bits[0] == o.bits[0] && bits[1] == o.bits[1] && bits[2] == o.bits[2];
    }
};

struct PositionHash {
    size_t operator()(const PositionKey& k) const {
        uint64_t h = 1469598103934665603ull;
        for (uint32_t b : k.bits)
            h = (h ^ b) * 1099511628211ull;
        return size_t(h);
    }
};

Vec3 toVec(const float p[3]) {
    return Vec3(p[0], p[1], p[2]);
}

double cotangent(const Vec3& u, const Vec3& v) {
    const double s = u.cross(v).norm();
    return s > 0 ? u.dot(v) / s : 0.0;
}

} // namespace

Vec3 anyPerpendicular(const Vec3& n) {
    const Vec3 axis = std::abs(n.x()) < 0.6   ? Vec3::UnitX()
                      : std::abs(n.y()) < 0.6 ? Vec3::UnitY()
                                              : Vec3::UnitZ();
    return (axis - n * n.dot(axis)).normalized();
}

WeldedMesh weldMesh(const MeshData& mesh) {
    WeldedMesh w;
    const size_t n = mesh.vertices.size();
    std::vector<uint32_t> firstOf(n);
    std::unordered_map<PositionKey, uint32_t, PositionHash> byPosition;
    byPosition.reserve(n);
    std::vector<Vec3> candidates;
    for (size_t v = 0; v < n; ++v) {
        PositionKey key;
        std::memcpy(key.bits, mesh.vertices[v].position, sizeof key.bits);
        auto [it, inserted] = byPosition.emplace(key, uint32_t(candidates.size()));
        if (inserted)
            candidates.push_back(toVec(mesh.vertices[v].position));
        firstOf[v] = it->second;
    }
    Vec3 lo = Vec3::Constant(1e300), hi = Vec3::Constant(-1e300);
    for (const Vec3& p : candidates) {
        lo = lo.cwiseMin(p);
        hi = hi.cwiseMax(p);
    }
    w.boundingSize = candidates.empty() ? 1.0 : std::max((hi - lo).maxCoeff(), 1e-30);
    const double minArea = 1e-14 * w.boundingSize * w.boundingSize;

    // Usable triangles; only their vertices get a welded index.
    std::vector<uint32_t> compact(candidates.size(), kNotWelded);
    for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
        std::array<uint32_t, 3> c{firstOf[mesh.indices[t]], firstOf[mesh.indices[t + 1]],
                                  firstOf[mesh.indices[t + 2]]};
        if (c[0] == c[1] || c[1] == c[2] || c[0] == c[2])
            continue;
        const Vec3 &p0 = candidates[c[0]], &p1 = candidates[c[1]], &p2 = candidates[c[2]];
        if (0.5 * (p1 - p0).cross(p2 - p0).norm() <= minArea)
            continue;
        for (uint32_t& i : c) {
            if (compact[i] == kNotWelded) {
                compact[i] = uint32_t(w.positions.size());
                w.positions.push_back(candidates[i]);
            }
            i = compact[i];
        }
        w.triangles.push_back(c);
    }
    w.weldOf.resize(n);
    for (size_t v = 0; v < n; ++v)
        w.weldOf[v] = compact[firstOf[v]];

    const size_t m = w.positions.size();
    w.normals.assign(m, Vec3::Zero());
    w.areas.assign(m, 0.0);
    std::vector<Edge> halfEdges;
    halfEdges.reserve(w.triangles.size() * 3);
    for (const auto& t : w.triangles) {
        const Vec3 faceNormal =
            (w.positions[t[1]] - w.positions[t[0]]).cross(w.positions[t[2]] - w.positions[t[0]]);
        const double area = 0.5 * faceNormal.norm();
        const Vec3 unit = faceNormal.normalized();
        for (int k = 0; k < 3; ++k) {
            const uint32_t i = t[k], j = t[(k + 1) % 3], o = t[(k + 2) % 3];
            const Vec3 &pi = w.positions[i], &pj = w.positions[j], &po = w.positions[o];
            // The angle at i weights the face normal; the cotangent at o weights edge (i, j).
            const Vec3 a = pj - pi, b = po - pi;
            const double angle = std::atan2(a.cross(b).norm(), a.dot(b));
            w.normals[i] += angle * unit;
            w.areas[i] += area / 3.0;
            const double cot = std::clamp(cotangent(pi - po, pj - po), 0.0, 20.0);
            halfEdges.push_back({std::min(i, j), std::max(i, j), 0.5 * cot});
        }
    }
    for (Vec3& normal : w.normals)
        normal = normal.norm() > 0 ? normal.normalized() : Vec3::UnitY();
    std::sort(halfEdges.begin(), halfEdges.end(),
              [](const Edge& x, const Edge& y) { return x.a != y.a ? x.a < y.a : x.b < y.b; });
    double lengthSum = 0;
    for (const Edge& e : halfEdges) {
        if (!w.edges.empty() && w.edges.back().a == e.a && w.edges.back().b == e.b) {
            w.edges.back().cotanWeight += e.cotanWeight;
            continue;
        }
        w.edges.push_back(e);
        lengthSum += (w.positions[e.b] - w.positions[e.a]).norm();
    }
    // A floor keeps obtuse triangulations connected (a zero weight would split the field).
    for (Edge& e : w.edges)
        e.cotanWeight = std::max(e.cotanWeight, 0.05);
    w.meanEdgeLength = w.edges.empty() ? 1.0 : lengthSum / double(w.edges.size());

    w.ringStart.assign(m + 1, 0);
    for (const Edge& e : w.edges) {
        ++w.ringStart[e.a + 1];
        ++w.ringStart[e.b + 1];
    }
    for (size_t v = 0; v < m; ++v)
        w.ringStart[v + 1] += w.ringStart[v];
    w.ringVertex.resize(w.ringStart[m]);
    std::vector<uint32_t> fill(w.ringStart.begin(), w.ringStart.end() - 1);
    for (const Edge& e : w.edges) {
        w.ringVertex[fill[e.a]++] = e.b;
        w.ringVertex[fill[e.b]++] = e.a;
    }
    return w;
}

} // namespace hatch::form::detail
