#include "curvature.hpp"

#include <Eigen/Dense>

#include <cmath>

namespace hatch::form::detail {

TangentFrames tangentFrames(const WeldedMesh& mesh) {
    TangentFrames f;
    f.e1.resize(mesh.positions.size());
    f.e2.resize(mesh.positions.size());
    for (size_t v = 0; v < mesh.positions.size(); ++v) {
        f.e1[v] = anyPerpendicular(mesh.normals[v]);
        f.e2[v] = mesh.normals[v].cross(f.e1[v]);
    }
    return f;
}

std::vector<std::complex<double>> principalCrossValues(const WeldedMesh& mesh,
                                                       const TangentFrames& frames) {
    std::vector<std::complex<double>> values(mesh.positions.size());
    for (uint32_t v = 0; v < mesh.positions.size(); ++v) {
        // Unknowns s = (S11, S12, S22); each neighbour gives two equations S de = dn.
        Eigen::Matrix3d normal = Eigen::Matrix3d::Zero();
        Eigen::Vector3d rhs = Eigen::Vector3d::Zero();
        for (uint32_t k = mesh.ringStart[v]; k < mesh.ringStart[v + 1]; ++k) {
            const uint32_t j = mesh.ringVertex[k];
            const Vec3 de = mesh.positions[j] - mesh.positions[v];
            const Vec3 dn = mesh.normals[j] - mesh.normals[v];
            const double weight = 1.0 / std::max(de.squaredNorm(), 1e-300);
            const double ex = de.dot(frames.e1[v]), ey = de.dot(frames.e2[v]);
            const double nx = dn.dot(frames.e1[v]), ny = dn.dot(frames.e2[v]);
            const Eigen::Vector3d row1(ex, ey, 0), row2(0, ex, ey);
            normal += weight * (row1 * row1.transpose() + row2 * row2.transpose());
            rhs += weight * (row1 * nx + row2 * ny);
        }
        if (std::abs(normal.determinant()) < 1e-12 * std::pow(normal.trace() / 3.0, 3.0) ||
            normal.trace() <= 0)
            continue;
        const Eigen::Vector3d s = normal.ldlt().solve(rhs);
        // For S = [[a, b], [b, c]], (a - c) + 2bi has argument 2φ (φ: a principal direction)
        // and modulus k1 - k2; its square over its modulus has argument 4φ, modulus k1 - k2.
        const std::complex<double> twice(s(0) - s(2), 2.0 * s(1));
        const double modulus = std::abs(twice);
        if (std::isfinite(modulus) && modulus > 0)
            values[v] = twice * twice / modulus;
    }
    return values;
}

} // namespace hatch::form::detail
