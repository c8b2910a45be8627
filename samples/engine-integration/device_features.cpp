#include "device_features.hpp"

namespace host {

// hatch::RequiredFeatures is a list of VkBool32 fields that the host maps onto Vulkan's
// structs by hand. Should hatch ever ask for more, this stops the build instead of leaving
// the new feature silently disabled.
static_assert(sizeof(hatch::RequiredFeatures) == 4 * sizeof(VkBool32),
              "hatch::RequiredFeatures changed: map its new fields in addHatchFeatures");

DeviceFeatures::DeviceFeatures() {
    core.pNext = &vulkan12;
    vulkan12.pNext = &vulkan13;
}

void addHatchFeatures(DeviceFeatures& features, const hatch::RequiredFeatures& required) {
    auto enable = [](VkBool32& feature, VkBool32 wanted) {
        if (wanted)
            feature = VK_TRUE;
    };
    enable(features.core.features.shaderInt64, required.shaderInt64);
    enable(features.vulkan13.maintenance4, required.maintenance4);
    enable(features.vulkan13.synchronization2, required.synchronization2);
    enable(features.vulkan13.dynamicRendering, required.dynamicRendering);
}

std::string missingFeatures(const DeviceFeatures& wanted, const DeviceFeatures& supported) {
    std::string missing;
    auto require = [&](VkBool32 want, VkBool32 have, const char* name) {
        if (!want || have)
            return;
        if (!missing.empty())
            missing += ", ";
        missing += name;
    };
    require(wanted.core.features.shaderInt64, supported.core.features.shaderInt64, "shaderInt64");
    require(wanted.vulkan13.maintenance4, supported.vulkan13.maintenance4, "maintenance4");
    require(wanted.vulkan13.synchronization2, supported.vulkan13.synchronization2,
            "synchronization2");
    require(wanted.vulkan13.dynamicRendering, supported.vulkan13.dynamicRendering,
            "dynamicRendering");
    return missing;
}

} // namespace host
