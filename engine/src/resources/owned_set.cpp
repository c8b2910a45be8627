#include "resources/owned_set.hpp"

#include <string>
#include <vector>

namespace hatch::detail {

Result<OwnedSet> createImageSet(const vk::DeviceRef& d, VkDescriptorSetLayout layout,
                                std::span<const VkDescriptorImageInfo> images, const char* what) {
    const VkDescriptorPoolSize size{VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER,
                                    uint32_t(images.size())};
    VkDescriptorPoolCreateInfo poolInfo{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
    poolInfo.maxSets = 1;
    poolInfo.poolSizeCount = 1;
    poolInfo.pPoolSizes = &size;
    OwnedSet owned;
    VkDescriptorPool pool = VK_NULL_HANDLE;
    if (VkResult r = d.fn->vkCreateDescriptorPool(d.device, &poolInfo, d.allocator, &pool);
        r != VK_SUCCESS)
        return vk::vkError((std::string("vkCreateDescriptorPool (") + what + ")").c_str(), r);
    owned.pool = vk::Unique<VkDescriptorPool>(d, pool);
    VkDescriptorSetAllocateInfo alloc{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
    alloc.descriptorPool = pool;
    alloc.descriptorSetCount = 1;
    alloc.pSetLayouts = &layout;
    if (VkResult r = d.fn->vkAllocateDescriptorSets(d.device, &alloc, &owned.set); r != VK_SUCCESS)
        return vk::vkError((std::string("vkAllocateDescriptorSets (") + what + ")").c_str(), r);
    std::vector<VkWriteDescriptorSet> writes(images.size());
    for (uint32_t b = 0; b < images.size(); ++b) {
        writes[b] = {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
        writes[b].dstSet = owned.set;
        writes[b].dstBinding = b;
        writes[b].descriptorCount = 1;
        writes[b].descriptorType = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
        writes[b].pImageInfo = &images[b];
    }
    d.fn->vkUpdateDescriptorSets(d.device, uint32_t(writes.size()), writes.data(), 0, nullptr);
    return owned;
}

} // namespace hatch::detail
