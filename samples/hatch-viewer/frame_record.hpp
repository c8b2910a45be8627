// One frame's commands around the viewer's render pass: begin it on the swapchain image's
// framebuffer, and after it take the image to PRESENT_SRC_KHR, or first copy it into a
// readback buffer for a screenshot.
//
// Barriers after the pass (synchronization2):
//  - present: colour COLOR_ATTACHMENT_OPTIMAL → PRESENT_SRC_KHR, COLOR_ATTACHMENT_OUTPUT write
//    → nothing (the present waits on the submission's semaphore);
//  - screenshot: COLOR_ATTACHMENT_OPTIMAL → TRANSFER_SRC_OPTIMAL, COLOR_ATTACHMENT_OUTPUT write
//    → COPY read; the copy; TRANSFER_SRC_OPTIMAL → PRESENT_SRC_KHR after COPY; and the buffer
//    COPY write → HOST read, so the host may read it once the frame's fence has signalled.
#pragma once

#include "gpu_memory.hpp"

namespace hatch::viewer {

struct PassBegin {
    VkRenderPass pass = VK_NULL_HANDLE;
    VkFramebuffer framebuffer = VK_NULL_HANDLE;
    VkExtent2D extent{0, 0};
    float clearColor[3] = {1, 1, 1};
    float clearDepth = 1.0f; ///< 0 with reverse-Z
};

/// Pixels copied from a buffer into the swapchain image right after the pass (the TAM cell
/// view: ImGui 1.86's Vulkan backend cannot draw a texture of ours). With one, the image goes
/// COLOR_ATTACHMENT_OPTIMAL → TRANSFER_DST_OPTIMAL (COLOR_ATTACHMENT_OUTPUT write → COPY
/// write) for the copy, and the barrier after the pass starts from there.
struct ImageOverlay {
    VkBuffer buffer = VK_NULL_HANDLE;
    VkBufferImageCopy region{};
};

void beginFramePass(VkCommandBuffer cmd, const PassBegin& begin);

/// Ends the pass and readies `image` for presenting.
void endFrameForPresent(VkCommandBuffer cmd, VkImage image, const ImageOverlay* overlay = nullptr);

/// Ends the pass, copies `image` (extent, tightly packed 4 bytes a pixel) into `readback`, and
/// readies the image for presenting.
void endFrameWithCopy(VkCommandBuffer cmd, VkImage image, VkExtent2D extent,
                      const GpuBuffer& readback, const ImageOverlay* overlay = nullptr);

} // namespace hatch::viewer
