#include "vulkan_device.hpp"

#include "viewer_error.hpp"

#include <cstdio>
#include <optional>
#include <vector>

namespace hatch::viewer {

namespace {

struct Candidate {
    VkPhysicalDevice device = VK_NULL_HANDLE;
    VkPhysicalDeviceProperties properties{};
    uint32_t family = 0;
};

std::optional<uint32_t> usableFamily(const Glfw& glfw, VkInstance instance,
                                     VkPhysicalDevice device) {
    uint32_t count = 0;
    vkGetPhysicalDeviceQueueFamilyProperties(device, &count, nullptr);
    std::vector<VkQueueFamilyProperties> families(count);
    vkGetPhysicalDeviceQueueFamilyProperties(device, &count, families.data());
    const VkQueueFlags wanted = VK_QUEUE_GRAPHICS_BIT | VK_QUEUE_COMPUTE_BIT;
    for (uint32_t i = 0; i < count; ++i)
        if ((families[i].queueFlags & wanted) == wanted && glfw.canPresent(instance, device, i))
            return i;
    return std::nullopt;
}

bool matches(const Candidate& c, const std::string& choice) {
    const bool cpu = c.properties.deviceType == VK_PHYSICAL_DEVICE_TYPE_CPU;
    if (choice == "auto")
        return true;
    if (choice == "cpu" || choice == "lavapipe")
        return cpu;
    if (choice == "gpu")
        return !cpu;
    return std::string(c.properties.deviceName).find(choice) != std::string::npos;
}

Candidate pick(const Glfw& glfw, VkInstance instance, const std::string& choice) {
    uint32_t count = 0;
    vkEnumeratePhysicalDevices(instance, &count, nullptr);
    std::vector<VkPhysicalDevice> devices(count);
    vkEnumeratePhysicalDevices(instance, &count, devices.data());
    std::vector<Candidate> usable;
    std::string seen;
    for (VkPhysicalDevice device : devices) {
        Candidate c{device, {}, 0};
        vkGetPhysicalDeviceProperties(device, &c.properties);
        seen += (seen.empty() ? "" : ", ") + std::string(c.properties.deviceName);
        const auto family = usableFamily(glfw, instance, device);
        if (c.properties.apiVersion < VK_API_VERSION_1_3 || !family || !matches(c, choice))
            continue;
        c.family = *family;
        usable.push_back(c);
    }
    if (choice == "auto") // a GPU first
        for (const Candidate& c : usable)
            if (c.properties.deviceType != VK_PHYSICAL_DEVICE_TYPE_CPU)
                return c;
    if (usable.empty())
        throwRuntime("no Vulkan 1.3 device '" + choice +
                     "' with a graphics+compute queue that can present (devices: " +
                     (seen.empty() ? "none" : seen) + ")");
    return usable.front();
}

void printHatchMessage(MessageSeverity severity, std::string_view text) {
    if (severity == MessageSeverity::Warning || severity == MessageSeverity::Error)
        std::fprintf(stderr, "hatch: %.*s\n", int(text.size()), text.data());
}

} // namespace

Device::Device(const Glfw& glfw, VkInstance instance, const std::string& choice)
    : instance_(instance) {
    const Candidate chosen = pick(glfw, instance, choice);
    physical_ = chosen.device;
    properties_ = chosen.properties;
    queueFamily_ = chosen.family;
    name_ = chosen.properties.deviceName;

    // The viewer's feature chain, with what hatch requires merged in.
    VkPhysicalDeviceVulkan13Features v13{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
    VkPhysicalDeviceFeatures2 core{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2};
    core.pNext = &v13;
    VkPhysicalDeviceVulkan13Features hasV13{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
    VkPhysicalDeviceFeatures2 has{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2};
    has.pNext = &hasV13;
    vkGetPhysicalDeviceFeatures2(physical_, &has);
    static_assert(sizeof(RequiredFeatures) == 4 * sizeof(VkBool32),
                  "hatch::RequiredFeatures changed: map its new fields here");
    const RequiredFeatures wanted = requiredDeviceFeatures();
    std::string missing;
    auto enable = [&](VkBool32 want, VkBool32 supported, VkBool32& field, const char* name) {
        if (!want)
            return;
        if (!supported)
            missing += (missing.empty() ? "" : ", ") + std::string(name);
        field = VK_TRUE;
    };
    enable(wanted.shaderInt64, has.features.shaderInt64, core.features.shaderInt64, "shaderInt64");
    enable(wanted.maintenance4, hasV13.maintenance4, v13.maintenance4, "maintenance4");
    enable(wanted.synchronization2, hasV13.synchronization2, v13.synchronization2,
           "synchronization2");
    enable(wanted.dynamicRendering, hasV13.dynamicRendering, v13.dynamicRendering,
           "dynamicRendering");
    if (!missing.empty())
        throwRuntime(name_ + " lacks features hatch requires: " + missing);

    // hatch::requiredDeviceExtensions() is empty today; the viewer adds only the swapchain.
    std::vector<const char*> extensions = {VK_KHR_SWAPCHAIN_EXTENSION_NAME};
    for (const char* name : requiredDeviceExtensions())
        extensions.push_back(name);

    const float priority = 1.0f;
    VkDeviceQueueCreateInfo queueInfo{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
    queueInfo.queueFamilyIndex = queueFamily_;
    queueInfo.queueCount = 1;
    queueInfo.pQueuePriorities = &priority;
    VkDeviceCreateInfo info{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO};
    info.pNext = &core;
    info.queueCreateInfoCount = 1;
    info.pQueueCreateInfos = &queueInfo;
    info.enabledExtensionCount = uint32_t(extensions.size());
    info.ppEnabledExtensionNames = extensions.data();
    check(vkCreateDevice(physical_, &info, nullptr, &device_), "vkCreateDevice");
    vkGetDeviceQueue(device_, queueFamily_, 0, &queue_);
}

Device::~Device() {
    vkDeviceWaitIdle(device_);
    vkDestroyDevice(device_, nullptr);
}

DeviceHandles Device::hatchHandles() const {
    DeviceHandles handles;
    handles.instance = instance_;
    handles.physicalDevice = physical_;
    handles.device = device_;
    handles.queue = queue_;
    handles.queueFamily = queueFamily_;
    handles.getInstanceProcAddr = vkGetInstanceProcAddr;
    handles.onMessage = printHatchMessage;
    return handles;
}

} // namespace hatch::viewer
