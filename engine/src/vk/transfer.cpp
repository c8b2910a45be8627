#include "hatch/vk/transfer.hpp"

#include "hatch/vk/one_shot.hpp"

#include <algorithm>
#include <cstring>

namespace hatch::vk {

std::vector<VkBufferImageCopy> packedRegions(const ImageDesc& image, uint32_t texelBytes) {
    std::vector<VkBufferImageCopy> regions;
    VkDeviceSize offset = 0;
    for (uint32_t mip = 0; mip < image.mipLevels; ++mip) {
        const uint32_t w = std::max(1u, image.width >> mip);
        const uint32_t h = std::max(1u, image.height >> mip);
        VkBufferImageCopy r{};
        r.bufferOffset = offset;
        r.imageSubresource = {image.aspect, mip, 0, image.layers};
        r.imageExtent = {w, h, 1};
        regions.push_back(r);
        offset += VkDeviceSize(w) * h * texelBytes * image.layers;
    }
    return regions;
}

VkDeviceSize packedSize(const ImageDesc& image, uint32_t texelBytes) {
    VkDeviceSize size = 0;
    for (uint32_t mip = 0; mip < image.mipLevels; ++mip)
        size += VkDeviceSize(std::max(1u, image.width >> mip)) * std::max(1u, image.height >> mip) *
                texelBytes * image.layers;
    return size;
}

Result<Buffer> makeStagingBuffer(const MemoryContext& ctx, std::span<const uint8_t> bytes) {
    auto buffer = Buffer::create(ctx, std::max<VkDeviceSize>(bytes.size(), 4),
                                 VK_BUFFER_USAGE_TRANSFER_SRC_BIT, MemoryUse::Upload);
    if (!buffer)
        return buffer.error();
    std::memcpy(buffer->mapped(), bytes.data(), bytes.size());
    buffer->flush();
    return buffer;
}

void transitionImage(const Dispatch& fn, VkCommandBuffer cmd, const Image& image,
                     VkImageLayout from, VkImageLayout to, VkPipelineStageFlags2 srcStage,
                     VkAccessFlags2 srcAccess, VkPipelineStageFlags2 dstStage,
                     VkAccessFlags2 dstAccess) {
    VkImageMemoryBarrier2 barrier{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER_2};
    barrier.srcStageMask = srcStage;
    barrier.srcAccessMask = srcAccess;
    barrier.dstStageMask = dstStage;
    barrier.dstAccessMask = dstAccess;
    barrier.oldLayout = from;
    barrier.newLayout = to;
    barrier.srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    barrier.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    barrier.image = image.get();
    barrier.subresourceRange = image.fullRange();
    VkDependencyInfo dep{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
    dep.imageMemoryBarrierCount = 1;
    dep.pImageMemoryBarriers = &barrier;
    fn.vkCmdPipelineBarrier2(cmd, &dep);
}

void recordImageUpload(const Dispatch& fn, VkCommandBuffer cmd, VkBuffer staging,
                       const Image& image, std::span<const VkBufferImageCopy> regions,
                       VkImageLayout from, VkImageLayout to, VkPipelineStageFlags2 dstStage,
                       VkAccessFlags2 dstAccess) {
    transitionImage(fn, cmd, image, from, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                    VK_PIPELINE_STAGE_2_NONE, VK_ACCESS_2_NONE, VK_PIPELINE_STAGE_2_COPY_BIT,
                    VK_ACCESS_2_TRANSFER_WRITE_BIT);
    fn.vkCmdCopyBufferToImage(cmd, staging, image.get(), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                              uint32_t(regions.size()), regions.data());
    transitionImage(fn, cmd, image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, to,
                    VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT, dstStage,
                    dstAccess);
}

void recordImageReadback(const Dispatch& fn, VkCommandBuffer cmd, const Image& image,
                         VkImageLayout layout, VkPipelineStageFlags2 srcStage,
                         VkAccessFlags2 srcAccess, VkBuffer readback,
                         std::span<const VkBufferImageCopy> regions) {
    transitionImage(fn, cmd, image, layout, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, srcStage,
                    srcAccess, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_READ_BIT);
    fn.vkCmdCopyImageToBuffer(cmd, image.get(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, readback,
                              uint32_t(regions.size()), regions.data());
    transitionImage(fn, cmd, image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, layout,
                    VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_NONE,
                    VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, VK_ACCESS_2_NONE);
    hostReadBarrier(fn, cmd);
}

} // namespace hatch::vk
