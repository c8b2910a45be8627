// Descriptor-set and pipeline layouts: the shape every hatch pipeline uses (one or more
// sets, one push-constant range).
#pragma once

#include "hatch/vk/unique.hpp"

#include <span>

namespace hatch::vk {

Result<Unique<VkDescriptorSetLayout>>
createSetLayout(const DeviceRef& device, std::span<const VkDescriptorSetLayoutBinding> bindings);

/// A pipeline layout of one descriptor set and one push-constant range.
Result<Unique<VkPipelineLayout>> createPipelineLayout(const DeviceRef& device,
                                                      VkDescriptorSetLayout setLayout,
                                                      const VkPushConstantRange& push);

/// A pipeline layout of `setLayouts` (set 0, 1, …) and one push-constant range.
Result<Unique<VkPipelineLayout>>
createPipelineLayout(const DeviceRef& device, std::span<const VkDescriptorSetLayout> setLayouts,
                     const VkPushConstantRange& push);

} // namespace hatch::vk
