#include "vulkan_api.hpp"

#include "host_error.hpp"

#include <string>

namespace host {

namespace {

HostError missing(const char* name) {
    std::string message = "the device lacks ";
    message += name;
    return HostError(message);
}

} // namespace

void VulkanApi::loadGlobal() {
#define HOST_VK_LOAD(name)                                                                         \
    name = reinterpret_cast<PFN_##name>(vkGetInstanceProcAddr(nullptr, #name));
    HOST_VK_GLOBAL_FUNCTIONS(HOST_VK_LOAD)
#undef HOST_VK_LOAD
    if (vkCreateInstance == nullptr)
        throw HostError("no Vulkan loader (apt-get install libvulkan1 mesa-vulkan-drivers)");
}

void VulkanApi::loadInstance(VkInstance instance) {
#define HOST_VK_LOAD(name)                                                                         \
    name = reinterpret_cast<PFN_##name>(vkGetInstanceProcAddr(instance, #name));
    HOST_VK_INSTANCE_FUNCTIONS(HOST_VK_LOAD)
#undef HOST_VK_LOAD
    if (vkCreateDevice == nullptr || vkGetDeviceProcAddr == nullptr)
        throw HostError("the Vulkan instance lacks vkCreateDevice");
}

void VulkanApi::loadDevice(VkDevice device) {
#define HOST_VK_LOAD(name)                                                                         \
    name = reinterpret_cast<PFN_##name>(vkGetDeviceProcAddr(device, #name));                       \
    if (name == nullptr)                                                                           \
        throw missing(#name);
    HOST_VK_DEVICE_FUNCTIONS(HOST_VK_LOAD)
#undef HOST_VK_LOAD
}

} // namespace host
