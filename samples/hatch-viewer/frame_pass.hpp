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
#pragma once

#include "device_object.hpp"

namespace hatch::viewer {

DeviceObject<VkRenderPass> makeFramePass(VkDevice device, VkFormat color, VkFormat depth);

} // namespace hatch::viewer
