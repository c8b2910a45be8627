#include "gpu_timer.hpp"

#include "viewer_error.hpp"

namespace hatch::viewer {

GpuTimer::GpuTimer(const Device& device, uint32_t slots)
    : device_(device.get()), written_(slots, false) {
    uint32_t count = 0;
    vkGetPhysicalDeviceQueueFamilyProperties(device.physical(), &count, nullptr);
    std::vector<VkQueueFamilyProperties> families(count);
    vkGetPhysicalDeviceQueueFamilyProperties(device.physical(), &count, families.data());
    const uint32_t bits = families[device.queueFamily()].timestampValidBits;
    if (bits == 0 || device.properties().limits.timestampPeriod <= 0)
        return;
    mask_ = bits >= 64 ? ~0ull : (1ull << bits) - 1;
    nanosecondsPerTick_ = double(device.properties().limits.timestampPeriod);
    VkQueryPoolCreateInfo info{VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO};
    info.queryType = VK_QUERY_TYPE_TIMESTAMP;
    info.queryCount = 2 * slots;
    VkQueryPool pool = VK_NULL_HANDLE;
    check(vkCreateQueryPool(device_, &info, nullptr, &pool), "vkCreateQueryPool");
    pool_ = {device_, pool, vkDestroyQueryPool};
}

void GpuTimer::begin(VkCommandBuffer cmd, uint32_t slot) {
    if (!pool_)
        return;
    vkCmdResetQueryPool(cmd, pool_.get(), 2 * slot, 2);
    vkCmdWriteTimestamp2(cmd, VK_PIPELINE_STAGE_2_TOP_OF_PIPE_BIT, pool_.get(), 2 * slot);
    written_[slot] = true;
}

void GpuTimer::reset(VkCommandBuffer cmd, uint32_t slot) const {
    if (pool_)
        vkCmdResetQueryPool(cmd, pool_.get(), 2 * slot, 2);
}

void GpuTimer::beginAfter(VkCommandBuffer cmd, uint32_t slot) {
    if (!pool_)
        return;
    vkCmdWriteTimestamp2(cmd, VK_PIPELINE_STAGE_2_BOTTOM_OF_PIPE_BIT, pool_.get(), 2 * slot);
    written_[slot] = true;
}

void GpuTimer::end(VkCommandBuffer cmd, uint32_t slot) const {
    if (pool_)
        vkCmdWriteTimestamp2(cmd, VK_PIPELINE_STAGE_2_BOTTOM_OF_PIPE_BIT, pool_.get(),
                             2 * slot + 1);
}

std::optional<double> GpuTimer::read(uint32_t slot) const {
    if (!pool_ || !written_[slot])
        return std::nullopt;
    uint64_t ticks[2] = {0, 0};
    if (vkGetQueryPoolResults(device_, pool_.get(), 2 * slot, 2, sizeof ticks, ticks,
                              sizeof(uint64_t), VK_QUERY_RESULT_64_BIT) != VK_SUCCESS)
        return std::nullopt;
    const uint64_t elapsed = (ticks[1] - ticks[0]) & mask_;
    return double(elapsed) * nanosecondsPerTick_ * 1e-6;
}

} // namespace hatch::viewer
