#include "gpu_step.hpp"

#include "bake_plan.hpp"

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

std::vector<SlotDispatch> slotDispatches(const GpuContext& ctx, const GpuPipelines& pl,
                                         const TamSpec& spec) {
    auto groups = [](uint32_t n, uint32_t g) { return (n + g - 1) / g; };
    const uint32_t flat = 64 * ctx.itemsPerInvocation; // items per workgroup of a flat pass
    std::vector<SlotDispatch> out;
    uint32_t texels = 0;
    for (uint32_t l = 0; l < spec.levelCount; ++l)
        texels += levelSize(spec, l) * levelSize(spec, l);
    out.push_back({&pl.snapshot, 0, {groups(texels / 4, flat), 1, 1, 0}, BakePass::Control});

    // Large REDUCE stages (the first separable), every small stage in one workgroup, then
    // the large EXPAND stages back up to the weight map (the last separable). Lavapipe pays
    // ~40 µs per dispatch, so only the full-size stage is split in two. z slices are the
    // receiving levels; x covers the largest (the finest) level's items.
    const uint32_t finestLog = log2u(spec.finestSize);
    const uint32_t largeStages = finestLog > kSmallPyramidLog ? finestLog - kSmallPyramidLog : 0;
    auto pass = [&](const vk::ComputePipeline& p, uint32_t k, PyramidPass which) {
        const uint32_t items = pyramidPassItems(spec, spec.levelCount - 1, k, which);
        out.push_back(
            {&p, k, {groups(items, flat), 1, 1, HATCH_GROUPS_Z_RECEIVING}, BakePass::Pyramid});
    };
    pass(pl.reduceH, 0, PyramidPass::ReduceH);
    pass(pl.reduceV, 0, PyramidPass::ReduceV);
    for (uint32_t k = 1; k < largeStages; ++k)
        pass(pl.reduce, k, PyramidPass::Reduce);
    out.push_back({&pl.pyramidSmall, 0, {1, 1, 1, 0}, BakePass::Pyramid});
    for (uint32_t k = largeStages - 1; k >= 1; --k)
        pass(pl.expand, k, PyramidPass::Expand);
    pass(pl.expandH, 0, PyramidPass::ExpandH);
    pass(pl.expandV, 0, PyramidPass::ExpandV);
    // 64-invocation workgroups hold 64 / subgroupSize candidates (one per subgroup).
    out.push_back({&pl.score,
                   0,
                   {64 / ctx.maxSubgroupSize, 1, 1, HATCH_GROUPS_X_CANDIDATES},
                   BakePass::Score});
    out.push_back({&pl.select, 0, {1, 1, 1, 0}, BakePass::Select});
    out.push_back({&pl.draw,
                   0,
                   {groups(spec.finestSize, 64), 1, 1, HATCH_GROUPS_Y_RECEIVING},
                   BakePass::Draw});
    return out;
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

void recordSlots(const GpuContext& ctx, const GpuPipelines& pl, const GpuBakeBuffers& buf,
                 const std::vector<SlotDispatch>& dispatches, VkCommandBuffer cmd, uint32_t count,
                 GpuTimer* timer) {
    const vk::Dispatch& fn = *ctx.device.fn;
    const uint32_t items = ctx.itemsPerInvocation;
    auto mark = [&](BakePass pass) {
        if (timer != nullptr)
            timer->mark(cmd, pass);
    };
    for (uint32_t slot = 0; slot < count; ++slot) {
        mark(BakePass::Control);
        fn.vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pl.control.get());
        fn.vkCmdDispatch(cmd, 1, 1, 1);
        bakeBarrier(fn, cmd);
        BakePass current = BakePass::Control;
        for (uint32_t i = 0; i < dispatches.size(); ++i) {
            const SlotDispatch& d = dispatches[i];
            if (d.pass != current) {
                mark(d.pass);
                current = d.pass;
            }
            fn.vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, d.pipeline->get());
            const uint32_t values[2] = {d.stage, items};
            fn.vkCmdPushConstants(cmd, pl.layout.get(), VK_SHADER_STAGE_COMPUTE_BIT, 0,
                                  sizeof values, values);
            ctx.job->vkCmdDispatchIndirect(cmd, buf.control.get(), controlArgsOffset(i));
            bakeBarrier(fn, cmd);
        }
        mark(BakePass::End);
    }
}

} // namespace hatch::bake::detail
