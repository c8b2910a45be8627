// makeTorus: a torus around the Y axis with duplicated seams in both directions.
#include "hatch/mesh.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace hatch {

MeshData makeTorus(uint32_t majorSegments, uint32_t minorSegments, float majorRadius,
                   float minorRadius) {
    const uint32_t major = std::max(majorSegments, 3u);
    const uint32_t minor = std::max(minorSegments, 3u);
    const float twoPi = 2.0f * std::numbers::pi_v<float>;
    const float majorF = static_cast<float>(major);
    const float minorF = static_cast<float>(minor);

    // u runs 0…uTurns around the core circle, the whole number of turns nearest to
    // majorRadius / minorRadius, so texels are about square along the tube's core.
    const float uTurns = std::max(1.0f, std::round(majorRadius / std::max(minorRadius, 1e-6f)));

    MeshData mesh;
    mesh.vertices.reserve(size_t(major + 1) * (minor + 1));
    mesh.indices.reserve(6 * size_t(major) * minor);

    for (uint32_t i = 0; i <= major; ++i) {
        // Taking the angles modulo the segment count makes the seams bit-identical.
        const float phi = twoPi * static_cast<float>(i % major) / majorF;
        const float radialX = std::cos(phi);
        const float radialZ = -std::sin(phi);
        const float u = uTurns * static_cast<float>(i) / majorF;
        for (uint32_t j = 0; j <= minor; ++j) {
            const float theta = twoPi * static_cast<float>(j % minor) / minorF;
            const float out = std::cos(theta);
            const float up = std::sin(theta);
            const float nx = out * radialX;
            const float nz = out * radialZ;
            mesh.vertices.push_back(Vertex{
                {majorRadius * radialX + minorRadius * nx, minorRadius * up,
                 majorRadius * radialZ + minorRadius * nz},
                {nx, up, nz},
                {u, static_cast<float>(j) / minorF},
                {radialZ, 0.0f, -radialX, 1.0f}, // d(position)/du, normalised
            });
        }
    }

    auto at = [&](uint32_t i, uint32_t j) { return i * (minor + 1) + j; };
    for (uint32_t i = 0; i < major; ++i) {
        for (uint32_t j = 0; j < minor; ++j) {
            mesh.indices.insert(mesh.indices.end(), {at(i, j), at(i + 1, j), at(i + 1, j + 1)});
            mesh.indices.insert(mesh.indices.end(), {at(i, j), at(i + 1, j + 1), at(i, j + 1)});
        }
    }
    return mesh;
}

} // namespace hatch
