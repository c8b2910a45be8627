// The few device entry points the GPU-driven bake needs beyond the core dispatch table
// (indirect dispatch, buffer updates, events, fence polling, buffer views), loaded through
// vkGetDeviceProcAddr, and move-only owners of events and buffer views.
#pragma once

#include "hatch/vk/device_ref.hpp"
#include "hatch/vk/dispatch.hpp"

#include <utility>

namespace hatch::bake::detail {

#define HATCH_BAKE_JOB_FUNCTIONS(X)                                                                \
    X(vkCmdDispatchIndirect)                                                                       \
    X(vkCmdUpdateBuffer)                                                                           \
    X(vkCmdSetEvent2)                                                                              \
    X(vkCreateEvent)                                                                               \
    X(vkDestroyEvent)                                                                              \
    X(vkGetEventStatus)                                                                            \
    X(vkResetEvent)                                                                                \
    X(vkGetFenceStatus)                                                                            \
    X(vkCreateBufferView)                                                                          \
    X(vkDestroyBufferView)

struct JobDispatch {
#define HATCH_BAKE_JOB_MEMBER(name) PFN_##name name = nullptr;
    HATCH_BAKE_JOB_FUNCTIONS(HATCH_BAKE_JOB_MEMBER)
#undef HATCH_BAKE_JOB_MEMBER
};

/// Loads every entry point of JobDispatch; fails naming the first one that is missing.
Result<JobDispatch> loadJobDispatch(const vk::Dispatch& fn, VkDevice device);

/// A move-only owner of a device-level handle that the core table cannot destroy (VkEvent,
/// VkBufferView), destroyed through its JobDispatch entry point.
template <class T> class JobHandle {
public:
    using Destroy = void(VKAPI_PTR*)(VkDevice, T, const VkAllocationCallbacks*);
    JobHandle() = default;
    JobHandle(const vk::DeviceRef& device, Destroy destroy, T handle)
        : device_(device), destroy_(destroy), handle_(handle) {}
    JobHandle(const JobHandle&) = delete;
    JobHandle& operator=(const JobHandle&) = delete;
    JobHandle(JobHandle&& other) noexcept
        : device_(other.device_), destroy_(other.destroy_),
          handle_(std::exchange(other.handle_, T{})) {}
    JobHandle& operator=(JobHandle&& other) noexcept {
        if (this != &other) {
            reset();
            device_ = other.device_;
            destroy_ = other.destroy_;
            handle_ = std::exchange(other.handle_, T{});
        }
        return *this;
    }
    ~JobHandle() { reset(); }

    T get() const { return handle_; }
    void reset() {
        if (handle_ != T{})
            destroy_(device_.device, handle_, device_.allocator);
        handle_ = T{};
    }

private:
    vk::DeviceRef device_;
    Destroy destroy_ = nullptr;
    T handle_{};
};

using JobEvent = JobHandle<VkEvent>;
using JobBufferView = JobHandle<VkBufferView>;

Result<JobEvent> createJobEvent(const vk::DeviceRef& device, const JobDispatch& fn);

/// A texel view of a whole buffer (for uniform texel buffer reads).
Result<JobBufferView> createTexelView(const vk::DeviceRef& device, const JobDispatch& fn,
                                      VkBuffer buffer, VkFormat format);

} // namespace hatch::bake::detail
