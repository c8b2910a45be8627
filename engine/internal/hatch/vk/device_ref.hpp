// DeviceRef: what every RAII wrapper needs to destroy its handle.
#pragma once

#include "hatch/vk/dispatch.hpp"

namespace hatch::vk {

struct DeviceRef {
    VkDevice device = VK_NULL_HANDLE;
    const Dispatch* fn = nullptr;
    const VkAllocationCallbacks* allocator = nullptr;
};

} // namespace hatch::vk
