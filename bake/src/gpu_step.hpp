// Recording of one bake step: pyramid (REDUCE then EXPAND stages) → score → select → draw.
#pragma once

#include "gpu_resources.hpp"

namespace hatch::bake::detail {

class GpuTimer;

/// log2 of the largest pyramid input handled by the single-workgroup small-stage pass
/// (HATCH_SMALL_LOG in bake_bindings.glsl). Lavapipe runs a workgroup on one thread and its
/// barriers are costly, so only the tiniest stages go there.
inline constexpr uint32_t kSmallPyramidLog = 3;

/// The separable passes of a large pyramid stage (HATCH_PASS_* in bake_bindings.glsl).
/// Stage 0 (the largest) runs separable (H then V); the other large stages run direct.
enum class PyramidPass : uint32_t {
    ReduceH = 0,
    ReduceV = 1,
    ExpandH = 2,
    ExpandV = 3,
    Reduce = 4,
    Expand = 5
};

/// Items (flat dispatch size) of `pass` at large stage k (input above 2^kSmallPyramidLog
/// square) over the receiving levels of `level`; 0 when no level has such a stage.
uint32_t pyramidPassItems(const TamSpec& spec, uint32_t level, uint32_t k, PyramidPass pass);

/// Records one step of the cell whose parameters and descriptor set are bound. `timer` may be
/// null; when given it brackets the pyramid, score, select and draw passes with timestamps.
void recordStep(const GpuContext& ctx, const GpuPipelines& pl, VkCommandBuffer cmd,
                const TamSpec& spec, const CellParams& params, GpuTimer* timer);

} // namespace hatch::bake::detail
