// The barriers the host places around its own pass and hatch::Renderer::draw(), following
// the synchronization contract in <hatch/renderer.hpp>. One function per point in the frame.
#pragma once

#include "vulkan_api.hpp"

namespace host {

struct FrameImages {
    VkImage color = VK_NULL_HANDLE;
    VkImage depth = VK_NULL_HANDLE;
    VkImageAspectFlags depthAspect = VK_IMAGE_ASPECT_DEPTH_BIT;
};

/// Start of the frame: both images from UNDEFINED (their previous contents are not needed;
/// the frame's fence has been waited on, so the GPU is done with them) to the attachment
/// layouts the host's pass and hatch use.
void beginFrameBarrier(const VulkanApi& api, VkCommandBuffer cmd, const FrameImages& images);

/// Between the host's pass and hatch's draw (clear = false, so hatch loads the attachments):
/// the host's colour and depth writes made visible to hatch's loads, tests and writes at
/// COLOR_ATTACHMENT_OUTPUT / EARLY_FRAGMENT_TESTS. No layout change.
void hostPassToHatchBarrier(const VulkanApi& api, VkCommandBuffer cmd, const FrameImages& images);

/// After hatch's draw: hatch wrote colour at COLOR_ATTACHMENT_OUTPUT; the copy reads it
/// in TRANSFER_SRC_OPTIMAL.
void hatchToCopyBarrier(const VulkanApi& api, VkCommandBuffer cmd, const FrameImages& images);

/// After the copy: the buffer's transfer writes made visible to the host's reads (after the
/// frame's fence).
void copyToHostBarrier(const VulkanApi& api, VkCommandBuffer cmd, VkBuffer buffer);

} // namespace host
