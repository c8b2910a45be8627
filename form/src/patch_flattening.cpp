// flattenAlongField: one small least-squares solve per patch.
#include "patch_flattening.hpp"

#include <Eigen/Geometry>
#include <Eigen/SparseCholesky>

#include <algorithm>

namespace hatch::form::detail {

namespace {

constexpr uint32_t kOutside = ~0u;

/// Of d, n × d, -d and -n × d (d projected into the tangent plane of unit n), the one nearest
/// `reference`.
Vec3 nearestBranch(const Vec3& d, const Vec3& n, const Vec3& reference) {
    Vec3 t = d - n * n.dot(d);
    if (t.norm() < 1e-9)
        return reference;
    t.normalize();
    const Vec3 candidates[4] = {t, n.cross(t), -t, -n.cross(t)};
    int best = 0;
    for (int k = 1; k < 4; ++k)
        if (candidates[k].dot(reference) > candidates[best].dot(reference))
            best = k;
    return candidates[best];
}

} // namespace

FlattenedPatch flattenAlongField(const WeldedMesh& mesh, const std::vector<Vec3>& field,
                                 const std::vector<double>& confidence,
                                 std::span<const uint32_t> members,
                                 const std::vector<Vec3>& carriedX,
                                 const Eigen::Vector2d& centreCoords,
                                 std::vector<uint32_t>& scratch) {
    FlattenedPatch result;
    const size_t count = members.size();
    if (count < 2)
        return result;
    for (size_t k = 0; k < count; ++k)
        scratch[members[k]] = uint32_t(k);
    result.axis.resize(count);
    for (size_t k = 0; k < count; ++k) {
        const uint32_t v = members[k];
        const Vec3 branch = nearestBranch(field[v], mesh.normals[v], carriedX[v]);
        const double c = std::clamp(confidence[v], 0.0, 1.0);
        result.axis[k] = ((1 - c) * carriedX[v] + c * branch).normalized(); // within 45°
    }

    std::vector<Eigen::Triplet<double>> entries;
    entries.reserve(count * 7);
    Eigen::MatrixX2d rhs = Eigen::MatrixX2d::Zero(Eigen::Index(count), 2);
    std::vector<double> diagonal(count, 0.0);
    for (size_t i = 0; i < count; ++i) {
        const uint32_t vi = members[i];
        for (uint32_t r = mesh.ringStart[vi]; r < mesh.ringStart[vi + 1]; ++r) {
            const uint32_t vj = mesh.ringVertex[r];
            const uint32_t j = scratch[vj];
            if (j == kOutside || j <= i)
                continue; // outside the patch, or seen from the other end
            const Vec3 n = (mesh.normals[vi] + mesh.normals[vj]).normalized();
            Vec3 x = result.axis[i] + result.axis[j];
            x -= n * n.dot(x);
            if (x.norm() < 1e-6)
                continue; // opposite branches (a singularity between them): no target
            x.normalize();
            const Vec3 e = mesh.positions[vj] - mesh.positions[vi];
            const Eigen::Vector2d target(e.dot(x), e.dot(n.cross(x)));
            // Σ (u_j - u_i - target)²: one Laplacian entry per edge.
            entries.emplace_back(Eigen::Index(i), Eigen::Index(j), -1.0);
            entries.emplace_back(Eigen::Index(j), Eigen::Index(i), -1.0);
            diagonal[i] += 1;
            diagonal[j] += 1;
            rhs.row(Eigen::Index(j)) += target.transpose();
            rhs.row(Eigen::Index(i)) -= target.transpose();
        }
    }
    for (size_t k = 0; k < count; ++k)
        scratch[members[k]] = kOutside;
    // The pin: a stiff spring at the centre (members[0]); every other vertex is reached
    // through edges, since the patch grew along them.
    const double pin = 1e3;
    diagonal[0] += pin; // at 0: the offset is added after the solve (better conditioned)
    for (size_t k = 0; k < count; ++k)
        entries.emplace_back(Eigen::Index(k), Eigen::Index(k), diagonal[k]);
    const auto size = Eigen::Index(count);
    Eigen::SparseMatrix<double> system(size, size);
    system.setFromTriplets(entries.begin(), entries.end());
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(system);
    if (solver.info() != Eigen::Success)
        return {};
    const Eigen::MatrixX2d solution = solver.solve(rhs);
    if (solver.info() != Eigen::Success || !solution.allFinite())
        return {};
    result.coords.resize(count);
    for (size_t k = 0; k < count; ++k)
        result.coords[k] = centreCoords + solution.row(Eigen::Index(k)).transpose();
    return result;
}

} // namespace hatch::form::detail
