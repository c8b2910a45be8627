// HostDevice: the host engine's physical device choice, VkDevice and queue. It enables what
// hatch asks for (requiredDeviceFeatures / requiredDeviceExtensions) in its own feature
// chain, and hands its handles to hatch as hatch::DeviceHandles.
#pragma once

#include "host_instance.hpp"

#include "hatch/device.hpp"

#include <string>

namespace host {

enum class DeviceChoice { Auto, Cpu, Gpu };

class HostDevice {
public:
    /// Auto: the first Vulkan 1.3 GPU, else a CPU device (lavapipe). Throws HostError.
    HostDevice(HostInstance& instance, DeviceChoice choice);
    HostDevice(const HostDevice&) = delete;
    HostDevice& operator=(const HostDevice&) = delete;
    ~HostDevice();

    VkPhysicalDevice physical() const { return physical_; }
    VkDevice get() const { return device_; }
    VkQueue queue() const { return queue_; }
    uint32_t queueFamily() const { return queueFamily_; }
    const std::string& name() const { return name_; }
    /// Every entry point, device-level ones included.
    const VulkanApi& api() const { return api_; }

    /// What hatch needs: these handles, and the host's loader entry point. hatch's own
    /// diagnostics go to stderr.
    hatch::DeviceHandles hatchHandles() const;

private:
    VulkanApi& api_;
    VkInstance instance_ = VK_NULL_HANDLE;
    VkPhysicalDevice physical_ = VK_NULL_HANDLE;
    VkDevice device_ = VK_NULL_HANDLE;
    VkQueue queue_ = VK_NULL_HANDLE;
    uint32_t queueFamily_ = 0;
    std::string name_;
};

} // namespace host
