#include "hatch/vk/compute_pipeline.hpp"

#include <string>

namespace hatch::vk {

Result<ComputePipeline> ComputePipeline::create(const DeviceRef& d, VkPipelineLayout layout,
                                                std::span<const uint32_t> spirv, const char* name) {
    VkShaderModuleCreateInfo moduleInfo{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
    moduleInfo.codeSize = spirv.size_bytes();
    moduleInfo.pCode = spirv.data();
    VkShaderModule module = VK_NULL_HANDLE;
    if (VkResult r = d.fn->vkCreateShaderModule(d.device, &moduleInfo, d.allocator, &module);
        r != VK_SUCCESS)
        return vkError((std::string("vkCreateShaderModule ") + name).c_str(), r);
    Unique<VkShaderModule> moduleOwner(d, module);
    VkComputePipelineCreateInfo info{VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO};
    info.stage.sType = VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO;
    info.stage.stage = VK_SHADER_STAGE_COMPUTE_BIT;
    info.stage.module = module;
    info.stage.pName = "main";
    info.layout = layout;
    VkPipeline pipeline = VK_NULL_HANDLE;
    if (VkResult r = d.fn->vkCreateComputePipelines(d.device, VK_NULL_HANDLE, 1, &info, d.allocator,
                                                    &pipeline);
        r != VK_SUCCESS)
        return vkError((std::string("vkCreateComputePipelines ") + name).c_str(), r);
    ComputePipeline p;
    p.pipeline_ = Unique<VkPipeline>(d, pipeline);
    return p;
}

} // namespace hatch::vk
