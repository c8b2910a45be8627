#include "single_slot_area.hpp"

#include <cmath>

namespace hatch::bench {

namespace {

double triangleArea(const float* a, const float* b, const float* c) {
    const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
    const double v[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
    const double n[3] = {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2],
                         u[0] * v[1] - u[1] * v[0]};
    return 0.5 * std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
}

} // namespace

double singleSlotAreaFraction(const MeshData& mesh) {
    if (mesh.patchCoords.size() != mesh.vertices.size())
        return 0;
    double total = 0, single = 0;
    for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
        const uint32_t i0 = mesh.indices[t], i1 = mesh.indices[t + 1], i2 = mesh.indices[t + 2];
        const double area = triangleArea(mesh.vertices[i0].position, mesh.vertices[i1].position,
                                         mesh.vertices[i2].position);
        total += area;
        if (mesh.patchCoords[i0].weights[1] == 0 && mesh.patchCoords[i1].weights[1] == 0 &&
            mesh.patchCoords[i2].weights[1] == 0)
            single += area;
    }
    return total > 0 ? single / total : 0;
}

} // namespace hatch::bench
