// Descriptor-set and pipeline layouts: the one-set, one-push-range shape every hatch
// pipeline uses.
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

} // namespace hatch::vk
