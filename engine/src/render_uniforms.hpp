// The renderer's per-frame uniform block, mirroring `Frame` in shaders/render/
// render_common.glsl (std140), and its packing from the public FrameParams.
#pragma once

#include "hatch/renderer.hpp"

namespace hatch::detail {

struct LightUniform {
    float position[4];
    float direction[4];
    float color[4];
    float falloff[4];
};

struct FrameUniforms {
    float view[16];
    float projection[16];
    float cameraPosition[4];
    float ambient[4];
    float hatchForeground[4];
    float hatchBackground[4];
    float strengths[4];
    float sampling[4];
    uint32_t modes[4];
    uint32_t flags[4];
    float outline[4];
    float viewport[4];
    LightUniform lights[kMaxLights];
};
static_assert(sizeof(FrameUniforms) == 2 * 64 + 10 * 16 + kMaxLights * 64);

/// The push constants of one draw item, mirroring `Draw` in render_common.glsl.
struct DrawPush {
    float model[16];
    float objectColor[4];
    /// Three vec4 columns of inverse-transpose(upper 3×3 of model); the first column's w
    /// holds the item's TAM tiling, the second's the first joint of a skinned item's palette
    /// in the frame's palette slot (set by draw(), an integer exact in float).
    float normalMatrix[12];
};
static_assert(sizeof(DrawPush) == 128, "128 bytes: the guaranteed push-constant size");

/// Whether `light.type` is one of the LightType values.
inline bool knownLightType(const Light& light) {
    return light.type == LightType::Directional || light.type == LightType::Point ||
           light.type == LightType::Spot;
}

/// Packs `frame` for a TAM of `toneCount` tones and a target of `extent`. Lights beyond
/// kMaxLights are an error.
Result<FrameUniforms> packFrame(const FrameParams& frame, uint32_t toneCount, VkExtent2D extent);

/// Packs an item drawn with `defaultTiling` unless it has its own; a singular model matrix
/// (no normal matrix) or a tiling that is not finite and positive is an error.
Result<DrawPush> packDraw(const DrawItem& item, float defaultTiling);

} // namespace hatch::detail
