// DeviceFeatures: the host's chain of feature structs (core, 1.2, 1.3), into which it merges
// what hatch::requiredDeviceFeatures() asks for before creating its device.
#pragma once

#include "hatch/device.hpp"

#include <string>

namespace host {

/// A VkPhysicalDeviceFeatures2 chain. Not copyable or movable: the structs point at each
/// other.
struct DeviceFeatures {
    VkPhysicalDeviceFeatures2 core{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2};
    VkPhysicalDeviceVulkan12Features vulkan12{
        VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_2_FEATURES};
    VkPhysicalDeviceVulkan13Features vulkan13{
        VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};

    DeviceFeatures();
    DeviceFeatures(const DeviceFeatures&) = delete;
    DeviceFeatures& operator=(const DeviceFeatures&) = delete;
};

/// Turns on, in `features`, every feature hatch requires (the host keeps its own).
void addHatchFeatures(DeviceFeatures& features, const hatch::RequiredFeatures& required);

/// The names of the features enabled in `wanted` that `supported` lacks, comma-separated;
/// empty when the device has them all.
std::string missingFeatures(const DeviceFeatures& wanted, const DeviceFeatures& supported);

} // namespace host
