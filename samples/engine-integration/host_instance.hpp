// HostInstance: the host engine's VkInstance (Vulkan 1.3), with VK_LAYER_KHRONOS_validation,
// synchronization validation and a VK_EXT_debug_utils messenger when validation is asked for.
#pragma once

#include "validation_log.hpp"
#include "vulkan_api.hpp"

#include <memory>

namespace host {

class HostInstance {
public:
    /// Throws HostError (no loader, no validation layer, instance creation failed). With
    /// `validation`, the messenger records into `log`, which must outlive the instance (its
    /// destruction can still report, e.g. leaked objects).
    HostInstance(bool validation, ValidationLog& log);
    HostInstance(const HostInstance&) = delete;
    HostInstance& operator=(const HostInstance&) = delete;
    ~HostInstance();

    VkInstance get() const { return instance_; }
    /// Global and instance-level entry points (device-level ones are loaded by HostDevice).
    VulkanApi& api() { return *api_; }

private:
    std::unique_ptr<VulkanApi> api_;
    VkInstance instance_ = VK_NULL_HANDLE;
    VkDebugUtilsMessengerEXT messenger_ = VK_NULL_HANDLE;
};

} // namespace host
