#include "resources/gpu_mesh.hpp"

#include "hatch/vk/transfer.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <vector>

namespace hatch::detail {

namespace {

template <class T> std::span<const uint8_t> bytesOf(const std::vector<T>& values) {
    return {reinterpret_cast<const uint8_t*>(values.data()), values.size() * sizeof(T)};
}

/// A device-local buffer for `bytes` and the staging buffer that fills it.
struct StagedBuffer {
    vk::Buffer stage;
    vk::Buffer device;
};

Result<StagedBuffer> stagedBuffer(const vk::MemoryContext& memory, std::span<const uint8_t> bytes,
                                  VkBufferUsageFlags usage) {
    auto stage = vk::makeStagingBuffer(memory, bytes);
    if (!stage)
        return stage.error();
    auto device = vk::Buffer::create(memory, bytes.size(), usage | VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                                     vk::MemoryUse::Device);
    if (!device)
        return device.error();
    return StagedBuffer{std::move(*stage), std::move(*device)};
}

float boundingSize(const MeshData& mesh) {
    float lo[3] = {1e30f, 1e30f, 1e30f}, hi[3] = {-1e30f, -1e30f, -1e30f};
    for (const Vertex& v : mesh.vertices)
        for (int a = 0; a < 3; ++a) {
            lo[a] = std::min(lo[a], v.position[a]);
            hi[a] = std::max(hi[a], v.position[a]);
        }
    const float size = std::max({hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]});
    return size > 0 && std::isfinite(size) ? size : 1.0f;
}

} // namespace

Result<GpuMesh> uploadGpuMesh(const vk::MemoryContext& memory, const vk::Dispatch& fn,
                              const MeshData& mesh, const SubmitOnce& submit) {
    auto vertices = stagedBuffer(memory, bytesOf(mesh.vertices), VK_BUFFER_USAGE_VERTEX_BUFFER_BIT);
    if (!vertices)
        return vertices.error();
    auto indices = stagedBuffer(memory, bytesOf(mesh.indices), VK_BUFFER_USAGE_INDEX_BUFFER_BIT);
    if (!indices)
        return indices.error();
    std::optional<StagedBuffer> skin;
    if (!mesh.skin.empty()) {
        auto staged = stagedBuffer(memory, bytesOf(mesh.skin), VK_BUFFER_USAGE_VERTEX_BUFFER_BIT);
        if (!staged)
            return staged.error();
        skin = std::move(*staged);
    }
    std::optional<StagedBuffer> patchCoords;
    if (!mesh.patchCoords.empty()) {
        auto staged =
            stagedBuffer(memory, bytesOf(mesh.patchCoords), VK_BUFFER_USAGE_VERTEX_BUFFER_BIT);
        if (!staged)
            return staged.error();
        patchCoords = std::move(*staged);
    }
    std::optional<StagedBuffer> colors;
    if (!mesh.colors.empty()) {
        auto staged = stagedBuffer(memory, bytesOf(mesh.colors), VK_BUFFER_USAGE_VERTEX_BUFFER_BIT);
        if (!staged)
            return staged.error();
        colors = std::move(*staged);
    }
    auto r = submit([&](VkCommandBuffer cmd) {
        for (const StagedBuffer* b :
             {&*vertices, &*indices, skin ? &*skin : nullptr, patchCoords ? &*patchCoords : nullptr,
              colors ? &*colors : nullptr})
            if (b) {
                const VkBufferCopy all{0, 0, b->device.size()};
                fn.vkCmdCopyBuffer(cmd, b->stage.get(), b->device.get(), 1, &all);
            }
        VkMemoryBarrier2 barrier{VK_STRUCTURE_TYPE_MEMORY_BARRIER_2};
        barrier.srcStageMask = VK_PIPELINE_STAGE_2_COPY_BIT;
        barrier.srcAccessMask = VK_ACCESS_2_TRANSFER_WRITE_BIT;
        barrier.dstStageMask = VK_PIPELINE_STAGE_2_VERTEX_INPUT_BIT;
        barrier.dstAccessMask = VK_ACCESS_2_VERTEX_ATTRIBUTE_READ_BIT | VK_ACCESS_2_INDEX_READ_BIT;
        VkDependencyInfo dep{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
        dep.memoryBarrierCount = 1;
        dep.pMemoryBarriers = &barrier;
        fn.vkCmdPipelineBarrier2(cmd, &dep);
    });
    if (!r)
        return r.error();
    GpuMesh gpu;
    gpu.vertices = std::move(vertices->device);
    gpu.indices = std::move(indices->device);
    gpu.indexCount = uint32_t(mesh.indices.size());
    gpu.hasUvs = mesh.hasUvs;
    gpu.uvsFitAuto = measureUvQuality(mesh).fitForAuto;
    if (skin) {
        gpu.skin = std::move(skin->device);
        gpu.jointCount = mesh.jointCount;
    }
    if (patchCoords)
        gpu.patchCoords = std::move(patchCoords->device);
    if (colors)
        gpu.colors = std::move(colors->device);
    gpu.boundingSize = boundingSize(mesh);
    return gpu;
}

} // namespace hatch::detail
