// The host's graphics pipelines (its background, its own geometry): dynamic rendering with the
// frame's formats, one colour attachment, no vertex buffers, dynamic viewport and scissor, push
// constants only.
#pragma once

#include "device_object.hpp"
#include "host_device.hpp"

#include <cstdint>
#include <span>

namespace host {

struct HostPipelineShape {
    std::span<const uint32_t> vertex, fragment; ///< SPIR-V
    VkPipelineLayout layout = VK_NULL_HANDLE;
    VkFormat colorFormat = VK_FORMAT_UNDEFINED;
    VkFormat depthFormat = VK_FORMAT_UNDEFINED;
    bool depthTest = false; ///< depth test LESS and depth writes, else neither
    const char* name = "vkCreateGraphicsPipelines (host)";
};

/// Throws HostError.
DeviceObject<VkPipeline> createHostPipeline(const HostDevice& device,
                                            const HostPipelineShape& shape);

} // namespace host
