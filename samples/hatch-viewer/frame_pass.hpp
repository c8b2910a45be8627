// The viewer's one VkRenderPass a frame: the swapchain image (cleared, stored) and a depth
// attachment (cleared, not stored), one subpass in which hatch records its draw items
// (Renderer::recordInPass) and Dear ImGui its UI.
//
// Layouts: colour UNDEFINED → COLOR_ATTACHMENT_OPTIMAL, and it stays there at the end (the
// frame's own barrier then takes it to PRESENT_SRC_KHR, or to TRANSFER_SRC_OPTIMAL for a
// screenshot); depth UNDEFINED → DEPTH_STENCIL_ATTACHMENT_OPTIMAL (no separateDepthStencilLayouts
// needed). The external dependency before the subpass: colour after COLOR_ATTACHMENT_OUTPUT (the
// stage the swapchain-acquire semaphore is waited at), depth after the previous frame's
// LATE_FRAGMENT_TESTS writes (one depth image serves every frame in flight).
//
// With MSAA (samples above 1) attachment 0 is a multisampled colour image (cleared, not
// stored) and attachment 2 the swapchain image, which the subpass resolves into (the average
// of each pixel's samples; not loaded, stored): hatch and the UI both draw multisampled, and
// everything after the pass (present, screenshot, the TAM cell view's copy) sees the resolved
// image in COLOR_ATTACHMENT_OPTIMAL as without MSAA. One multisampled colour image serves
// every frame in flight, so the dependency waits for the previous frame's colour writes too.
#pragma once

#include "device_object.hpp"

namespace hatch::viewer {

/// `wanted` samples a pixel as a VkSampleCountFlagBits, if the device's framebuffers allow it
/// for colour and depth; else a runtime error naming the counts it allows.
VkSampleCountFlagBits frameSamples(VkPhysicalDevice physical, uint32_t wanted);

DeviceObject<VkRenderPass> makeFramePass(VkDevice device, VkFormat color, VkFormat depth,
                                         VkSampleCountFlagBits samples);

} // namespace hatch::viewer
