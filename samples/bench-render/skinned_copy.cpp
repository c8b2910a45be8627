#include "skinned_copy.hpp"

#include <algorithm>
#include <cmath>

namespace hatch::bench {

MeshData withJointChain(const MeshData& mesh, uint32_t joints) {
    MeshData out = mesh;
    joints = std::clamp(joints, 2u, kMaxJointsPerMesh);
    float lo = mesh.vertices.empty() ? 0.0f : mesh.vertices[0].position[0], hi = lo;
    for (const Vertex& v : mesh.vertices) {
        lo = std::min(lo, v.position[0]);
        hi = std::max(hi, v.position[0]);
    }
    const float span = std::max(hi - lo, 1e-6f);
    out.jointCount = joints;
    out.skin.clear();
    out.skin.reserve(mesh.vertices.size());
    for (const Vertex& v : mesh.vertices) {
        const float at = (v.position[0] - lo) / span * float(joints - 1);
        const uint32_t first = std::min(uint32_t(at), joints - 2);
        const float t = std::clamp(at - float(first), 0.0f, 1.0f);
        VertexSkin s;
        s.joints[0] = uint16_t(first);
        s.joints[1] = uint16_t(first + 1);
        s.joints[2] = uint16_t(std::min(first + 2, joints - 1));
        s.joints[3] = uint16_t(first == 0 ? 0 : first - 1);
        s.weights[0] = 1 - t;
        s.weights[1] = t;
        s.weights[2] = 0;
        s.weights[3] = 0;
        out.skin.push_back(s);
    }
    return out;
}

std::vector<float> chainPalette(uint32_t joints, float degrees) {
    std::vector<float> palette;
    palette.reserve(size_t(joints) * 16);
    for (uint32_t j = 0; j < joints; ++j) {
        const float a = (float(j) - float(joints - 1) / 2) * degrees * 3.14159265f / 180.0f;
        const float c = std::cos(a), s = std::sin(a);
        const float m[16] = {c, 0, -s, 0, 0, 1, 0, 0, s, 0, c, 0, 0, 0, 0, 1};
        palette.insert(palette.end(), m, m + 16);
    }
    return palette;
}

} // namespace hatch::bench
