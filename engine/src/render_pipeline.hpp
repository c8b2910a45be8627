// The hatching graphics pipeline (dynamic rendering, dynamic viewport and scissor).
#pragma once

#include "hatch/renderer.hpp"
#include "hatch/vk/unique.hpp"

namespace hatch::detail {

Result<vk::Unique<VkPipeline>>
createHatchPipeline(const vk::DeviceRef& device, VkPipelineLayout layout, const RendererDesc& desc);

} // namespace hatch::detail
