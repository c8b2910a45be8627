#include "gpu_timer.hpp"

namespace hatch::bake::detail {

Result<GpuTimer> GpuTimer::create(const GpuContext& ctx, uint32_t capacity) {
    GpuTimer t;
    t.ctx_ = &ctx;
    if (ctx.timestampPeriodNs <= 0)
        return t;
    VkQueryPoolCreateInfo info{VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO};
    info.queryType = VK_QUERY_TYPE_TIMESTAMP;
    info.queryCount = capacity;
    VkQueryPool pool = VK_NULL_HANDLE;
    if (VkResult r =
            ctx.fn->vkCreateQueryPool(ctx.device.device, &info, ctx.device.allocator, &pool);
        r != VK_SUCCESS)
        return vk::vkError("vkCreateQueryPool", r);
    t.pool_ = vk::Unique<VkQueryPool>(ctx.device, pool);
    t.capacity_ = capacity;
    t.periodNs_ = ctx.timestampPeriodNs;
    return t;
}

void GpuTimer::begin(VkCommandBuffer cmd) {
    used_ = 0;
    passes_.clear();
    if (enabled())
        ctx_->fn->vkCmdResetQueryPool(cmd, pool_.get(), 0, capacity_);
}

void GpuTimer::mark(VkCommandBuffer cmd, BakePass pass) {
    if (!enabled() || used_ >= capacity_)
        return;
    ctx_->fn->vkCmdWriteTimestamp2(cmd, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, pool_.get(), used_);
    passes_.push_back(pass);
    ++used_;
}

void GpuTimer::collect(BakeTimings& timings) {
    if (!enabled() || used_ < 2)
        return;
    std::vector<uint64_t> stamps(used_);
    if (ctx_->fn->vkGetQueryPoolResults(
            ctx_->device.device, pool_.get(), 0, used_, stamps.size() * sizeof(uint64_t),
            stamps.data(), sizeof(uint64_t),
            VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WAIT_BIT) != VK_SUCCESS)
        return;
    for (uint32_t i = 0; i + 1 < used_; ++i) {
        if (passes_[i] == BakePass::End)
            continue;
        const double s = double(stamps[i + 1] - stamps[i]) * periodNs_ * 1e-9;
        switch (passes_[i]) {
        case BakePass::Control:
            timings.controlSeconds += s;
            break;
        case BakePass::Pyramid:
            timings.pyramidSeconds += s;
            break;
        case BakePass::Score:
            timings.scoreSeconds += s;
            break;
        case BakePass::Select:
            timings.selectSeconds += s;
            break;
        case BakePass::Draw:
            timings.drawSeconds += s;
            break;
        case BakePass::End:
            break;
        }
    }
}

} // namespace hatch::bake::detail
