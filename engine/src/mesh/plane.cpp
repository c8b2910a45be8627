// makePlane: a subdivided square in the XZ plane facing +Y.
#include "hatch/mesh.hpp"

#include <algorithm>

namespace hatch {

MeshData makePlane(uint32_t subdivisions, float size) {
    const uint32_t n = std::max(subdivisions, 1u);
    const float nF = static_cast<float>(n);
    const float half = 0.5f * size;

    MeshData mesh;
    mesh.vertices.reserve(size_t(n + 1) * (n + 1));
    mesh.indices.reserve(6 * size_t(n) * n);

    // Row j runs along +X at v = j / n; v grows towards -Z.
    for (uint32_t j = 0; j <= n; ++j) {
        const float v = static_cast<float>(j) / nF;
        for (uint32_t i = 0; i <= n; ++i) {
            const float u = static_cast<float>(i) / nF;
            mesh.vertices.push_back(Vertex{{-half + size * u, 0.0f, half - size * v},
                                           {0.0f, 1.0f, 0.0f},
                                           {u, v},
                                           {1.0f, 0.0f, 0.0f, 1.0f}});
        }
    }

    auto at = [&](uint32_t i, uint32_t j) { return j * (n + 1) + i; };
    for (uint32_t j = 0; j < n; ++j) {
        for (uint32_t i = 0; i < n; ++i) {
            mesh.indices.insert(mesh.indices.end(), {at(i, j), at(i + 1, j), at(i + 1, j + 1)});
            mesh.indices.insert(mesh.indices.end(), {at(i, j), at(i + 1, j + 1), at(i, j + 1)});
        }
    }
    return mesh;
}

} // namespace hatch
