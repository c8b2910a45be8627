#include "hatch/vk/layouts.hpp"

namespace hatch::vk {

Result<Unique<VkDescriptorSetLayout>>
createSetLayout(const DeviceRef& d, std::span<const VkDescriptorSetLayoutBinding> bindings) {
    VkDescriptorSetLayoutCreateInfo info{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
    info.bindingCount = uint32_t(bindings.size());
    info.pBindings = bindings.data();
    VkDescriptorSetLayout layout = VK_NULL_HANDLE;
    if (VkResult r = d.fn->vkCreateDescriptorSetLayout(d.device, &info, d.allocator, &layout);
        r != VK_SUCCESS)
        return vkError("vkCreateDescriptorSetLayout", r);
    return Unique<VkDescriptorSetLayout>(d, layout);
}

Result<Unique<VkPipelineLayout>> createPipelineLayout(const DeviceRef& d,
                                                      VkDescriptorSetLayout setLayout,
                                                      const VkPushConstantRange& push) {
    return createPipelineLayout(d, std::span(&setLayout, 1), push);
}

Result<Unique<VkPipelineLayout>>
createPipelineLayout(const DeviceRef& d, std::span<const VkDescriptorSetLayout> setLayouts,
                     const VkPushConstantRange& push) {
    VkPipelineLayoutCreateInfo info{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
    info.setLayoutCount = uint32_t(setLayouts.size());
    info.pSetLayouts = setLayouts.data();
    info.pushConstantRangeCount = 1;
    info.pPushConstantRanges = &push;
    VkPipelineLayout layout = VK_NULL_HANDLE;
    if (VkResult r = d.fn->vkCreatePipelineLayout(d.device, &info, d.allocator, &layout);
        r != VK_SUCCESS)
        return vkError("vkCreatePipelineLayout", r);
    return Unique<VkPipelineLayout>(d, layout);
}

} // namespace hatch::vk
