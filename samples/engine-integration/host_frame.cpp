#include "host_frame.hpp"

#include "frame_barriers.hpp"
#include "host_error.hpp"

namespace host {

namespace {

void copyToReadback(const VulkanApi& api, const FrameSlot& slot, VkExtent2D extent) {
    VkBufferImageCopy region{};
    region.bufferRowLength = 0; // tightly packed
    region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    region.imageExtent = {extent.width, extent.height, 1};
    api.vkCmdCopyImageToBuffer(slot.cmd, slot.color.image.get(),
                               VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, slot.readback.buffer.get(), 1,
                               &region);
}

} // namespace

void recordFrame(const VulkanApi& api, FrameSlot& slot, VkExtent2D extent,
                 const BackgroundPass& background, hatch::Renderer& renderer,
                 const FrameContent& content) {
    const FrameImages images{slot.color.image.get(), slot.depth.image.get(),
                             VK_IMAGE_ASPECT_DEPTH_BIT};
    beginFrameBarrier(api, slot.cmd, images);
    background.record(slot.cmd, slot.color.view.get(), slot.depth.view.get(), extent,
                      content.background);
    hostPassToHatchBarrier(api, slot.cmd, images);

    hatch::RenderTarget target;
    target.color = slot.color.view.get();
    target.depth = slot.depth.view.get();
    target.extent = extent;
    target.clear = false;      // keep the host's background …
    target.clearDepth = false; // … and the depth its pass cleared
    unwrap(renderer.draw(slot.cmd, target, content.hatchFrame, content.items),
           "hatch::Renderer::draw");

    hatchToCopyBarrier(api, slot.cmd, images);
    copyToReadback(api, slot, extent);
    copyToHostBarrier(api, slot.cmd, slot.readback.buffer.get());
}

} // namespace host
