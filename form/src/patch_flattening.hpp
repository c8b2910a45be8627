// Field-aligned flattening of one lapped patch: coordinates (u, v) whose gradients follow the
// cross field instead of one direction carried from the centre, so that the strokes drawn
// along u curve with the field inside the patch (docs/form_mapping.md).
//
// Per vertex the field's branch nearest the patch frame carried there (of d, n × d, -d,
// -n × d) is chosen, blended with that frame by the field's confidence; per edge (i, j) inside the
// patch the target difference is the edge vector in the frame of the two branches' mean (unit
// length: unit scale); (u, v) minimise Σ (u_j - u_i - target)² over the patch's edges, pinned at
// the centre, one sparse Cholesky (Eigen's SimplicialLDLT) per patch for both coordinates.
#pragma once

#include "welded_mesh.hpp"

#include <Eigen/Core>

#include <span>
#include <vector>

namespace hatch::form::detail {

struct FlattenedPatch {
    std::vector<Eigen::Vector2d> coords; ///< per member
    std::vector<Vec3> axis;              ///< per member: the chosen field branch (u's direction)
};

/// Flattens the patch made of `members` (welded vertices, connected through the mesh's edges;
/// members[0] is the centre, which gets `centreCoords`). `carriedX[v]` is the patch frame
/// carried to welded vertex v; `field[v]` one representative of v's cross; `confidence[v]`
/// (0 … 1) how far the axis there follows the field rather than the carried frame: where the
/// surface has no clear curvature direction (a sphere, a plane) the field is only smoothness
/// and the fallback axis, and following it would bend the strokes for nothing. `scratch` has one
/// entry per welded vertex, all ~0u, and is left so. Falls back to nothing: on a solver
/// failure the result is empty and the caller keeps its own coordinates.
FlattenedPatch flattenAlongField(const WeldedMesh& mesh, const std::vector<Vec3>& field,
                                 const std::vector<double>& confidence,
                                 std::span<const uint32_t> members,
                                 const std::vector<Vec3>& carriedX,
                                 const Eigen::Vector2d& centreCoords,
                                 std::vector<uint32_t>& scratch);

} // namespace hatch::form::detail
