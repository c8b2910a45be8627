// Recording of one bake step: pyramid (REDUCE then EXPAND stages) → score → select → draw.
#pragma once

#include "gpu_resources.hpp"

namespace hatch::bake::detail {

class GpuTimer;

/// log2 of the largest pyramid input handled by the single-workgroup small-stage pass
/// (HATCH_SMALL_LOG in bake_bindings.glsl).
inline constexpr uint32_t kSmallPyramidLog = 6;

/// Items (flat dispatch size) of large pyramid stage k (input above 2^kSmallPyramidLog
/// square) over the receiving levels of `level`; 0 when no level has such a stage.
uint32_t pyramidStageItems(const TamSpec& spec, uint32_t level, uint32_t k, bool expandStage);

/// Records one step of the cell whose parameters and descriptor set are bound. `timer` may be
/// null; when given it brackets the pyramid, score, select and draw passes with timestamps.
void recordStep(const GpuContext& ctx, const GpuPipelines& pl, VkCommandBuffer cmd,
                const TamSpec& spec, const CellParams& params, GpuTimer* timer);

} // namespace hatch::bake::detail
