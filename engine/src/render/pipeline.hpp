// The renderer's graphics pipelines: the hatching pipeline in each variant, the outline and
// the depth-prepass pipelines. Dynamic rendering with RendererDesc's formats and samples, or
// the host's render pass; viewport, scissor, depth compare op, depth writes and cull mode are
// dynamic state, set per draw.
#pragma once

#include "hatch/renderer.hpp"
#include "hatch/vk/unique.hpp"
#include "render/variant.hpp"

namespace hatch::detail {

/// The shader modules, created once per renderer; each vertex shader also in its skinned
/// form (shaders/render/skinning.glsl).
struct RenderShaders {
    vk::Unique<VkShaderModule> hatchVert, hatchSkinnedVert, hatchFrag;
    /// The same, reading the lapped patch coordinates of TextureMapping::Field (binding 2).
    vk::Unique<VkShaderModule> hatchFieldVert, hatchFieldSkinnedVert, weightsFieldVert,
        weightsFieldSkinnedVert;
    /// Praun's per-vertex blend weights (ShadingPath::PerVertex).
    vk::Unique<VkShaderModule> weightsVert, weightsSkinnedVert, weightsFrag;
    /// The same, reading and interpolating per-vertex colours (binding 3).
    vk::Unique<VkShaderModule> hatchColorsVert, hatchSkinnedColorsVert, hatchFieldColorsVert,
        hatchFieldSkinnedColorsVert, weightsColorsVert, weightsSkinnedColorsVert,
        weightsFieldColorsVert, weightsFieldSkinnedColorsVert, hatchColorsFrag, weightsColorsFrag;
    vk::Unique<VkShaderModule> outlineVert, outlineSkinnedVert, outlineFrag;
    vk::Unique<VkShaderModule> depthVert, depthSkinnedVert;
    /// The depth prepass of cutouts: UVs passed on, and a fragment shader that discards.
    vk::Unique<VkShaderModule> depthCutoutVert, depthCutoutSkinnedVert, depthCutoutFrag;

    static Result<RenderShaders> create(const vk::DeviceRef& device);
};

/// The hatching pipeline specialised for `variant`.
Result<vk::Unique<VkPipeline>> createHatchPipeline(const vk::DeviceRef& device,
                                                   const RenderShaders& shaders,
                                                   VkPipelineLayout layout,
                                                   const RendererDesc& desc,
                                                   const PipelineVariant& variant);

/// The depth prepass: positions only, no fragment shader, no colour writes; for rigid or
/// skinned meshes. A `cutout` prepass also reads the UVs and discards the fragments whose
/// surface-texture alpha is below the material's cutoff (depth_cutout.frag), as shading does.
Result<vk::Unique<VkPipeline>> createDepthPrepassPipeline(const vk::DeviceRef& device,
                                                          const RenderShaders& shaders,
                                                          VkPipelineLayout layout,
                                                          const RendererDesc& desc, bool skinned,
                                                          bool cutout);

/// The outline pipeline: front faces culled, the hull pushed out by the outline width; for
/// rigid or skinned meshes. A `cutout` hull discards where the surface texture's alpha is
/// below the material's cutoff, so only the kept parts are outlined.
Result<vk::Unique<VkPipeline>>
createOutlinePipeline(const vk::DeviceRef& device, const RenderShaders& shaders,
                      VkPipelineLayout layout, const RendererDesc& desc, bool skinned, bool cutout);

} // namespace hatch::detail
