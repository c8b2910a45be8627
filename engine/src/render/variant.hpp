// Pipeline variants of the hatching shaders: the specialization constants of
// shaders/render/render_common.glsl, chosen per draw item from its material, the view's
// lights, the mesh and the item, so features an item does not use are compiled out.
#pragma once

#include "hatch/renderer.hpp"

#include <cstdint>
#include <span>

namespace hatch::detail {

enum class ShadingPath : uint32_t {
    NoHatch = 0,
    PerVertex = 1, ///< Praun's per-vertex blend weights (the hatch_weights shaders)
    PerFragment = 2,
    Filtered = 3,
    InterpolatedLookup = 4,
};

/// How many lights of each type a view has (packed in this order, see packView), so the light
/// loops unroll and run only each type's code.
struct LightCounts {
    uint32_t directional = 0, point = 0, spot = 0;
};
LightCounts countLights(std::span<const Light> lights);

struct PipelineVariant {
    ShadingPath path = ShadingPath::PerFragment;
    bool boxBlend = false;  ///< some pixels may sample the box-filtered mips
    bool triplanar = false; ///< object-space triplanar TAM coordinates
    bool lodBias = false;   ///< a non-zero LOD bias (an extra sampler operand on lavapipe)
    SurfaceTexture surface = SurfaceTexture::Off;
    LightCounts lights;
    bool specular = true;     ///< a specular term can reach the image
    bool lightColors = false; ///< hatching tinted by the lights' colours
    bool skinned = false;     ///< the mesh is skinned (joints and weights, a joint palette)
    bool field = false;       ///< TextureMapping::Field: lapped patch coordinates (binding 2)
    bool cutout = false;      ///< fragments are cut by the surface texture's alpha
    /// Per-vertex colours (MeshData::colors, binding 3) multiply the object colour: the
    /// *_colors shaders, which read and interpolate them.
    bool vertexColors = false;

    /// A key that tells variants apart.
    uint32_t key() const {
        return uint32_t(path) | (boxBlend ? 8u : 0u) | (triplanar ? 16u : 0u) |
               (lodBias ? 32u : 0u) | (uint32_t(surface) << 6) | lights.directional << 8 |
               lights.point << 12 | lights.spot << 16 | (specular ? 1u << 20 : 0u) |
               (lightColors ? 1u << 21 : 0u) | (skinned ? 1u << 22 : 0u) | (field ? 1u << 23 : 0u) |
               (cutout ? 1u << 24 : 0u) | (vertexColors ? 1u << 25 : 0u);
    }
};

/// The specialization-constant values of a variant, in constant_id order.
struct SpecializationValues {
    uint32_t path;
    VkBool32 boxBlend;
    VkBool32 triplanar;
    uint32_t surface;
    VkBool32 lodBias;
    uint32_t directionalLights;
    uint32_t pointLights;
    uint32_t spotLights;
    VkBool32 specular;
    VkBool32 lightColors;
    VkBool32 field;
    VkBool32 cutout;
};
SpecializationValues specializationValues(const PipelineVariant& variant);

/// What a variant depends on beyond the material and the lights.
struct ItemTraits {
    bool meshHasUvs = true;
    bool meshIsSkinned = false;
    bool itemHasTexture = false;
    bool meshHasPatchCoords = false;
    /// TextureMapping::Auto may map by the mesh's UVs (GpuMesh::uvsFitAuto).
    bool meshUvsFitAuto = true;
    bool meshHasColors = false; ///< MeshData::colors
    /// Packed as a 6-bit index (for per-draw caches of variants).
    uint32_t index() const {
        return (meshHasUvs ? 1u : 0u) | (meshIsSkinned ? 2u : 0u) | (itemHasTexture ? 4u : 0u) |
               (meshHasPatchCoords ? 8u : 0u) | (meshUvsFitAuto ? 16u : 0u) |
               (meshHasColors ? 32u : 0u);
    }
};
inline constexpr size_t kItemTraitCombinations = 64;

/// The variant that draws an item with `traits` in `material` under `lights`, for a TAM of
/// `tamMipLevels` mips whose box-filter switch starts at mip `boxFirstMip` (see
/// boxFilterFirstMip).
PipelineVariant chooseVariant(const Material& material, const LightCounts& lights,
                              const ItemTraits& traits, uint32_t tamMipLevels, float boxFirstMip);

/// The first mip of a TAM of `finestSize` whose cells Material::boxFilterCellSize replaces
/// (log2(finest / cellSize)); a value past every mip when it replaces none.
float boxFilterFirstMip(const Material& material, uint32_t finestSize);

} // namespace hatch::detail
