#include "gpu_step.hpp"

#include "bake_plan.hpp"
#include "gpu_timer.hpp"

namespace hatch::bake::detail {

uint32_t pyramidStageItems(const TamSpec& spec, uint32_t level, uint32_t k, bool expandStage) {
    uint32_t items = 0;
    for (uint32_t l = level; l < spec.levelCount; ++l) {
        const uint32_t sizeLog = log2u(levelSize(spec, l));
        if (sizeLog <= kSmallPyramidLog || k >= sizeLog - kSmallPyramidLog)
            continue;
        const uint32_t lg = expandStage ? sizeLog - k : sizeLog - k - 1;
        items += 1u << (2 * lg);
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
    auto push = [&](uint32_t stage) {
        fn.vkCmdPushConstants(cmd, pl.layout.get(), VK_SHADER_STAGE_COMPUTE_BIT, 0,
                              sizeof(uint32_t), &stage);
    };
    auto groups = [](uint32_t n, uint32_t g) { return (n + g - 1) / g; };
    auto mark = [&](BakePass pass) {
        if (timer != nullptr)
            timer->mark(cmd, pass);
    };

    mark(BakePass::Pyramid);
    // Large REDUCE stages, then every small stage in one workgroup, then large EXPAND stages.
    bind(pl.reduce);
    for (uint32_t k = 0; k < largeStages; ++k) {
        push(k);
        fn.vkCmdDispatch(cmd, groups(pyramidStageItems(spec, level, k, false), 64), 1, 1);
        vk::computeBarrier(fn, cmd);
    }
    bind(pl.pyramidSmall);
    fn.vkCmdDispatch(cmd, 1, 1, 1);
    vk::computeBarrier(fn, cmd);
    bind(pl.expand);
    for (uint32_t kk = largeStages; kk > 0; --kk) {
        push(kk - 1);
        fn.vkCmdDispatch(cmd, groups(pyramidStageItems(spec, level, kk - 1, true), 64), 1, 1);
        vk::computeBarrier(fn, cmd);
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
