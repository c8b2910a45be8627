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

Result<JobEvent> createJobEvent(const vk::DeviceRef& device, const JobDispatch& fn) {
    VkEventCreateInfo info{VK_STRUCTURE_TYPE_EVENT_CREATE_INFO};
    VkEvent event = VK_NULL_HANDLE;
    if (VkResult r = fn.vkCreateEvent(device.device, &info, device.allocator, &event);
        r != VK_SUCCESS)
        return vk::vkError("vkCreateEvent", r);
    return JobEvent(device, fn.vkDestroyEvent, event);
}

Result<JobBufferView> createTexelView(const vk::DeviceRef& device, const JobDispatch& fn,
                                      VkBuffer buffer, VkFormat format) {
    VkBufferViewCreateInfo info{VK_STRUCTURE_TYPE_BUFFER_VIEW_CREATE_INFO};
    info.buffer = buffer;
    info.format = format;
    info.offset = 0;
    info.range = VK_WHOLE_SIZE;
    VkBufferView view = VK_NULL_HANDLE;
    if (VkResult r = fn.vkCreateBufferView(device.device, &info, device.allocator, &view);
        r != VK_SUCCESS)
        return vk::vkError("vkCreateBufferView", r);
    return JobBufferView(device, fn.vkDestroyBufferView, view);
}

} // namespace hatch::bake::detail
