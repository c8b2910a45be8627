// The stroke parameterisation that TextureMapping::Field draws: lapped patches (Praun,
// Finkelstein, Hoppe, "Lapped Textures", 2000) laid over the surface, each flattened along the
// combed cross field and started at its neighbour's phase, blended by splotch weights
// (docs/form_mapping.md).
#pragma once

#include "hatch/form/direction_field.hpp"
#include "hatch/mesh.hpp"
#include "hatch/result.hpp"

#include <cstdint>
#include <vector>

namespace hatch::form {

/// The largest single-slot share whose dropped slot cannot change an 8-bit channel by more than
/// one level: StrokeMappingOptions::singleSlotShare's recommended value where it is on.
inline constexpr float kSingleSlotShareInvisible = 1.0f / 512.0f;

struct StrokeMappingOptions {
    DirectionFieldOptions field;
    /// The distance between patch centres as a fraction of the mesh's bounding size (the
    /// largest side of its bounding box); each patch reaches twice as far, so neighbours
    /// overlap. Patches should be smaller than the surface's radius of curvature; the stroke
    /// density itself is Material::tiling's business. In (0, 1]; default 0.1.
    float patchSpacing = 0.1f;
    /// A patch stops growing where the surface normal turns further than this from the
    /// normal at its centre (degrees, in (0, 90)); its weight fades out before that.
    float maxNormalAngleDegrees = 60.0f;
    /// Seeds the patches' random offsets.
    uint32_t seed = 1;
    /// A triangle where one slot's blend share (w^16 / (w1^16 + w2^16), the fragment shader's
    /// blend) stays below this at all three corners, and so everywhere on it, draws with the
    /// other slot alone: its second slot's weights are stored as exactly 0 and the renderer
    /// takes one TAM lookup there instead of two. The image changes by less than this share
    /// of the hatching contrast (kSingleSlotShareInvisible, 1/512: under half an 8-bit level).
    /// 0 (default) keeps two slots on every triangle that has two patches: on lavapipe the
    /// one-lookup branch measured slower than two lookups (docs/form_mapping.md), so it is
    /// opt-in until a GPU measures it. In [0, 0.5).
    float singleSlotShare = 0.0f;
    /// true (default): each patch's coordinates are flattened along the cross field (their
    /// gradients follow the field's branch nearest the patch's frame, at unit scale, by one
    /// small least-squares solve per patch), so strokes curve with the field inside a patch.
    /// false: the discrete exponential map in the direction of the field at the patch centre
    /// (straight strokes per patch; the mapping before field-aligned patches).
    bool fieldAlignedPatches = true;
    /// true (default): a new patch's coordinates start, at its centre, at those of the
    /// strongest patch already covering it, so that its strokes continue that patch's across
    /// the join (the first patch of each connected part gets a random offset). false: every
    /// patch gets a random offset (strokes start at a random phase at every join).
    bool phaseMatchedPatches = true;
};

struct StrokeMapping {
    /// The input mesh with MeshData::patchCoords filled. Vertices are split where the
    /// triangles around them use different patches (the two slots are per triangle), so it
    /// may have more vertices; every other vertex attribute and the skin are copied.
    MeshData mesh;
    /// For each vertex of `mesh`, the input vertex it was copied from.
    std::vector<uint32_t> sourceVertex;
    /// The cross field of the input mesh.
    DirectionField field;
    uint32_t patchCount = 0;
    /// Triangles drawn with one slot (the second slot's weight exactly 0 at every corner):
    /// those with a single patch and those where the second's share is below
    /// StrokeMappingOptions::singleSlotShare.
    size_t singleSlotTriangles = 0;
};

/// Computes the field and the lapped patches of `mesh` (positions and indices; the bind pose
/// of a skinned mesh). The second slot's weight is exactly 0 at a vertex of a single-slot
/// triangle and positive at every vertex of a two-slot triangle, so any corner tells which a
/// triangle is (the renderer reads it from the provoking vertex). Deterministic for a given mesh
/// and options. Errors (InvalidArgument): a mesh that fails validateMesh, options out of range.
hatch::Result<StrokeMapping> buildStrokeMapping(const hatch::MeshData& mesh,
                                                const StrokeMappingOptions& options = {});

} // namespace hatch::form
