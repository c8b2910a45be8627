// The renderer's graphics pipelines (dynamic rendering, dynamic viewport and scissor): the
// hatching pipeline in each variant, and the outline pipeline.
#pragma once

#include "hatch/renderer.hpp"
#include "hatch/vk/unique.hpp"
#include "render_variant.hpp"

namespace hatch::detail {

/// The shader modules, created once per renderer; each vertex shader also in its skinned
/// form (shaders/render/skinning.glsl).
struct RenderShaders {
    vk::Unique<VkShaderModule> hatchVert, hatchSkinnedVert, hatchFrag;
    vk::Unique<VkShaderModule> outlineVert, outlineSkinnedVert, outlineFrag;
    vk::Unique<VkShaderModule> depthVert, depthSkinnedVert;

    static Result<RenderShaders> create(const vk::DeviceRef& device);
};

/// The hatching pipeline specialised for `variant`.
Result<vk::Unique<VkPipeline>> createHatchPipeline(const vk::DeviceRef& device,
                                                   const RenderShaders& shaders,
                                                   VkPipelineLayout layout,
                                                   const RendererDesc& desc,
                                                   const PipelineVariant& variant);

/// The depth prepass: positions only, no fragment shader, no colour writes; for rigid or
/// skinned meshes.
Result<vk::Unique<VkPipeline>> createDepthPrepassPipeline(const vk::DeviceRef& device,
                                                          const RenderShaders& shaders,
                                                          VkPipelineLayout layout,
                                                          const RendererDesc& desc, bool skinned);

/// The outline pipeline: front faces culled, the hull pushed out by the outline width; for
/// rigid or skinned meshes.
Result<vk::Unique<VkPipeline>> createOutlinePipeline(const vk::DeviceRef& device,
                                                     const RenderShaders& shaders,
                                                     VkPipelineLayout layout,
                                                     const RendererDesc& desc, bool skinned);

} // namespace hatch::detail
