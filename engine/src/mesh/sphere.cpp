// makeSphere: a UV sphere with a duplicated u seam and one vertex per pole triangle; u runs
// 0…2 around so texels are square at the equator (the circumference is twice the meridian).
#include "hatch/mesh.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace hatch {
namespace {

Vertex sphereVertex(float radius, float phi, float theta, float u, float v) {
    // theta is the angle from the south pole; phi grows from +X towards -Z.
    const float ring = std::sin(theta);
    const float cosPhi = std::cos(phi);
    const float sinPhi = std::sin(phi);
    const float nx = ring * cosPhi;
    const float ny = -std::cos(theta);
    const float nz = -ring * sinPhi;
    return Vertex{{radius * nx, radius * ny, radius * nz},
                  {nx, ny, nz},
                  {u, v},
                  {-sinPhi, 0.0f, -cosPhi, 1.0f}};
}

Vertex poleVertex(float radius, float phi, float u, bool north) {
    const float y = north ? 1.0f : -1.0f;
    return Vertex{{0.0f, radius * y, 0.0f},
                  {0.0f, y, 0.0f},
                  {u, north ? 1.0f : 0.0f},
                  {-std::sin(phi), 0.0f, -std::cos(phi), 1.0f}};
}

} // namespace

MeshData makeSphere(uint32_t longitudeSegments, uint32_t latitudeSegments, float radius) {
    const uint32_t lon = std::max(longitudeSegments, 3u);
    const uint32_t lat = std::max(latitudeSegments, 2u);
    const float twoPi = 2.0f * std::numbers::pi_v<float>;
    const float pi = std::numbers::pi_v<float>;
    const float lonF = static_cast<float>(lon);
    const float latF = static_cast<float>(lat);

    MeshData mesh;
    mesh.vertices.reserve(size_t(lat - 1) * (lon + 1) + 2 * size_t(lon));
    mesh.indices.reserve(6 * size_t(lon) * (lat - 1));

    // Vertices: south pole fan, then rings 1 .. lat-1 (each lon+1 wide), then north pole fan.
    for (uint32_t i = 0; i < lon; ++i) {
        const float u = (static_cast<float>(i) + 0.5f) / lonF;
        mesh.vertices.push_back(poleVertex(radius, twoPi * u, 2.0f * u, false));
    }
    const uint32_t firstRing = lon;
    for (uint32_t j = 1; j < lat; ++j) {
        const float v = static_cast<float>(j) / latF;
        for (uint32_t i = 0; i <= lon; ++i) {
            // i % lon makes the seam column bit-identical to the first one.
            const float phi = twoPi * static_cast<float>(i % lon) / lonF;
            mesh.vertices.push_back(
                sphereVertex(radius, phi, pi * v, 2.0f * static_cast<float>(i) / lonF, v));
        }
    }
    const uint32_t northPole = static_cast<uint32_t>(mesh.vertices.size());
    for (uint32_t i = 0; i < lon; ++i) {
        const float u = (static_cast<float>(i) + 0.5f) / lonF;
        mesh.vertices.push_back(poleVertex(radius, twoPi * u, 2.0f * u, true));
    }

    auto ring = [&](uint32_t j, uint32_t i) { return firstRing + (j - 1) * (lon + 1) + i; };
    auto triangle = [&](uint32_t a, uint32_t b, uint32_t c) {
        mesh.indices.insert(mesh.indices.end(), {a, b, c});
    };
    for (uint32_t i = 0; i < lon; ++i)
        triangle(i, ring(1, i + 1), ring(1, i));
    for (uint32_t j = 1; j + 1 < lat; ++j) {
        for (uint32_t i = 0; i < lon; ++i) {
            triangle(ring(j, i), ring(j, i + 1), ring(j + 1, i + 1));
            triangle(ring(j, i), ring(j + 1, i + 1), ring(j + 1, i));
        }
    }
    for (uint32_t i = 0; i < lon; ++i)
        triangle(ring(lat - 1, i), ring(lat - 1, i + 1), northPole + i);
    return mesh;
}

} // namespace hatch
