#include "gpu_step.hpp"

#include "bake_plan.hpp"

#include <algorithm>

namespace hatch::bake::detail {

uint32_t pyramidPassItems(const TamSpec& spec, uint32_t level, uint32_t k, PyramidPass pass) {
    uint32_t items = 0;
    for (uint32_t l = level; l < spec.levelCount; ++l) {
        const uint32_t sizeLog = log2u(levelSize(spec, l));
        if (sizeLog <= kSmallPyramidLog || k >= sizeLog - kSmallPyramidLog)
            continue;
        const bool separable = uint32_t(pass) <= uint32_t(PyramidPass::ExpandV);
        if (separable != (k == 0))
            continue;
        const uint32_t srcLog = sizeLog - k;
        uint32_t itemsLog = 2 * srcLog - 1; // ReduceH, ExpandH
        if (pass == PyramidPass::ReduceV || pass == PyramidPass::Reduce)
            itemsLog = 2 * (srcLog - 1);
        else if (pass == PyramidPass::ExpandV || pass == PyramidPass::Expand)
            itemsLog = 2 * srcLog;
        items += 1u << itemsLog;
    }
    return items;
}

SlotPlan slotPlan(const GpuContext& ctx, const GpuPipelines& pl, const TamSpec& spec,
                  uint32_t rangeCandidates) {
    auto groups = [](uint32_t n, uint32_t g) { return (n + g - 1) / g; };
    const uint32_t items = ctx.itemsPerInvocation;
    const uint32_t flat = 64 * items; // items per workgroup of a flat pass
    SlotPlan plan;
    std::vector<SlotDispatch>& out = plan.dispatches;
    uint32_t texels = 0;
    for (uint32_t l = 0; l < spec.levelCount; ++l)
        texels += levelSize(spec, l) * levelSize(spec, l);
    out.push_back({&pl.snapshot, 0, items, {groups(texels / 4, flat), 1, 1, 0}, BakePass::Control});

    // Large REDUCE stages (the first separable), every small stage in one workgroup, then
    // the large EXPAND stages back up to the weight map (the last separable). Lavapipe pays
    // ~40 µs per dispatch, so only the full-size stage is split in two. z slices are the
    // receiving levels; x covers the largest (the finest) level's items. A split slot runs
    // the REDUCE stages in its first sub-step (with control and snapshot), the rest of the
    // pyramid in its second.
    const uint32_t finestLog = log2u(spec.finestSize);
    const uint32_t largeStages = finestLog > kSmallPyramidLog ? finestLog - kSmallPyramidLog : 0;
    auto pass = [&](const vk::ComputePipeline& p, uint32_t k, PyramidPass which, uint32_t sub) {
        const uint32_t n = pyramidPassItems(spec, spec.levelCount - 1, k, which);
        out.push_back({&p,
                       k,
                       items,
                       {groups(n, flat), 1, 1, HATCH_GROUPS_Z_RECEIVING},
                       BakePass::Pyramid,
                       SlotUse::Both,
                       sub});
    };
    pass(pl.reduceH, 0, PyramidPass::ReduceH, 0);
    pass(pl.reduceV, 0, PyramidPass::ReduceV, 0);
    for (uint32_t k = 1; k < largeStages; ++k)
        pass(pl.reduce, k, PyramidPass::Reduce, 0);
    out.push_back({&pl.pyramidSmall, 0, items, {1, 1, 1, 0}, BakePass::Pyramid, SlotUse::Both, 1});
    for (uint32_t k = largeStages - 1; k >= 1; --k)
        pass(pl.expand, k, PyramidPass::Expand, 1);
    pass(pl.expandH, 0, PyramidPass::ExpandH, 1);
    pass(pl.expandV, 0, PyramidPass::ExpandV, 1);

    // Scoring: 64-invocation workgroups hold 64 / subgroupSize candidates (one per subgroup).
    // A whole slot scores every candidate in one dispatch; a split one in ranges of at most
    // rangeCandidates (rounded up to a multiple of a workgroup's), one sub-step each.
    const uint32_t perGroup = 64 / ctx.maxSubgroupSize;
    out.push_back({&pl.score,
                   0,
                   ~0u,
                   {perGroup, 1, 1, HATCH_GROUPS_X_CANDIDATES},
                   BakePass::Score,
                   SlotUse::Whole,
                   0});
    uint32_t maxCandidates = 1;
    for (uint32_t t = 0; t < spec.toneCount; ++t)
        maxCandidates = std::max(maxCandidates, candidatesForTone(spec, t));
    const uint32_t room = HATCH_MAX_DISPATCHES - uint32_t(out.size()) - 2; // select, draw
    const uint32_t wanted =
        std::clamp(groups(maxCandidates, std::max(rangeCandidates, 1u)), 1u, room);
    const uint32_t range = groups(groups(maxCandidates, wanted), perGroup) * perGroup;
    const uint32_t parts = groups(maxCandidates, range); // none left empty by the rounding
    for (uint32_t p = 0; p < parts; ++p)
        out.push_back({&pl.score,
                       p * range,
                       range,
                       {perGroup, p * range, range, HATCH_GROUPS_X_CANDIDATE_RANGE},
                       BakePass::Score,
                       SlotUse::Split,
                       2 + p});
    const uint32_t last = 2 + parts - 1;
    out.push_back({&pl.select, 0, items, {1, 1, 1, 0}, BakePass::Select, SlotUse::Both, last});
    out.push_back({&pl.draw,
                   0,
                   items,
                   {groups(spec.finestSize, 64), 1, 1, HATCH_GROUPS_Y_RECEIVING},
                   BakePass::Draw,
                   SlotUse::Both,
                   last});
    plan.subSteps = last + 1;
    return plan;
}

std::vector<uvec4> dispatchTemplates(const std::vector<SlotDispatch>& dispatches) {
    std::vector<uvec4> out;
    for (const SlotDispatch& d : dispatches)
        out.push_back(d.groups);
    return out;
}

void bakeBarrier(const vk::Dispatch& fn, VkCommandBuffer cmd) {
    VkMemoryBarrier2 barrier{VK_STRUCTURE_TYPE_MEMORY_BARRIER_2};
    barrier.srcStageMask =
        VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT | VK_PIPELINE_STAGE_2_TRANSFER_BIT;
    barrier.srcAccessMask = VK_ACCESS_2_SHADER_WRITE_BIT | VK_ACCESS_2_TRANSFER_WRITE_BIT;
    barrier.dstStageMask = VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT |
                           VK_PIPELINE_STAGE_2_TRANSFER_BIT | VK_PIPELINE_STAGE_2_DRAW_INDIRECT_BIT;
    barrier.dstAccessMask = VK_ACCESS_2_SHADER_READ_BIT | VK_ACCESS_2_SHADER_WRITE_BIT |
                            VK_ACCESS_2_TRANSFER_READ_BIT | VK_ACCESS_2_TRANSFER_WRITE_BIT |
                            VK_ACCESS_2_INDIRECT_COMMAND_READ_BIT;
    VkDependencyInfo dep{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
    dep.memoryBarrierCount = 1;
    dep.pMemoryBarriers = &barrier;
    fn.vkCmdPipelineBarrier2(cmd, &dep);
}

namespace {

/// Records the dispatches of one slot that `issue` selects, after control.comp when
/// `control` (the start of the slot).
template <typename Issue>
void recordDispatches(const GpuContext& ctx, const GpuPipelines& pl, const GpuBakeBuffers& buf,
                      const SlotPlan& plan, VkCommandBuffer cmd, bool control, GpuTimer* timer,
                      Issue issue) {
    const vk::Dispatch& fn = *ctx.device.fn;
    auto mark = [&](BakePass pass) {
        if (timer != nullptr)
            timer->mark(cmd, pass);
    };
    BakePass current = BakePass::End;
    if (control) {
        mark(BakePass::Control);
        current = BakePass::Control;
        fn.vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pl.control.get());
        fn.vkCmdDispatch(cmd, 1, 1, 1);
        bakeBarrier(fn, cmd);
    }
    for (uint32_t i = 0; i < plan.dispatches.size(); ++i) {
        const SlotDispatch& d = plan.dispatches[i];
        if (!issue(d))
            continue;
        if (d.pass != current) {
            mark(d.pass);
            current = d.pass;
        }
        fn.vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, d.pipeline->get());
        const uint32_t values[2] = {d.stage, d.items};
        fn.vkCmdPushConstants(cmd, pl.layout.get(), VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof values,
                              values);
        ctx.job->vkCmdDispatchIndirect(cmd, buf.control.get(), controlArgsOffset(i));
        bakeBarrier(fn, cmd);
    }
    mark(BakePass::End);
}

} // namespace

void recordSlots(const GpuContext& ctx, const GpuPipelines& pl, const GpuBakeBuffers& buf,
                 const SlotPlan& plan, VkCommandBuffer cmd, uint32_t count, GpuTimer* timer) {
    for (uint32_t slot = 0; slot < count; ++slot)
        recordDispatches(ctx, pl, buf, plan, cmd, true, timer,
                         [](const SlotDispatch& d) { return d.use != SlotUse::Split; });
}

void recordSubSteps(const GpuContext& ctx, const GpuPipelines& pl, const GpuBakeBuffers& buf,
                    const SlotPlan& plan, VkCommandBuffer cmd, uint32_t first, uint32_t count,
                    GpuTimer* timer) {
    for (uint32_t n = 0; n < count; ++n) {
        const uint32_t sub = (first + n) % plan.subSteps;
        recordDispatches(ctx, pl, buf, plan, cmd, sub == 0, timer, [sub](const SlotDispatch& d) {
            return d.use != SlotUse::Whole && d.subStep == sub;
        });
    }
}

} // namespace hatch::bake::detail
