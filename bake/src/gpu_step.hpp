// Recording of step slots. A slot is control.comp (which picks the cell and the group counts
// on the GPU), the column snapshot, and one bake step: pyramid (REDUCE then EXPAND stages) →
// score → select → draw, every pass an indirect dispatch whose group counts control.comp
// wrote (all zero once the bake is done, so slots past the end cost only their commands).
// A slot is recorded whole, or split into sub-steps that may go into different command
// buffers (a host's frames): the state between them stays in the job's GPU buffers.
#pragma once

#include "gpu_resources.hpp"
#include "gpu_timer.hpp"

#include <vector>

namespace hatch::bake::detail {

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

/// Which recording of a slot issues a dispatch: both, only the whole slot (recordSlots), or
/// only the slot split into sub-steps (recordSubSteps). Scoring is one dispatch in a whole
/// slot and several candidate ranges in a split one; every other pass is shared, so both
/// recordings run the same shader work on the same data in the same order.
enum class SlotUse { Both, Whole, Split };

/// One indirect dispatch of a slot: its pipeline, push constants and group-count template.
struct SlotDispatch {
    const vk::ComputePipeline* pipeline = nullptr;
    uint32_t stage = 0; ///< push constant `stage` (scoring: first candidate)
    uint32_t items = 0; ///< push constant `items` (scoring: candidates in range)
    uvec4 groups;       ///< template for control.comp (x, y, z, HATCH_GROUPS_* flags)
    BakePass pass = BakePass::Control; ///< what the timer books it as
    SlotUse use = SlotUse::Both;
    uint32_t subStep = 0; ///< the sub-step of a split slot that issues it (Both, Split)
};

/// The dispatches of a step slot and how a split slot groups them into sub-steps.
struct SlotPlan {
    /// In recording order; entry i uses indirect arguments i (HATCH_DISPATCH_SNAPSHOT first).
    std::vector<SlotDispatch> dispatches;
    /// Sub-steps of a split slot: control + snapshot + the REDUCE stages; the EXPAND stages;
    /// then one per scoring range, the last with select and draw.
    uint32_t subSteps = 1;
};

/// The slot of `spec`; scoring ranges of at most `rangeCandidates` (GpuBakeOptions::
/// subStepCandidates) in a split slot.
SlotPlan slotPlan(const GpuContext& ctx, const GpuPipelines& pl, const TamSpec& spec,
                  uint32_t rangeCandidates);

/// The group-count templates of `dispatches`, for the control block.
std::vector<uvec4> dispatchTemplates(const std::vector<SlotDispatch>& dispatches);

/// Records `count` whole step slots; the descriptor set is bound by the caller. `timer` may
/// be null; when given it brackets the control, pyramid, score, select and draw passes
/// with timestamps.
void recordSlots(const GpuContext& ctx, const GpuPipelines& pl, const GpuBakeBuffers& buf,
                 const SlotPlan& plan, VkCommandBuffer cmd, uint32_t count, GpuTimer* timer);

/// Records `count` sub-steps of split slots, starting at sub-step `first` of the current slot
/// (0: a new slot, which begins with control.comp) and running on into the next slots.
void recordSubSteps(const GpuContext& ctx, const GpuPipelines& pl, const GpuBakeBuffers& buf,
                    const SlotPlan& plan, VkCommandBuffer cmd, uint32_t first, uint32_t count,
                    GpuTimer* timer);

/// A memory barrier from compute and transfer writes to compute, transfer and indirect
/// argument reads.
void bakeBarrier(const vk::Dispatch& fn, VkCommandBuffer cmd);

} // namespace hatch::bake::detail
