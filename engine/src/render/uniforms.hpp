// The renderer's shader-visible data, mirroring shaders/render/render_common.glsl: the view
// uniform block (std140), the material records (std430) and the push constants of an item,
// and their packing from the public FrameParams, Material and DrawItem.
#pragma once

#include "hatch/renderer.hpp"

namespace hatch::detail {

struct LightUniform {
    float position[4];
    float direction[4];
    float color[4];
    float falloff[4];
};

struct ViewUniforms {
    float view[16];
    float projection[16];
    float cameraPosition[4];
    float ambient[4];
    float viewport[4];
    LightUniform lights[kMaxLights];
};
static_assert(sizeof(ViewUniforms) == 2 * 64 + 3 * 16 + kMaxLights * 64);

struct MaterialRecord {
    float hatchForeground[4];
    float hatchBackground[4];
    float strengths[4]; ///< diffuse, specular, specular index, ambient scale
    float sampling[4];  ///< LOD bias, first box-filtered mip, tone count, hard switch (0/1)
    uint32_t modes[4];  ///< lookup source, light combine, flags (kMaterial*), unused
    float outline[4];   ///< rgb, width in pixels
};
static_assert(sizeof(MaterialRecord) == 96);
inline constexpr uint32_t kMaterialObjectColorInLookup = 1u;
inline constexpr uint32_t kMaterialShowObjectColor = 2u;

/// The push constants of one draw item, mirroring `Draw` in render_common.glsl.
struct DrawPush {
    float model[16];
    float objectColor[4];
    /// Three vec4 columns of inverse-transpose(upper 3×3 of model); the w of the first holds
    /// the item's TAM tiling, of the second the first joint of a skinned item's palette (an
    /// integer, exact in float, set by the renderer), of the third nothing.
    float normalMatrix[12];
};
static_assert(sizeof(DrawPush) == 128, "128 bytes: the guaranteed push-constant size");

/// Whether `light.type` is one of the LightType values.
inline bool knownLightType(const Light& light) {
    return light.type == LightType::Directional || light.type == LightType::Point ||
           light.type == LightType::Spot;
}

/// Checks and packs the view part of `frame` for a target of `extent`.
Result<ViewUniforms> packView(const FrameParams& frame, VkExtent2D extent);

/// What a material record needs of its TAM.
struct TamShape {
    uint32_t size = 0;
    uint32_t tones = 0;
    uint32_t mipLevels = 0;
};

/// Checks `material` (finite values, a specular strength for a specular lookup, a box-filter
/// cell size the TAM has) and packs it; errors name the material by `index`.
Result<MaterialRecord> packMaterial(const Material& material, const TamShape& tam, uint32_t index);

/// Packs an item drawn with `defaultTiling` unless it has its own; a singular model matrix
/// (no normal matrix) or a tiling that is not finite and positive is an error.
Result<DrawPush> packDraw(const DrawItem& item, float defaultTiling, float unitScale = 1.0f);

} // namespace hatch::detail
