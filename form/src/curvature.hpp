// Per-vertex shape operators and tangent frames of a welded mesh.
#pragma once

#include "welded_mesh.hpp"

#include <complex>

namespace hatch::form::detail {

/// An orthonormal tangent frame per vertex: e1 and e2 = n × e1.
struct TangentFrames {
    std::vector<Vec3> e1, e2;
    /// The angle of vector `t` in vertex v's frame (its projection onto the tangent plane).
    double angleOf(uint32_t v, const Vec3& t) const {
        return std::atan2(t.dot(e2[v]), t.dot(e1[v]));
    }
};
TangentFrames tangentFrames(const WeldedMesh& mesh);

/// The principal direction of each vertex as a 4-RoSy value: magnitude |k1 - k2| (the
/// anisotropy, in 1 / length), argument 4 × the angle of a principal direction in the vertex's
/// frame. Estimated as the shape operator S (dn ≈ S de over the one-ring, least squares in the
/// tangent plane; Rusinkiewicz, "Estimating Curvatures and Their Derivatives on Triangle
/// Meshes", 2004, fits the same relation per face). 0 where the ring cannot fix S.
std::vector<std::complex<double>> principalCrossValues(const WeldedMesh& mesh,
                                                       const TangentFrames& frames);

} // namespace hatch::form::detail
