// Lapped patches over a welded mesh: centres a patch spacing apart, each grown by Dijkstra
// over the edges and parameterised by a discrete exponential map (the patch frame carried
// from vertex to vertex, edge vectors expressed in it), aligned with the combed cross field;
// then, by default, re-flattened along the field inside the patch (patch_flattening.hpp), and
// started at the coordinates of the strongest patch already at its centre (phase matching).
#pragma once

#include "welded_mesh.hpp"

#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <vector>

namespace hatch::form::detail {

inline constexpr uint32_t kNoPatch = ~0u;
inline constexpr int kPatchesPerVertex = 4;

/// One patch's value at one vertex.
struct PatchSample {
    uint32_t patch = kNoPatch;
    float weight = 0;                                 ///< splotch weight, 0 … 1
    Eigen::Vector2d coords = Eigen::Vector2d::Zero(); ///< in the patch's parameterisation (lengths)
    Vec3 tangent = Vec3::UnitX(); ///< the patch's x axis carried to this vertex (unit, tangent)
};

/// The strongest patches of a vertex, strongest first (unused entries: kNoPatch).
using VertexPatches = std::array<PatchSample, kPatchesPerVertex>;

struct PatchLayout {
    std::vector<VertexPatches> vertices; ///< per welded vertex
    uint32_t patchCount = 0;
};

struct PatchParameters {
    double spacing = 0.1; ///< between centres, length units
    double cosMaxNormalAngle = 0.5;
    uint32_t seed = 1;
    /// Coordinates by flattenAlongField (gradients along the field) instead of the discrete
    /// exponential map in the centre's direction.
    bool fieldAligned = true;
    /// A patch's coordinates at its centre are those of the strongest patch already there
    /// (random for a component's first patch) instead of a random offset.
    bool matchPhase = true;
};

/// Lays patches over `mesh` until every vertex is covered. `field` holds one unit tangent
/// per welded vertex (any representative of its cross).
/// `confidence` (0 … 1 per welded vertex) says how far field-aligned flattening follows the
/// field there (flattenAlongField).
PatchLayout layPatches(const WeldedMesh& mesh, const std::vector<Vec3>& field,
                       const std::vector<double>& confidence, const PatchParameters& params);

} // namespace hatch::form::detail
