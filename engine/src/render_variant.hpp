// Pipeline variants of the hatching shaders: the specialization constants of
// shaders/render/render_common.glsl, chosen per draw item from the frame's Shading, the mesh
// and the item, so features a frame does not use are compiled out.
#pragma once

#include "hatch/renderer.hpp"

#include <cstdint>
#include <span>

namespace hatch::detail {

enum class ShadingPath : uint32_t { Phong = 0, PerVertex = 1, PerFragment = 2, Filtered = 3 };

struct PipelineVariant {
    ShadingPath path = ShadingPath::PerFragment;
    bool boxBlend = false;  ///< some pixels may sample the box-filtered mips
    bool triplanar = false; ///< object-space triplanar TAM coordinates
    bool lodBias = false;   ///< a non-zero LOD bias (an extra sampler operand on lavapipe)
    SurfaceTexture surface = SurfaceTexture::Off;
    bool afterDepthPrepass = false; ///< depth test EQUAL, no depth writes
    /// How many lights of each type the frame has (packed in this order, see packFrame), so
    /// the light loops unroll and run only each type's code.
    uint32_t directionalLights = 0;
    uint32_t pointLights = 0;
    uint32_t spotLights = 0;
    bool specular = true;     ///< a specular term can reach the image
    bool lightColors = false; ///< hatching tinted by the lights' colours
    bool skinned = false;     ///< the mesh is skinned (joints and weights, a joint palette)

    /// A key that tells variants apart.
    uint32_t key() const {
        return uint32_t(path) | (boxBlend ? 4u : 0u) | (triplanar ? 8u : 0u) |
               (lodBias ? 16u : 0u) | (uint32_t(surface) << 5) | (afterDepthPrepass ? 128u : 0u) |
               directionalLights << 8 | pointLights << 12 | spotLights << 16 |
               (specular ? 1u << 20 : 0u) | (lightColors ? 1u << 21 : 0u) |
               (skinned ? 1u << 22 : 0u);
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
};
SpecializationValues specializationValues(const PipelineVariant& variant);

/// What a variant depends on beyond the frame's shading and lights.
struct ItemTraits {
    bool meshHasUvs = true;
    bool meshIsSkinned = false;
    bool itemHasTexture = false;
};

/// The variant that draws an item with `traits` under `shading` and `lights`, for a TAM of
/// `tamMipLevels` mips.
PipelineVariant chooseVariant(const Shading& shading, std::span<const Light> lights,
                              const ItemTraits& traits, uint32_t tamMipLevels);

} // namespace hatch::detail
