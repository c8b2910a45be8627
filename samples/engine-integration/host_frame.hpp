// One frame of the host engine: its own pass, hatch's draw over it, its own post step.
#pragma once

#include "background_pass.hpp"
#include "frame_ring.hpp"

#include "hatch/renderer.hpp"

#include <span>

namespace host {

struct FrameContent {
    Gradient background;
    hatch::FrameParams hatchFrame; ///< frameIndex = the host's frame counter
    std::span<const hatch::DrawItem> items;
};

/// Records into slot.cmd (begun by FrameRing::begin):
///   1. UNDEFINED → attachment layouts;
///   2. the host's background pass (clears depth, draws the gradient);
///   3. a barrier making those writes visible to hatch, per hatch's contract;
///   4. hatch::Renderer::draw() with clear = false, composing over the host's colour and
///      depth-testing against the host's depth;
///   5. COLOR_ATTACHMENT_OPTIMAL → TRANSFER_SRC_OPTIMAL, the copy into the slot's readback
///      buffer, and a transfer → host barrier.
/// Throws HostError when hatch refuses the draw.
void recordFrame(const VulkanApi& api, FrameSlot& slot, VkExtent2D extent,
                 const BackgroundPass& background, hatch::Renderer& renderer,
                 const FrameContent& content);

} // namespace host
