// Vulkan objects of the GPU baker: the device context, the pipelines, and one bake's buffers.
#pragma once

#include "bake_control.hpp"
#include "hatch/bake/tam_spec.hpp"
#include "hatch/device.hpp"
#include "hatch/vk/buffer.hpp"
#include "hatch/vk/compute_pipeline.hpp"
#include "hatch/vk/one_shot.hpp"
#include "job_dispatch.hpp"
#include "tam_math.hpp"

#include <array>
#include <memory>
#include <string>

namespace hatch::bake::detail {

inline constexpr uint32_t kPyramidSlots = 12; // HATCH_PYRAMID_SLOTS in bake_bindings.glsl
inline constexpr uint32_t kBindingCount = 17;
inline constexpr uint32_t kCpuItemsPerInvocation = 16;

struct GpuContext {
    std::unique_ptr<vk::Dispatch> fn; // stable address for DeviceRef
    std::unique_ptr<JobDispatch> job; // the job's extra entry points (stable address)
    vk::DeviceRef device;
    vk::MemoryContext memory;
    VkQueue queue = VK_NULL_HANDLE;
    uint32_t queueFamily = 0;
    double timestampPeriodNs = 0;    ///< 0 when the queue cannot write timestamps
    uint32_t itemsPerInvocation = 1; ///< texels per invocation in flat pyramid passes
    uint32_t maxSubgroupSize = 1;    ///< candidates per 64-wide score workgroup = 64 / this
    uint32_t maxTexelBufferElements = 0;
    std::string deviceName;

    static Result<GpuContext> create(const DeviceHandles& handles);
};

struct GpuPipelines {
    vk::Unique<VkDescriptorSetLayout> setLayout;
    vk::Unique<VkPipelineLayout> layout;
    vk::ComputePipeline control, snapshot, smallMips, reduceH, reduceV, reduce, pyramidSmall,
        expand, expandH, expandV, score, select, draw;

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

/// What the CPU reads back after each piece of recorded work: the control block and the
/// current cell's state.
struct BakeStatus {
    BakeControl control;
    CellState state;
};

/// One bake's device buffers. Created by GpuBaker::begin, destroyed with the job.
struct GpuBakeBuffers {
    vk::Buffer params;  // device CellParams of the current cell (control.comp copies it)
    vk::Buffer state;   // device CellState
    vk::Buffer images;  // device darkness, all levels
    vk::Buffer pyramid; // device pyramids and weight maps
    vk::Buffer layout;  // host-visible LevelLayout
    vk::Buffer scores;  // device CandidateScore per candidate
    vk::Buffer strokes; // device uvec4 per stroke
    vk::Buffer trig;    // host-visible tables
    vk::Buffer profile;
    vk::Buffer cellTable;   // host-visible CellParams of every cell, tone-major
    vk::Buffer control;     // device BakeControl (also the indirect dispatch arguments)
    vk::Buffer cellResults; // device uvec4 per cell: added, steps, strokes in total
    vk::Buffer texels;      // device 8-bit TAM texels, Tam::texels layout, padded to words
    JobBufferView trigView, profileView, imagesView, pyramidView, paramsView, stateView; // reads
    vk::Unique<VkDescriptorPool> pool;
    VkDescriptorSet set = VK_NULL_HANDLE;
    BakeControl controlInit{}; // the static part, uploaded by recordClear
    uint32_t cellCount = 0;
    uint32_t texelBytes = 0; // Tam::texels size
    uint32_t strokeCapacity = 0;

    static Result<GpuBakeBuffers> create(const GpuContext& ctx, const GpuPipelines& pl,
                                         const TamSpec& spec, const TamTables& tables,
                                         std::span<const uvec4> dispatchTemplates);

    /// Zeroes the working state and uploads the control block's static part.
    void recordClear(const GpuContext& ctx, VkCommandBuffer cmd) const;
    /// Copies the control block and the cell state to `dst` at `offset` (a BakeStatus).
    void recordStatusCopy(const GpuContext& ctx, VkCommandBuffer cmd, const vk::Buffer& dst,
                          VkDeviceSize offset) const;
};

} // namespace hatch::bake::detail
