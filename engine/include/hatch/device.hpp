// DeviceHandles: what a host engine passes to hatch, and what hatch needs of the device. The
// library never creates or owns the instance, the device or a window.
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

/// Device extensions the library needs: none beyond Vulkan 1.3 core.
inline std::span<const char* const> requiredDeviceExtensions() {
    return {};
}

/// Vulkan 1.3 features, as VkBool32 fields to map onto VkPhysicalDeviceFeatures2 /
/// Vulkan13Features: chain the ones set into your own device creation (the caller owns it).
struct RequiredFeatures {
    VkBool32 shaderInt64 = VK_FALSE;      ///< baker: exact 64-bit integer scores
    VkBool32 maintenance4 = VK_FALSE;     ///< baker: SPIR-V 1.6 LocalSizeId (compute shaders)
    VkBool32 synchronization2 = VK_FALSE; ///< uploads and the baker's barriers
    VkBool32 dynamicRendering = VK_FALSE; ///< renderer: its self-begun pass and pipelines
};

/// What hatch::Renderer needs. Anisotropic filtering (RendererDesc::maxAnisotropy) also needs
/// samplerAnisotropy, which the renderer does not require.
inline RequiredFeatures rendererDeviceFeatures() {
    RequiredFeatures f;
    f.synchronization2 = VK_TRUE;
    f.dynamicRendering = VK_TRUE;
    return f;
}

/// What hatch::bake::GpuBaker needs. It also needs subgroup arithmetic in compute shaders
/// (VkPhysicalDeviceSubgroupProperties, a property rather than a feature); GpuBaker::create
/// reports its absence as an error.
inline RequiredFeatures bakerDeviceFeatures() {
    RequiredFeatures f;
    f.shaderInt64 = VK_TRUE;
    f.maintenance4 = VK_TRUE;
    f.synchronization2 = VK_TRUE;
    return f;
}

/// Both sets together: what a device that renders and bakes needs.
inline RequiredFeatures requiredDeviceFeatures() {
    const RequiredFeatures r = rendererDeviceFeatures(), b = bakerDeviceFeatures();
    return {r.shaderInt64 | b.shaderInt64, r.maintenance4 | b.maintenance4,
            r.synchronization2 | b.synchronization2, r.dynamicRendering | b.dynamicRendering};
}

} // namespace hatch
