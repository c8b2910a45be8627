#include "frame_record.hpp"

namespace hatch::viewer {

namespace {

VkImageMemoryBarrier2 colorBarrier(VkImage image, VkImageLayout from, VkImageLayout to) {
    VkImageMemoryBarrier2 barrier{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER_2};
    barrier.oldLayout = from;
    barrier.newLayout = to;
    barrier.srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    barrier.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    barrier.image = image;
    barrier.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
    return barrier;
}

void imageBarrier(VkCommandBuffer cmd, const VkImageMemoryBarrier2& barrier) {
    VkDependencyInfo dependency{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
    dependency.imageMemoryBarrierCount = 1;
    dependency.pImageMemoryBarriers = &barrier;
    vkCmdPipelineBarrier2(cmd, &dependency);
}

/// The colour image's state after the pass (and the overlay's copy, if any).
struct AfterPass {
    VkImageLayout layout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
    VkPipelineStageFlags2 stage = VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT;
    VkAccessFlags2 access = VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT;
};

AfterPass endPass(VkCommandBuffer cmd, VkImage image, const ImageOverlay* overlay) {
    vkCmdEndRenderPass(cmd);
    AfterPass after;
    if (!overlay)
        return after;
    VkImageMemoryBarrier2 toCopy =
        colorBarrier(image, after.layout, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL);
    toCopy.srcStageMask = after.stage;
    toCopy.srcAccessMask = after.access;
    toCopy.dstStageMask = VK_PIPELINE_STAGE_2_COPY_BIT;
    toCopy.dstAccessMask = VK_ACCESS_2_TRANSFER_WRITE_BIT;
    imageBarrier(cmd, toCopy);
    vkCmdCopyBufferToImage(cmd, overlay->buffer, image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1,
                           &overlay->region);
    return {VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_PIPELINE_STAGE_2_COPY_BIT,
            VK_ACCESS_2_TRANSFER_WRITE_BIT};
}

} // namespace

void beginFramePass(VkCommandBuffer cmd, const PassBegin& begin) {
    VkClearValue clear[2]{};
    for (int c = 0; c < 3; ++c)
        clear[0].color.float32[c] = begin.clearColor[c];
    clear[0].color.float32[3] = 1.0f;
    clear[1].depthStencil = {begin.clearDepth, 0};
    VkRenderPassBeginInfo info{VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO};
    info.renderPass = begin.pass;
    info.framebuffer = begin.framebuffer;
    info.renderArea = {{0, 0}, begin.extent};
    info.clearValueCount = 2;
    info.pClearValues = clear;
    vkCmdBeginRenderPass(cmd, &info, VK_SUBPASS_CONTENTS_INLINE);
}

void endFrameForPresent(VkCommandBuffer cmd, VkImage image, const ImageOverlay* overlay) {
    const AfterPass after = endPass(cmd, image, overlay);
    VkImageMemoryBarrier2 barrier =
        colorBarrier(image, after.layout, VK_IMAGE_LAYOUT_PRESENT_SRC_KHR);
    barrier.srcStageMask = after.stage;
    barrier.srcAccessMask = after.access;
    barrier.dstStageMask = VK_PIPELINE_STAGE_2_NONE;
    barrier.dstAccessMask = VK_ACCESS_2_NONE;
    imageBarrier(cmd, barrier);
}

void endFrameWithCopy(VkCommandBuffer cmd, VkImage image, VkExtent2D extent,
                      const GpuBuffer& readback, const ImageOverlay* overlay) {
    const AfterPass after = endPass(cmd, image, overlay);
    VkImageMemoryBarrier2 toCopy =
        colorBarrier(image, after.layout, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL);
    toCopy.srcStageMask = after.stage;
    toCopy.srcAccessMask = after.access;
    toCopy.dstStageMask = VK_PIPELINE_STAGE_2_COPY_BIT;
    toCopy.dstAccessMask = VK_ACCESS_2_TRANSFER_READ_BIT;
    imageBarrier(cmd, toCopy);

    VkBufferImageCopy region{};
    region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    region.imageExtent = {extent.width, extent.height, 1};
    vkCmdCopyImageToBuffer(cmd, image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, readback.buffer.get(),
                           1, &region);

    VkImageMemoryBarrier2 toPresent =
        colorBarrier(image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_IMAGE_LAYOUT_PRESENT_SRC_KHR);
    toPresent.srcStageMask = VK_PIPELINE_STAGE_2_COPY_BIT;
    toPresent.srcAccessMask = VK_ACCESS_2_NONE; // a read: only the layout change waits for it
    toPresent.dstStageMask = VK_PIPELINE_STAGE_2_NONE;
    toPresent.dstAccessMask = VK_ACCESS_2_NONE;
    VkBufferMemoryBarrier2 toHost{VK_STRUCTURE_TYPE_BUFFER_MEMORY_BARRIER_2};
    toHost.srcStageMask = VK_PIPELINE_STAGE_2_COPY_BIT;
    toHost.srcAccessMask = VK_ACCESS_2_TRANSFER_WRITE_BIT;
    toHost.dstStageMask = VK_PIPELINE_STAGE_2_HOST_BIT;
    toHost.dstAccessMask = VK_ACCESS_2_HOST_READ_BIT;
    toHost.srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    toHost.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    toHost.buffer = readback.buffer.get();
    toHost.size = VK_WHOLE_SIZE;
    VkDependencyInfo dependency{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
    dependency.imageMemoryBarrierCount = 1;
    dependency.pImageMemoryBarriers = &toPresent;
    dependency.bufferMemoryBarrierCount = 1;
    dependency.pBufferMemoryBarriers = &toHost;
    vkCmdPipelineBarrier2(cmd, &dependency);
}

} // namespace hatch::viewer
