// The few device entry points the GPU-driven bake needs beyond the core dispatch table
// (indirect dispatch, buffer updates, events, fence polling), loaded through
// vkGetDeviceProcAddr, and a move-only owner of a VkEvent.
#pragma once

#include "hatch/vk/dispatch.hpp"
#include "hatch/vk/device_ref.hpp"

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
    X(vkGetFenceStatus)

struct JobDispatch {
#define HATCH_BAKE_JOB_MEMBER(name) PFN_##name name = nullptr;
    HATCH_BAKE_JOB_FUNCTIONS(HATCH_BAKE_JOB_MEMBER)
#undef HATCH_BAKE_JOB_MEMBER
};

/// Loads every entry point of JobDispatch; fails naming the first one that is missing.
Result<JobDispatch> loadJobDispatch(const vk::Dispatch& fn, VkDevice device);

/// A VkEvent, destroyed with its owner.
class JobEvent {
public:
    static Result<JobEvent> create(const vk::DeviceRef& device, const JobDispatch& fn);
    JobEvent() = default;
    JobEvent(const JobEvent&) = delete;
    JobEvent& operator=(const JobEvent&) = delete;
    JobEvent(JobEvent&& other) noexcept
        : device_(other.device_), fn_(other.fn_), event_(std::exchange(other.event_, nullptr)) {}
    JobEvent& operator=(JobEvent&& other) noexcept {
        if (this != &other) {
            reset();
            device_ = other.device_;
            fn_ = other.fn_;
            event_ = std::exchange(other.event_, nullptr);
        }
        return *this;
    }
    ~JobEvent() { reset(); }

    VkEvent get() const { return event_; }
    void reset();

private:
    vk::DeviceRef device_;
    const JobDispatch* fn_ = nullptr;
    VkEvent event_ = VK_NULL_HANDLE;
};

} // namespace hatch::bake::detail
