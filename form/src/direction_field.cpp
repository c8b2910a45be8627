#include "hatch/form/direction_field.hpp"

#include "curvature.hpp"
#include "welded_mesh.hpp"

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>

#include <cmath>
#include <complex>

namespace hatch::form {

using detail::Vec3;

namespace {

constexpr double kFallbackWeight = 1e-3; ///< the pull towards the fallback axis
constexpr double kMaxDataWeight = 10.0;  ///< anisotropy beyond this pulls no harder

/// Solves for the smoothest 4-RoSy field (complex 4th powers per welded vertex) near the
/// curvature directions: (s A + M C) z = M C q, A the connection Laplacian
/// (sum over edges of w_ij |z_i - r_ij z_j|^2), M the vertex areas, C the data weights, as
/// a real system of twice the size.
Result<std::vector<std::complex<double>>>
solveCrossField(const detail::WeldedMesh& mesh, const detail::TangentFrames& frames,
                const std::vector<std::complex<double>>& principal, const Vec3& axis,
                double smoothness) {
    const size_t n = mesh.positions.size();
    std::vector<Eigen::Triplet<double>> entries;
    entries.reserve(n * 2 + mesh.edges.size() * 12);
    Eigen::VectorXd rhs = Eigen::VectorXd::Zero(2 * Eigen::Index(n));
    double meanArea = 0;
    for (double a : mesh.areas)
        meanArea += a / double(n);
    const double s = smoothness * smoothness;
    auto add = [&](size_t i, size_t j, std::complex<double> h) { // h at (i, j), Hermitian block
        const auto r = Eigen::Index(2 * i), c = Eigen::Index(2 * j);
        entries.emplace_back(r, c, h.real());
        entries.emplace_back(r, c + 1, -h.imag());
        entries.emplace_back(r + 1, c, h.imag());
        entries.emplace_back(r + 1, c + 1, h.real());
    };
    for (const detail::Edge& e : mesh.edges) {
        const Vec3 d = mesh.positions[e.b] - mesh.positions[e.a];
        const double transport = frames.angleOf(e.a, d) - frames.angleOf(e.b, d);
        const std::complex<double> r = std::polar(1.0, 4.0 * transport); // z_b into a's frame
        const double w = s * e.cotanWeight;
        add(e.a, e.a, w);
        add(e.b, e.b, w);
        add(e.a, e.b, -w * r);
        add(e.b, e.a, -w * std::conj(r));
    }
    for (size_t v = 0; v < n; ++v) {
        const double mass = mesh.areas[v] / meanArea;
        const double anisotropy = std::abs(principal[v]) * mesh.boundingSize;
        const double weight = std::min(anisotropy, kMaxDataWeight);
        std::complex<double> target = 0;
        if (anisotropy > 0)
            target += weight * principal[v] / std::abs(principal[v]);
        const Vec3 projected = axis - mesh.normals[v] * mesh.normals[v].dot(axis);
        double fallback = 0;
        if (projected.norm() > 1e-6) {
            fallback = kFallbackWeight;
            target += fallback * std::polar(1.0, 4.0 * frames.angleOf(uint32_t(v), projected));
        } else {
            fallback = kFallbackWeight; // the axis is the normal: pull towards any direction
            target += fallback;
        }
        add(v, v, mass * (weight + fallback));
        rhs(Eigen::Index(2 * v)) = mass * target.real();
        rhs(Eigen::Index(2 * v + 1)) = mass * target.imag();
    }
    Eigen::SparseMatrix<double> system(2 * Eigen::Index(n), 2 * Eigen::Index(n));
    system.setFromTriplets(entries.begin(), entries.end());
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(system);
    if (solver.info() != Eigen::Success)
        return makeError("computeDirectionField: the cross-field system could not be factorised");
    const Eigen::VectorXd x = solver.solve(rhs);
    if (solver.info() != Eigen::Success || !x.allFinite())
        return makeError("computeDirectionField: the cross-field solve failed");
    std::vector<std::complex<double>> z(n);
    for (size_t v = 0; v < n; ++v)
        z[v] = {x(Eigen::Index(2 * v)), x(Eigen::Index(2 * v + 1))};
    return z;
}

/// A unit tangent of the input vertex's own normal plane closest to `d`.
std::array<float, 3> tangentAt(const Vertex& vertex, const Vec3& d) {
    Vec3 n(vertex.normal[0], vertex.normal[1], vertex.normal[2]);
    n = n.norm() > 0 ? n.normalized() : Vec3::UnitY();
    Vec3 t = d - n * n.dot(d);
    t = t.norm() > 1e-6 ? t.normalized() : detail::anyPerpendicular(n);
    return {float(t.x()), float(t.y()), float(t.z())};
}

} // namespace

Result<DirectionField> computeDirectionField(const MeshData& mesh,
                                             const DirectionFieldOptions& options) {
    if (std::string problem = validateMesh(mesh); !problem.empty())
        return makeError("computeDirectionField: " + problem);
    if (!(options.smoothness > 0) || !std::isfinite(options.smoothness))
        return makeError("computeDirectionField: smoothness must be a finite number above 0");
    const Vec3 axis(options.fallbackAxis[0], options.fallbackAxis[1], options.fallbackAxis[2]);
    if (!axis.allFinite() || axis.norm() == 0)
        return makeError("computeDirectionField: the fallback axis must be finite and non-zero");

    const detail::WeldedMesh welded = detail::weldMesh(mesh);
    const detail::TangentFrames frames = detail::tangentFrames(welded);
    const auto principal = detail::principalCrossValues(welded, frames);
    std::vector<std::complex<double>> field;
    if (!welded.positions.empty()) {
        auto solved = solveCrossField(welded, frames, principal, axis.normalized(),
                                      double(options.smoothness));
        if (!solved)
            return solved.error();
        field = std::move(*solved);
    }

    DirectionField out;
    out.directions.resize(mesh.vertices.size());
    out.anisotropy.assign(mesh.vertices.size(), 0.0f);
    for (size_t v = 0; v < mesh.vertices.size(); ++v) {
        const uint32_t w = welded.weldOf[v];
        Vec3 d = Vec3::Zero();
        if (w != detail::kNotWelded) {
            const double angle = std::abs(field[w]) > 0 ? std::arg(field[w]) / 4.0 : 0.0;
            d = std::cos(angle) * frames.e1[w] + std::sin(angle) * frames.e2[w];
            out.anisotropy[v] = float(std::abs(principal[w]) * welded.boundingSize);
        }
        out.directions[v] = tangentAt(mesh.vertices[v], d);
    }
    return out;
}

} // namespace hatch::form
