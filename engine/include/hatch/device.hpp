// DeviceHandles: what a host engine passes to hatch. The library never creates or owns the
// instance, the device or a window (GUIDE §3).
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>
#include <functional>
#include <span>
#include <string_view>

namespace hatch {

enum class MessageSeverity { Verbose, Info, Warning, Error };

/// Receives the library's own diagnostics (never validation-layer output: the host owns its
/// debug messenger).
using MessageCallback = std::function<void(MessageSeverity, std::string_view)>;

struct DeviceHandles {
    VkInstance instance = VK_NULL_HANDLE;
    VkPhysicalDevice physicalDevice = VK_NULL_HANDLE;
    VkDevice device = VK_NULL_HANDLE;
    VkQueue queue = VK_NULL_HANDLE; ///< must support compute (and graphics to render)
    uint32_t queueFamily = 0;
    PFN_vkGetInstanceProcAddr getInstanceProcAddr = nullptr;
    const VkAllocationCallbacks* allocator = nullptr;
    MessageCallback onMessage; ///< optional
};

/// Device extensions the library needs: none beyond Vulkan 1.3 core today.
inline std::span<const char* const> requiredDeviceExtensions() {
    return {};
}

/// Features the library needs enabled on the device (Vulkan 1.3 core structs). Chain the
/// returned structs' values into your own VkPhysicalDeviceFeatures2 chain: the caller owns
/// device creation. The baker also needs subgroup arithmetic in compute shaders
/// (VkPhysicalDeviceSubgroupProperties, a property rather than a feature); GpuBaker::create
/// reports its absence as an error.
struct RequiredFeatures {
    VkBool32 shaderInt64 = VK_TRUE;      ///< baker: exact 64-bit integer scores
    VkBool32 maintenance4 = VK_TRUE;     ///< SPIR-V 1.6 LocalSizeId (glslang vulkan1.3)
    VkBool32 synchronization2 = VK_TRUE; ///< barriers
    VkBool32 dynamicRendering = VK_TRUE; ///< renderer
};
inline RequiredFeatures requiredDeviceFeatures() {
    return {};
}

} // namespace hatch
