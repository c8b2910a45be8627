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
                 const BackgroundPass& background, const HostGeometry& geometry,
                 hatch::Renderer& renderer, const FrameContent& content) {
    const FrameImages images{slot.color.image.get(), slot.depth.image.get(),
                             VK_IMAGE_ASPECT_DEPTH_BIT};
    beginFrameBarrier(api, slot.cmd, images);
    if (content.separatePasses) {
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
    } else {
        // One pass: the host's geometry and hatch's share the attachments and the depth test.
        background.begin(slot.cmd, slot.color.view.get(), slot.depth.view.get(), extent);
        background.recordInPass(slot.cmd, extent, content.background);
        for (const HostQuad& quad : content.before)
            geometry.record(slot.cmd, extent, quad);
        hatch::PassState pass;
        pass.extent = extent;
        unwrap(renderer.recordInPass(slot.cmd, pass, content.hatchFrame, content.items),
               "hatch::Renderer::recordInPass");
        for (const HostQuad& quad : content.after) // hatch changed the pipeline and state
            geometry.record(slot.cmd, extent, quad);
        api.vkCmdEndRendering(slot.cmd);
    }

    hatchToCopyBarrier(api, slot.cmd, images);
    copyToReadback(api, slot, extent);
    copyToHostBarrier(api, slot.cmd, slot.readback.buffer.get());
}

} // namespace host
