#include "hatch/samples/frame_timer.hpp"

#include "hatch/vk/dispatch.hpp"
#include "hatch/vk/unique.hpp"

namespace hatch::samples {

struct FrameTimer::Impl {
    vk::Dispatch fn;
    VkDevice device = VK_NULL_HANDLE;
    vk::Unique<VkQueryPool> pool;
    double periodNs = 1;
};

FrameTimer::FrameTimer(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
FrameTimer::FrameTimer(FrameTimer&&) noexcept = default;
FrameTimer& FrameTimer::operator=(FrameTimer&&) noexcept = default;
FrameTimer::~FrameTimer() = default;

Result<FrameTimer> FrameTimer::create(const DeviceHandles& h) {
    auto fn = vk::loadDispatch(h);
    if (!fn)
        return fn.error();
    auto impl = std::make_unique<Impl>();
    impl->fn = *fn;
    impl->device = h.device;
    VkPhysicalDeviceProperties props{};
    impl->fn.vkGetPhysicalDeviceProperties(h.physicalDevice, &props);
    impl->periodNs = props.limits.timestampPeriod;
    VkQueryPoolCreateInfo info{VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO};
    info.queryType = VK_QUERY_TYPE_TIMESTAMP;
    info.queryCount = 2;
    VkQueryPool pool = VK_NULL_HANDLE;
    if (VkResult r = impl->fn.vkCreateQueryPool(h.device, &info, nullptr, &pool); r != VK_SUCCESS)
        return vk::vkError("vkCreateQueryPool", r);
    impl->pool = vk::Unique<VkQueryPool>({h.device, &impl->fn, nullptr}, pool);
    return FrameTimer(std::move(impl));
}

void FrameTimer::begin(VkCommandBuffer cmd) const {
    impl_->fn.vkCmdResetQueryPool(cmd, impl_->pool.get(), 0, 2);
    impl_->fn.vkCmdWriteTimestamp2(cmd, VK_PIPELINE_STAGE_2_TOP_OF_PIPE_BIT, impl_->pool.get(), 0);
}

void FrameTimer::end(VkCommandBuffer cmd) const {
    impl_->fn.vkCmdWriteTimestamp2(cmd, VK_PIPELINE_STAGE_2_BOTTOM_OF_PIPE_BIT, impl_->pool.get(),
                                   1);
}

double FrameTimer::milliseconds() const {
    uint64_t stamps[2] = {0, 0};
    impl_->fn.vkGetQueryPoolResults(impl_->device, impl_->pool.get(), 0, 2, sizeof stamps, stamps,
                                    sizeof(uint64_t),
                                    VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WAIT_BIT);
    return double(stamps[1] - stamps[0]) * impl_->periodNs * 1e-6;
}

} // namespace hatch::samples
