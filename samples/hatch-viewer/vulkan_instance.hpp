// Instance: the viewer's VkInstance (Vulkan 1.3) with the window system's extensions and, with
// validation, VK_LAYER_KHRONOS_validation with synchronization validation and a debug-utils
// messenger that records every warning and error into a ValidationLog.
#pragma once

#include "validation_log.hpp"

#include <vulkan/vulkan.h>

#include <vector>

namespace hatch::viewer {

class Instance {
public:
    /// `log` must outlive the instance (destruction can still report, e.g. leaked objects).
    Instance(const std::vector<const char*>& windowExtensions, bool validation, ValidationLog& log);
    Instance(const Instance&) = delete;
    Instance& operator=(const Instance&) = delete;
    ~Instance();

    VkInstance get() const { return instance_; }

private:
    VkInstance instance_ = VK_NULL_HANDLE;
    VkDebugUtilsMessengerEXT messenger_ = VK_NULL_HANDLE;
};

} // namespace hatch::viewer
