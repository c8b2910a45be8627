#include "gpu_step.hpp"

#include "bake_plan.hpp"
#include "gpu_timer.hpp"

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

void recordStep(const GpuContext& ctx, const GpuPipelines& pl, VkCommandBuffer cmd,
                const TamSpec& spec, const CellParams& params, GpuTimer* timer) {
    const vk::Dispatch& fn = *ctx.device.fn;
    const uint32_t level = params.level;
    const uint32_t receiving = spec.levelCount - level;
    const uint32_t finestLog = log2u(spec.finestSize);
    const uint32_t largeStages = finestLog > kSmallPyramidLog ? finestLog - kSmallPyramidLog : 0;
    auto bind = [&](const vk::ComputePipeline& p) {
        fn.vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, p.get());
    };
    const uint32_t itemsPerInvocation = ctx.itemsPerInvocation;
    auto push = [&](uint32_t stage) {
        const uint32_t values[2] = {stage, itemsPerInvocation};
        fn.vkCmdPushConstants(cmd, pl.layout.get(), VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof values,
                              values);
    };
    auto groups = [](uint32_t n, uint32_t g) { return (n + g - 1) / g; };
    auto mark = [&](BakePass pass) {
        if (timer != nullptr)
            timer->mark(cmd, pass);
    };

    mark(BakePass::Pyramid);
    // Large REDUCE stages (the first separable), every small stage in one workgroup, then
    // the large EXPAND stages back up to the weight map (the last separable). Lavapipe pays
    // ~40 µs per dispatch, so only the full-size stage is split in two.
    auto pass = [&](const vk::ComputePipeline& p, uint32_t k, PyramidPass which) {
        bind(p);
        push(k);
        // z slices are the receiving levels; x covers the largest (the finest) level's items.
        const uint32_t items = pyramidPassItems(spec, spec.levelCount - 1, k, which);
        fn.vkCmdDispatch(cmd, groups(items, 64 * itemsPerInvocation), 1, receiving);
        vk::computeBarrier(fn, cmd);
    };
    pass(pl.reduceH, 0, PyramidPass::ReduceH);
    pass(pl.reduceV, 0, PyramidPass::ReduceV);
    for (uint32_t k = 1; k < largeStages; ++k)
        pass(pl.reduce, k, PyramidPass::Reduce);
    bind(pl.pyramidSmall);
    fn.vkCmdDispatch(cmd, 1, 1, 1);
    vk::computeBarrier(fn, cmd);
    for (uint32_t k = largeStages - 1; k >= 1; --k)
        pass(pl.expand, k, PyramidPass::Expand);
    pass(pl.expandH, 0, PyramidPass::ExpandH);
    pass(pl.expandV, 0, PyramidPass::ExpandV);
    mark(BakePass::Score);
    bind(pl.score);
    // 64-invocation workgroups hold 64 / subgroupSize candidates (one per subgroup).
    fn.vkCmdDispatch(cmd, groups(params.candidateCount, 64 / ctx.maxSubgroupSize), 1, 1);
    vk::computeBarrier(fn, cmd);
    mark(BakePass::Select);
    bind(pl.select);
    fn.vkCmdDispatch(cmd, 1, 1, 1);
    vk::computeBarrier(fn, cmd);
    mark(BakePass::Draw);
    bind(pl.draw);
    fn.vkCmdDispatch(cmd, groups(spec.finestSize, 64), receiving, 1);
    vk::computeBarrier(fn, cmd);
    mark(BakePass::End);
}

} // namespace hatch::bake::detail
