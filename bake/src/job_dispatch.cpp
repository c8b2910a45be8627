#include "job_dispatch.hpp"

namespace hatch::bake::detail {

Result<JobDispatch> loadJobDispatch(const vk::Dispatch& fn, VkDevice device) {
    JobDispatch out;
#define HATCH_BAKE_JOB_LOAD(name)                                                                  \
    out.name = reinterpret_cast<PFN_##name>(fn.vkGetDeviceProcAddr(device, #name));                \
    if (out.name == nullptr)                                                                       \
        return makeError("the device lacks " #name ", which the GPU baker needs");
    HATCH_BAKE_JOB_FUNCTIONS(HATCH_BAKE_JOB_LOAD)
#undef HATCH_BAKE_JOB_LOAD
    return out;
}

Result<JobEvent> JobEvent::create(const vk::DeviceRef& device, const JobDispatch& fn) {
    VkEventCreateInfo info{VK_STRUCTURE_TYPE_EVENT_CREATE_INFO};
    VkEvent event = VK_NULL_HANDLE;
    if (VkResult r = fn.vkCreateEvent(device.device, &info, device.allocator, &event);
        r != VK_SUCCESS)
        return vk::vkError("vkCreateEvent", r);
    JobEvent e;
    e.device_ = device;
    e.fn_ = &fn;
    e.event_ = event;
    return e;
}

void JobEvent::reset() {
    if (event_ != VK_NULL_HANDLE)
        fn_->vkDestroyEvent(device_.device, event_, device_.allocator);
    event_ = VK_NULL_HANDLE;
}

} // namespace hatch::bake::detail
