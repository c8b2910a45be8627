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
        const uint32_t srcLog = sizeLog - k;
        const uint32_t itemsLog = pass == PyramidPass::ReduceV   ? 2 * (srcLog - 1)
                                  : pass == PyramidPass::ExpandV ? 2 * srcLog
                                                                 : 2 * srcLog - 1;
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
    // Large REDUCE stages (separable), every small stage in one workgroup, then the large
    // EXPAND stages (separable) back up to the weight map.
    auto pass = [&](const vk::ComputePipeline& p, uint32_t k, PyramidPass which) {
        bind(p);
        push(k);
        // z slices are the receiving levels; x covers the largest (the finest) level's items.
        const uint32_t items = pyramidPassItems(spec, spec.levelCount - 1, k, which);
        fn.vkCmdDispatch(cmd, groups(items, 64 * itemsPerInvocation), 1, receiving);
        vk::computeBarrier(fn, cmd);
    };
    for (uint32_t k = 0; k < largeStages; ++k) {
        pass(pl.reduceH, k, PyramidPass::ReduceH);
        pass(pl.reduceV, k, PyramidPass::ReduceV);
    }
    bind(pl.pyramidSmall);
    fn.vkCmdDispatch(cmd, 1, 1, 1);
    vk::computeBarrier(fn, cmd);
    for (uint32_t kk = largeStages; kk > 0; --kk) {
        pass(pl.expandH, kk - 1, PyramidPass::ExpandH);
        pass(pl.expandV, kk - 1, PyramidPass::ExpandV);
    }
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
