// Transfers between buffers and images, recorded into a caller's command buffer.
//
// Contract: the image's whole subresource range is in `from` layout (UNDEFINED discards its
// contents) and no other work accesses it. After an upload it is in `to` layout, with the
// transfer write made visible to `dstStage` / `dstAccess`. After a readback copy, the buffer
// is visible to host reads once the command buffer completes.
#pragma once

#include "hatch/vk/buffer.hpp"
#include "hatch/vk/image.hpp"

#include <span>
#include <vector>

namespace hatch::vk {

/// Tightly packed regions for every mip level and layer of `image`, mip-major (all layers
/// of mip 0, then mip 1 …), one byte per texel per `texelBytes`.
std::vector<VkBufferImageCopy> packedRegions(const ImageDesc& image, uint32_t texelBytes);

/// Bytes of the packed data packedRegions() describes.
VkDeviceSize packedSize(const ImageDesc& image, uint32_t texelBytes);

/// A host-visible buffer holding `bytes` (usage TRANSFER_SRC).
Result<Buffer> makeStagingBuffer(const MemoryContext& ctx, std::span<const uint8_t> bytes);

/// Image layout transition of the whole image.
void transitionImage(const Dispatch& fn, VkCommandBuffer cmd, const Image& image,
                     VkImageLayout from, VkImageLayout to, VkPipelineStageFlags2 srcStage,
                     VkAccessFlags2 srcAccess, VkPipelineStageFlags2 dstStage,
                     VkAccessFlags2 dstAccess);

/// Copies `regions` of `staging` into `image`, leaving it in `to` layout.
void recordImageUpload(const Dispatch& fn, VkCommandBuffer cmd, VkBuffer staging,
                       const Image& image, std::span<const VkBufferImageCopy> regions,
                       VkImageLayout from, VkImageLayout to, VkPipelineStageFlags2 dstStage,
                       VkAccessFlags2 dstAccess);

/// Copies `image` (in `layout`, whose last writer is `srcStage` / `srcAccess`) into
/// `readback` and makes the copy visible to the host; the image returns to `layout`.
void recordImageReadback(const Dispatch& fn, VkCommandBuffer cmd, const Image& image,
                         VkImageLayout layout, VkPipelineStageFlags2 srcStage,
                         VkAccessFlags2 srcAccess, VkBuffer readback,
                         std::span<const VkBufferImageCopy> regions);

} // namespace hatch::vk
