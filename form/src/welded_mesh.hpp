// The mesh as the field computations see it: UV-seam duplicates welded by position, degenerate
// triangles dropped, angle-weighted normals, unique edges and one-rings.
#pragma once

#include "hatch/mesh.hpp"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <array>
#include <cstdint>
#include <vector>

namespace hatch::form::detail {

using Vec3 = Eigen::Vector3d;

inline constexpr uint32_t kNotWelded = ~0u;

struct Edge {
    uint32_t a = 0, b = 0;  ///< welded vertices, a < b
    double cotanWeight = 0; ///< half the sum of the cotangents opposite it (clamped, > 0)
};

struct WeldedMesh {
    /// Input vertex → welded vertex (kNotWelded for a vertex in no usable triangle).
    std::vector<uint32_t> weldOf;
    std::vector<Vec3> positions;
    std::vector<std::array<uint32_t, 3>> triangles; ///< non-degenerate, welded indices
    std::vector<Vec3> normals;                      ///< unit, angle-weighted
    std::vector<double> areas;                      ///< a third of the adjacent triangles' area
    std::vector<Edge> edges;
    /// One-rings: the neighbours of vertex v are ringVertex[ringStart[v] .. ringStart[v + 1]).
    std::vector<uint32_t> ringStart, ringVertex;
    double boundingSize = 1; ///< the largest side of the bounding box (> 0)
    double meanEdgeLength = 1;
};

/// Welds `mesh` (validated) by bit-identical positions.
WeldedMesh weldMesh(const MeshData& mesh);

/// A unit vector orthogonal to unit `n`.
Vec3 anyPerpendicular(const Vec3& n);

} // namespace hatch::form::detail
