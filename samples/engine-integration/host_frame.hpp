// One frame of the host engine: its own pass, hatch's drawing in it or over it, its own post
// step.
#pragma once

#include "background_pass.hpp"
#include "frame_ring.hpp"
#include "host_geometry.hpp"

#include "hatch/renderer.hpp"

#include <span>

namespace host {

struct FrameContent {
    Gradient background;
    hatch::FrameParams hatchFrame; ///< frameIndex = the host's frame counter
    std::span<const hatch::DrawItem> items;
    /// The host's own geometry in the pass it shares with hatch: drawn before hatch (hatch
    /// depth-tests against it) and after (depth-tested against hatch). Ignored with
    /// separatePasses.
    std::span<const HostQuad> before, after;
    /// hatch begins a pass of its own after the host's (draw()), instead of recording into
    /// the host's (recordInPass()).
    bool separatePasses = false;
};

/// Records into slot.cmd (begun by FrameRing::begin):
///   1. UNDEFINED → attachment layouts;
///   2. one pass of the host's (colour and depth cleared): the gradient, the `before`
///      geometry, hatch::Renderer::recordInPass() (depth-tested against the host's depth),
///      then the `after` geometry (depth-tested against hatch's); or, with separatePasses,
///      the host's background pass, a barrier making its writes visible to hatch per hatch's
///      contract, and hatch::Renderer::draw() with clear = false in a pass of its own;
///   3. COLOR_ATTACHMENT_OPTIMAL → TRANSFER_SRC_OPTIMAL, the copy into the slot's readback
///      buffer, and a transfer → host barrier.
/// Throws HostError when hatch refuses the draw.
void recordFrame(const VulkanApi& api, FrameSlot& slot, VkExtent2D extent,
                 const BackgroundPass& background, const HostGeometry& geometry,
                 hatch::Renderer& renderer, const FrameContent& content);

} // namespace host
