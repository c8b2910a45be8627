#include "hatch/vk/dispatch.hpp"

#include <string>

namespace hatch::vk {

Result<Dispatch> loadDispatch(const DeviceHandles& h) {
    if (h.getInstanceProcAddr == nullptr || h.instance == VK_NULL_HANDLE ||
        h.device == VK_NULL_HANDLE || h.physicalDevice == VK_NULL_HANDLE ||
        h.queue == VK_NULL_HANDLE)
        return makeError("DeviceHandles is incomplete (instance, physical device, device, "
                         "queue and vkGetInstanceProcAddr are all required)");
    Dispatch d;
#define HATCH_VK_LOAD_INSTANCE(name)                                                               \
    d.name = reinterpret_cast<PFN_##name>(h.getInstanceProcAddr(h.instance, #name));               \
    if (d.name == nullptr)                                                                         \
        return makeError("Vulkan entry point " #name " is not available");
    HATCH_VK_INSTANCE_FUNCTIONS(HATCH_VK_LOAD_INSTANCE)
#undef HATCH_VK_LOAD_INSTANCE
#define HATCH_VK_LOAD_DEVICE(name)                                                                 \
    d.name = reinterpret_cast<PFN_##name>(d.vkGetDeviceProcAddr(h.device, #name));                 \
    if (d.name == nullptr)                                                                         \
        return makeError("Vulkan entry point " #name " is not available");
    HATCH_VK_DEVICE_FUNCTIONS(HATCH_VK_LOAD_DEVICE)
#undef HATCH_VK_LOAD_DEVICE
    return d;
}

const char* resultName(VkResult r) {
    switch (r) {
#define HATCH_CASE(x)                                                                              \
    case x:                                                                                        \
        return #x;
        HATCH_CASE(VK_SUCCESS)
        HATCH_CASE(VK_NOT_READY)
        HATCH_CASE(VK_TIMEOUT)
        HATCH_CASE(VK_INCOMPLETE)
        HATCH_CASE(VK_ERROR_OUT_OF_HOST_MEMORY)
        HATCH_CASE(VK_ERROR_OUT_OF_DEVICE_MEMORY)
        HATCH_CASE(VK_ERROR_INITIALIZATION_FAILED)
        HATCH_CASE(VK_ERROR_DEVICE_LOST)
        HATCH_CASE(VK_ERROR_MEMORY_MAP_FAILED)
        HATCH_CASE(VK_ERROR_LAYER_NOT_PRESENT)
        HATCH_CASE(VK_ERROR_EXTENSION_NOT_PRESENT)
        HATCH_CASE(VK_ERROR_FEATURE_NOT_PRESENT)
        HATCH_CASE(VK_ERROR_INCOMPATIBLE_DRIVER)
        HATCH_CASE(VK_ERROR_TOO_MANY_OBJECTS)
        HATCH_CASE(VK_ERROR_FORMAT_NOT_SUPPORTED)
#undef HATCH_CASE
    default:
        return "VkResult error";
    }
}

Error vkError(const char* what, VkResult result) {
    ErrorCode code = ErrorCode::VulkanFailure;
    if (result == VK_ERROR_OUT_OF_HOST_MEMORY || result == VK_ERROR_OUT_OF_DEVICE_MEMORY ||
        result == VK_ERROR_OUT_OF_POOL_MEMORY || result == VK_ERROR_FRAGMENTED_POOL)
        code = ErrorCode::OutOfMemory;
    else if (result == VK_ERROR_DEVICE_LOST)
        code = ErrorCode::DeviceLost;
    else if (result == VK_ERROR_FEATURE_NOT_PRESENT || result == VK_ERROR_EXTENSION_NOT_PRESENT ||
             result == VK_ERROR_FORMAT_NOT_SUPPORTED || result == VK_ERROR_INCOMPATIBLE_DRIVER)
        code = ErrorCode::Unsupported;
    return Error{code, std::string(what) + ": " + resultName(result), result};
}

} // namespace hatch::vk
