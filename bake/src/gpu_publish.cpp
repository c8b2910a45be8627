// The end of a GPU-driven bake: the small mips on the GPU, one read-back of texels, cell
// results and strokes, the optional copy into the TAM image, and the Tam built from them.
#include "bake_job_impl.hpp"

#include "bake_plan.hpp"
#include "hatch/vk/one_shot.hpp"

#include <cstring>

namespace hatch::bake {

using namespace detail;

namespace {

void copyBuffer(const vk::Dispatch& fn, VkCommandBuffer cmd, const vk::Buffer& src,
                const vk::Buffer& dst, VkDeviceSize dstOffset, VkDeviceSize size) {
    if (size == 0)
        return;
    VkBufferCopy region{0, dstOffset, size};
    fn.vkCmdCopyBuffer(cmd, src.get(), dst.get(), 1, &region);
}

void imageBarrier(const vk::Dispatch& fn, VkCommandBuffer cmd, VkImage image,
                  const VkImageSubresourceRange& range, VkImageLayout from, VkImageLayout to,
                  VkPipelineStageFlags2 srcStage, VkAccessFlags2 srcAccess,
                  VkPipelineStageFlags2 dstStage, VkAccessFlags2 dstAccess, uint32_t srcFamily,
                  uint32_t dstFamily) {
    VkImageMemoryBarrier2 b{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER_2};
    b.srcStageMask = srcStage;
    b.srcAccessMask = srcAccess;
    b.dstStageMask = dstStage;
    b.dstAccessMask = dstAccess;
    b.oldLayout = from;
    b.newLayout = to;
    b.srcQueueFamilyIndex = srcFamily;
    b.dstQueueFamilyIndex = dstFamily;
    b.image = image;
    b.subresourceRange = range;
    VkDependencyInfo dep{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
    dep.imageMemoryBarrierCount = 1;
    dep.pImageMemoryBarriers = &b;
    fn.vkCmdPipelineBarrier2(cmd, &dep);
}

/// Byte offsets of the read-back buffer's parts.
struct ReadbackLayout {
    VkDeviceSize texels = 0, cells = 0, strokes = 0, size = 0;
};

ReadbackLayout readbackLayout(const GpuBakeBuffers& b, uint32_t strokes) {
    ReadbackLayout r;
    r.cells = (VkDeviceSize(b.texelBytes) + 15) / 16 * 16;
    r.strokes = r.cells + VkDeviceSize(b.cellCount) * 16;
    r.size = r.strokes + VkDeviceSize(strokes) * 16;
    return r;
}

} // namespace

Result<void> BakeJob::Impl::prepareReadback() {
    publishedStrokes = last.state.strokeCount;
    auto buffer = vk::Buffer::create(ctx().memory, readbackLayout(buffers, publishedStrokes).size,
                                     VK_BUFFER_USAGE_TRANSFER_DST_BIT, vk::MemoryUse::Readback);
    if (!buffer)
        return buffer.error();
    readback = std::move(*buffer);
    return {};
}

void BakeJob::Impl::recordPublish(VkCommandBuffer cmd) {
    const vk::Dispatch& fn = *ctx().fn;
    const GpuPipelines& pl = shared->pipelines;
    const Tam shape = makeEmptyTam(spec);
    // Mips below the coarsest TAM level, each from the next finer one.
    fn.vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pl.smallMips.get());
    for (uint32_t mip = spec.levelCount; mip < shape.mipCount; ++mip) {
        const uint32_t size = shape.mipSize(mip);
        const uint32_t words = (size * size * spec.toneCount + 3) / 4;
        const uint32_t values[2] = {mip, 1};
        fn.vkCmdPushConstants(cmd, pl.layout.get(), VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof values,
                              values);
        fn.vkCmdDispatch(cmd, (words + 63) / 64, 1, 1);
        bakeBarrier(fn, cmd);
    }
    const ReadbackLayout layout = readbackLayout(buffers, publishedStrokes);
    copyBuffer(fn, cmd, buffers.texels, readback, layout.texels, buffers.texels.size());
    copyBuffer(fn, cmd, buffers.cellResults, readback, layout.cells,
               VkDeviceSize(buffers.cellCount) * 16);
    if (publishedStrokes > 0) {
        VkBufferCopy region{0, layout.strokes, VkDeviceSize(publishedStrokes) * 16};
        fn.vkCmdCopyBuffer(cmd, buffers.strokes.get(), readback.get(), 1, &region);
    }
    if (!image)
        return;
    const VkImageSubresourceRange range = image->fullRange();
    imageBarrier(fn, cmd, image->get(), range, VK_IMAGE_LAYOUT_UNDEFINED,
                 VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_PIPELINE_STAGE_2_NONE, 0,
                 VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                 VK_QUEUE_FAMILY_IGNORED, VK_QUEUE_FAMILY_IGNORED);
    std::vector<VkBufferImageCopy> regions;
    for (uint32_t mip = 0; mip < shape.mipCount; ++mip) {
        VkBufferImageCopy r{};
        r.bufferOffset = shape.mipOffset(mip);
        r.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, mip, 0, spec.toneCount};
        r.imageExtent = {shape.mipSize(mip), shape.mipSize(mip), 1};
        regions.push_back(r);
    }
    fn.vkCmdCopyBufferToImage(cmd, buffers.texels.get(), image->get(),
                              VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, uint32_t(regions.size()),
                              regions.data());
    const bool release = options.imageQueueFamily != VK_QUEUE_FAMILY_IGNORED &&
                         options.imageQueueFamily != queueFamily;
    // To the sampling layout, visible to every later command on this queue; or released to
    // the renderer's family, which acquires it.
    imageBarrier(fn, cmd, image->get(), range, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                 VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, VK_PIPELINE_STAGE_2_COPY_BIT,
                 VK_ACCESS_2_TRANSFER_WRITE_BIT,
                 release ? VK_PIPELINE_STAGE_2_NONE : VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT,
                 release ? 0 : VK_ACCESS_2_MEMORY_READ_BIT,
                 release ? queueFamily : VK_QUEUE_FAMILY_IGNORED,
                 release ? options.imageQueueFamily : VK_QUEUE_FAMILY_IGNORED);
}

Result<void> BakeJob::Impl::assembleResult() {
    readback.invalidate();
    const ReadbackLayout layout = readbackLayout(buffers, publishedStrokes);
    const auto* bytes = static_cast<const uint8_t*>(readback.mapped());
    Tam tam = makeEmptyTam(spec);
    tam.device = ctx().deviceName;
    std::memcpy(tam.texels.data(), bytes + layout.texels, tam.texels.size());
    std::vector<uvec4> cells(buffers.cellCount);
    std::memcpy(cells.data(), bytes + layout.cells, cells.size() * sizeof(uvec4));
    std::vector<std::array<uint32_t, 4>> strokes(publishedStrokes);
    std::memcpy(strokes.data(), bytes + layout.strokes, strokes.size() * 16);
    uint32_t from = 0;
    for (uint32_t tone = 0; tone < spec.toneCount; ++tone) {
        std::vector<uint32_t> added(spec.levelCount), steps(spec.levelCount);
        for (uint32_t level = 0; level < spec.levelCount; ++level) {
            const uvec4& c = cells[tone * spec.levelCount + level];
            added[level] = c.x;
            steps[level] = c.y;
            if (c.z < from || c.z > publishedStrokes)
                return makeError("the GPU bake's cell results are inconsistent");
            for (uint32_t i = from; i < c.z; ++i) {
                const auto& s = strokes[i];
                tam.strokes.push_back({s[0], s[1], s[2], s[3], tone, level});
            }
            from = c.z;
        }
        reportTone(tam, tone, added, steps);
    }
    tam.bakeSeconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    result = std::move(tam);
    if (image) {
        TamImageState state;
        state.queueFamily = queueFamily;
        if (options.imageQueueFamily != VK_QUEUE_FAMILY_IGNORED &&
            options.imageQueueFamily != queueFamily)
            state.dstQueueFamily = options.imageQueueFamily;
        auto impl = std::make_unique<TamImage::Impl>();
        impl->image = std::move(*image);
        image.reset();
        finishedImage.emplace(std::move(impl), spec.finestSize, result->mipCount, spec.toneCount,
                              state);
    }
    return {};
}

} // namespace hatch::bake
