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
    LightUniform lights[kMaxLights];
};
static_assert(sizeof(FrameUniforms) == 2 * 64 + 8 * 16 + kMaxLights * 64);

/// Packs `frame` for a TAM of `toneCount` tones. Lights beyond kMaxLights are an error.
Result<FrameUniforms> packFrame(const FrameParams& frame, uint32_t toneCount);

} // namespace hatch::detail
