// A smooth cross field (4-RoSy) over a mesh that follows its principal curvature directions:
// the directions pen-and-ink strokes follow to show a surface's form (Praun et al., "Real-Time
// Hatching", 2001, §4; docs/form_mapping.md).
//
// The method: normals and a per-vertex shape operator (second fundamental form) estimated from
// the welded mesh's one-rings, its principal direction written as a complex number to the 4th
// power (so d, -d, n×d and -n×d are one value), then the smoothest field that stays close to
// those directions where the surface is anisotropic: one sparse linear solve with a
// connection-aware Laplacian (Knöppel, Crane, Pinkall, Schröder, "Globally Optimal Direction
// Fields", 2013). Flat or umbilic regions carry no curvature direction; smoothness fills them.
#pragma once

#include "hatch/mesh.hpp"
#include "hatch/result.hpp"

#include <array>
#include <vector>

namespace hatch::form {

struct DirectionFieldOptions {
    /// How far the field is smoothed, as a diffusion length in the mesh's mean edge lengths:
    /// about the distance over which noisy curvature directions are averaged. Larger values
    /// give a smoother field that follows the curvature less closely. > 0; default 4.
    float smoothness = 4.0f;
    /// Where the surface is not anisotropic (flat, spherical), the field leans towards the
    /// projection of this object-space axis onto the tangent plane, with a tiny weight, so
    /// that such regions get a definite, consistent field. Need not be unit; non-zero.
    std::array<float, 3> fallbackAxis = {0.0f, 1.0f, 0.0f};
};

struct DirectionField {
    /// One unit tangent vector per vertex of the input mesh, orthogonal to the vertex normal:
    /// one representative of a cross field (d, -d, n×d and -n×d are the same field value).
    std::vector<std::array<float, 3>> directions;
    /// Per vertex: how anisotropic the surface is there, |k1 - k2| times the mesh's bounding
    /// size (0 on planes and spheres): how strongly curvature, not smoothness, set the field.
    std::vector<float> anisotropy;
};

/// The cross field of `mesh`, from positions and indices only (the bind pose of a skinned
/// mesh): normals are recomputed; vertices with bit-identical positions (UV-seam duplicates)
/// are welded into one, so the field is continuous across seams. Handles boundaries, several
/// components, degenerate triangles (ignored) and vertices in no triangle (any tangent).
/// Errors (InvalidArgument): a mesh that fails validateMesh, or options out of range.
hatch::Result<DirectionField> computeDirectionField(const hatch::MeshData& mesh,
                                                    const DirectionFieldOptions& options = {});

} // namespace hatch::form
