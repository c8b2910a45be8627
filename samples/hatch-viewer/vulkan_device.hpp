// Device: the physical device choice (a Vulkan 1.3 device with one queue family for graphics,
// compute and presenting to the window), the VkDevice with VK_KHR_swapchain and every feature
// hatch asks for (requiredDeviceFeatures, merged into the viewer's own feature chain), its
// queue, and the handles hatch takes.
#pragma once

#include "window_system.hpp"

#include "hatch/device.hpp"

#include <string>

namespace hatch::viewer {

class Device {
public:
    /// `choice`: "auto" (the first GPU, else a CPU device such as lavapipe), "lavapipe" or
    /// "cpu", "gpu", or part of a device's name. Throws a runtime ViewerError.
    Device(const Glfw& glfw, VkInstance instance, const std::string& choice);
    Device(const Device&) = delete;
    Device& operator=(const Device&) = delete;
    /// Waits for the device to be idle first.
    ~Device();

    VkInstance instance() const { return instance_; }
    VkPhysicalDevice physical() const { return physical_; }
    VkDevice get() const { return device_; }
    VkQueue queue() const { return queue_; }
    uint32_t queueFamily() const { return queueFamily_; }
    const std::string& name() const { return name_; }
    const VkPhysicalDeviceProperties& properties() const { return properties_; }

    /// What hatch needs: these handles and the loader's entry point; hatch's own warnings
    /// and errors go to stderr.
    DeviceHandles hatchHandles() const;

private:
    VkInstance instance_;
    VkPhysicalDevice physical_ = VK_NULL_HANDLE;
    VkPhysicalDeviceProperties properties_{};
    VkDevice device_ = VK_NULL_HANDLE;
    VkQueue queue_ = VK_NULL_HANDLE;
    uint32_t queueFamily_ = 0;
    std::string name_;
};

} // namespace hatch::viewer
