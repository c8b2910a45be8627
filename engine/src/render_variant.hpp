// Pipeline variants of the hatching shaders: the specialization constants of
// shaders/render/render_common.glsl, chosen per draw item from the frame's Shading, the mesh
// and the item, so features a frame does not use are compiled out.
#pragma once

#include "hatch/renderer.hpp"

#include <cstdint>

namespace hatch::detail {

enum class ShadingPath : uint32_t { Phong = 0, PerVertex = 1, PerFragment = 2, Filtered = 3 };

struct PipelineVariant {
    ShadingPath path = ShadingPath::PerFragment;
    bool boxBlend = false;  ///< some pixels may sample the box-filtered mips
    bool triplanar = false; ///< object-space triplanar TAM coordinates
    bool lodBias = false;   ///< a non-zero LOD bias (an extra sampler operand on lavapipe)
    SurfaceTexture surface = SurfaceTexture::Off;
    bool afterDepthPrepass = false; ///< depth test EQUAL, no depth writes

    /// A dense index below kVariantCount.
    uint32_t index() const {
        return uint32_t(path) | (boxBlend ? 4u : 0u) | (triplanar ? 8u : 0u) |
               (lodBias ? 16u : 0u) | (uint32_t(surface) << 5) | (afterDepthPrepass ? 128u : 0u);
    }
};
inline constexpr uint32_t kVariantCount = 256;

/// The specialization-constant values of a variant, in constant_id order.
struct SpecializationValues {
    uint32_t path;
    VkBool32 boxBlend;
    VkBool32 triplanar;
    uint32_t surface;
    VkBool32 lodBias;
};
SpecializationValues specializationValues(const PipelineVariant& variant);

/// The variant that draws a mesh (with or without UVs) and an item (with or without a
/// texture) under `shading`, for a TAM of `tamMipLevels` mips.
PipelineVariant chooseVariant(const Shading& shading, bool meshHasUvs, bool itemHasTexture,
                              uint32_t tamMipLevels);

} // namespace hatch::detail
