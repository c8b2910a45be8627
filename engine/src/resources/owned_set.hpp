// OwnedSet: one descriptor set with a pool of its own, so it lives and dies with the resource
// it describes (a TAM, a surface texture) and can be retired with it.
#pragma once

#include "hatch/vk/unique.hpp"

#include <span>

namespace hatch::detail {

struct OwnedSet {
    vk::Unique<VkDescriptorPool> pool;
    VkDescriptorSet set = VK_NULL_HANDLE;
};

/// A set of `layout` whose bindings 0, 1, … are the combined image samplers `images`.
Result<OwnedSet> createImageSet(const vk::DeviceRef& device, VkDescriptorSetLayout layout,
                                std::span<const VkDescriptorImageInfo> images, const char* what);

} // namespace hatch::detail
