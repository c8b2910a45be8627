// Vulkan objects of the GPU baker: the device context, the pipelines, and one bake's buffers.
#pragma once

#include "hatch/bake/tam_spec.hpp"
#include "hatch/device.hpp"
#include "hatch/vk/buffer.hpp"
#include "hatch/vk/compute_pipeline.hpp"
#include "hatch/vk/one_shot.hpp"
#include "tam_math.hpp"

#include <array>
#include <memory>
#include <string>

namespace hatch::bake::detail {

inline constexpr uint32_t kPyramidSlots = 12; // HATCH_PYRAMID_SLOTS in bake_bindings.glsl
inline constexpr uint32_t kBindingCount = 9;
inline constexpr uint32_t kCpuItemsPerInvocation = 16;

struct GpuContext {
    std::unique_ptr<vk::Dispatch> fn; // stable address for DeviceRef
    vk::DeviceRef device;
    vk::MemoryContext memory;
    VkQueue queue = VK_NULL_HANDLE;
    uint32_t queueFamily = 0;
    double timestampPeriodNs = 0;    ///< 0 when the queue cannot write timestamps
    uint32_t itemsPerInvocation = 1; ///< texels per invocation in flat pyramid passes
    uint32_t maxSubgroupSize = 1;    ///< candidates per 64-wide score workgroup = 64 / this
    std::string deviceName;

    static Result<GpuContext> create(const DeviceHandles& handles);
};

struct GpuPipelines {
    vk::Unique<VkDescriptorSetLayout> setLayout;
    vk::Unique<VkPipelineLayout> layout;
    vk::ComputePipeline beginCell, reduceH, reduceV, reduce, pyramidSmall, expand, expandH, expandV,
        score, select, draw;

    static Result<GpuPipelines> create(const GpuContext& ctx);
};

/// Layout buffer contents (binding 4).
struct LevelLayout {
    uint32_t imageOffset[HATCH_MAX_LEVELS];
    uint32_t sizeLog[HATCH_MAX_LEVELS];
    uint32_t reduceOffset[HATCH_MAX_LEVELS * kPyramidSlots];
    uint32_t expandOffset[HATCH_MAX_LEVELS * kPyramidSlots];
    uint32_t tmpOffset[HATCH_MAX_LEVELS];
};

struct GpuBakeBuffers {
    vk::Buffer params;  // host-visible CellParams
    vk::Buffer state;   // device CellState
    vk::Buffer images;  // device darkness, all levels
    vk::Buffer pyramid; // device pyramids and weight maps
    vk::Buffer layout;  // host-visible LevelLayout
    vk::Buffer scores;  // device CandidateScore per candidate
    vk::Buffer strokes; // device uvec4 per stroke
    vk::Buffer trig;    // host-visible tables
    vk::Buffer profile;
    vk::Buffer readback; // host-visible: state, strokes, images
    vk::Unique<VkDescriptorPool> pool;
    VkDescriptorSet set = VK_NULL_HANDLE;
    std::array<uint32_t, HATCH_MAX_LEVELS> imageOffset{};
    uint32_t imageTexels = 0;
    uint32_t candidateCapacity = 0;
    uint32_t strokeCapacity = 0;

    static Result<GpuBakeBuffers> create(const GpuContext& ctx, const GpuPipelines& pl,
                                         const TamSpec& spec, const TamTables& tables);

    void recordClear(const GpuContext& ctx, VkCommandBuffer cmd) const;
    void recordStateReadback(const GpuContext& ctx, VkCommandBuffer cmd) const;
    void recordStrokeReadback(const GpuContext& ctx, VkCommandBuffer cmd, uint32_t from,
                              uint32_t to) const;
    void recordImageReadback(const GpuContext& ctx, VkCommandBuffer cmd) const;
    CellState readState() const;
    std::vector<std::array<uint32_t, 4>> readStrokes(uint32_t from, uint32_t to) const;
    std::vector<uint32_t> readImages() const;
};

} // namespace hatch::bake::detail
