#include "host_device.hpp"

#include "device_features.hpp"
#include "host_error.hpp"

#include <cstdio>
#include <cstring>
#include <optional>
#include <vector>

namespace host {

namespace {

bool isCpu(const VkPhysicalDeviceProperties& properties) {
    return properties.deviceType == VK_PHYSICAL_DEVICE_TYPE_CPU;
}

std::optional<uint32_t> graphicsComputeFamily(const VulkanApi& api, VkPhysicalDevice device) {
    uint32_t count = 0;
    api.vkGetPhysicalDeviceQueueFamilyProperties(device, &count, nullptr);
    std::vector<VkQueueFamilyProperties> families(count);
    api.vkGetPhysicalDeviceQueueFamilyProperties(device, &count, families.data());
    const VkQueueFlags wanted = VK_QUEUE_GRAPHICS_BIT | VK_QUEUE_COMPUTE_BIT;
    for (uint32_t i = 0; i < count; ++i)
        if ((families[i].queueFlags & wanted) == wanted)
            return i;
    return std::nullopt;
}

struct Candidate {
    VkPhysicalDevice device = VK_NULL_HANDLE;
    VkPhysicalDeviceProperties properties{};
    uint32_t queueFamily = 0;
};

Candidate pickDevice(const VulkanApi& api, VkInstance instance, DeviceChoice choice) {
    uint32_t count = 0;
    api.vkEnumeratePhysicalDevices(instance, &count, nullptr);
    std::vector<VkPhysicalDevice> devices(count);
    api.vkEnumeratePhysicalDevices(instance, &count, devices.data());

    std::vector<Candidate> usable;
    std::string seen;
    for (VkPhysicalDevice device : devices) {
        Candidate c{device, {}, 0};
        api.vkGetPhysicalDeviceProperties(device, &c.properties);
        if (!seen.empty())
            seen += ", ";
        seen += c.properties.deviceName;
        const auto family = graphicsComputeFamily(api, device);
        if (c.properties.apiVersion < VK_API_VERSION_1_3 || !family)
            continue;
        c.queueFamily = *family;
        usable.push_back(c);
    }
    auto first = [&](bool cpu) -> std::optional<Candidate> {
        for (const Candidate& c : usable)
            if (isCpu(c.properties) == cpu)
                return c;
        return std::nullopt;
    };
    std::optional<Candidate> chosen;
    if (choice == DeviceChoice::Cpu)
        chosen = first(true);
    else if (choice == DeviceChoice::Gpu)
        chosen = first(false);
    else
        chosen = first(false) ? first(false) : first(true);
    if (!chosen) {
        std::string message = "no Vulkan 1.3 ";
        message += choice == DeviceChoice::Cpu   ? "CPU device"
                   : choice == DeviceChoice::Gpu ? "GPU"
                                                 : "device";
        message += " with a graphics+compute queue (devices: ";
        message += seen.empty() ? "none" : seen;
        message += ")";
        throw HostError(message);
    }
    return *chosen;
}

/// hatch::requiredDeviceExtensions(), each checked against what the device offers.
std::vector<const char*> deviceExtensions(const VulkanApi& api, const Candidate& device) {
    uint32_t count = 0;
    api.vkEnumerateDeviceExtensionProperties(device.device, nullptr, &count, nullptr);
    std::vector<VkExtensionProperties> available(count);
    api.vkEnumerateDeviceExtensionProperties(device.device, nullptr, &count, available.data());
    std::vector<const char*> enabled;
    for (const char* name : hatch::requiredDeviceExtensions()) {
        bool found = false;
        for (const VkExtensionProperties& e : available)
            found = found || std::strcmp(e.extensionName, name) == 0;
        if (!found) {
            std::string message = device.properties.deviceName;
            message += " lacks the device extension ";
            message += name;
            message += " that hatch requires";
            throw HostError(message);
        }
        enabled.push_back(name);
    }
    return enabled;
}

void printHatchMessage(hatch::MessageSeverity severity, std::string_view text) {
    if (severity == hatch::MessageSeverity::Warning || severity == hatch::MessageSeverity::Error)
        std::fprintf(stderr, "hatch: %.*s\n", int(text.size()), text.data());
}

} // namespace

HostDevice::HostDevice(HostInstance& instance, DeviceChoice choice)
    : api_(instance.api()), instance_(instance.get()) {
    const Candidate chosen = pickDevice(api_, instance_, choice);
    physical_ = chosen.device;
    queueFamily_ = chosen.queueFamily;
    name_ = chosen.properties.deviceName;

    // The host's own feature wishes would go here; it merges hatch's into the same chain.
    DeviceFeatures wanted;
    addHatchFeatures(wanted, hatch::requiredDeviceFeatures());
    DeviceFeatures supported;
    api_.vkGetPhysicalDeviceFeatures2(physical_, &supported.core);
    if (const std::string missing = missingFeatures(wanted, supported); !missing.empty()) {
        std::string message = name_;
        message += " lacks features hatch requires: ";
        message += missing;
        throw HostError(message);
    }
    const std::vector<const char*> extensions = deviceExtensions(api_, chosen);

    const float priority = 1.0f;
    VkDeviceQueueCreateInfo queueInfo{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
    queueInfo.queueFamilyIndex = queueFamily_;
    queueInfo.queueCount = 1;
    queueInfo.pQueuePriorities = &priority;
    VkDeviceCreateInfo info{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO};
    info.pNext = &wanted.core;
    info.queueCreateInfoCount = 1;
    info.pQueueCreateInfos = &queueInfo;
    info.enabledExtensionCount = uint32_t(extensions.size());
    info.ppEnabledExtensionNames = extensions.data();
    check(api_.vkCreateDevice(physical_, &info, nullptr, &device_), "vkCreateDevice");
    try {
        api_.loadDevice(device_);
    } catch (...) {
        if (api_.vkDestroyDevice != nullptr)
            api_.vkDestroyDevice(device_, nullptr);
        throw;
    }
    api_.vkGetDeviceQueue(device_, queueFamily_, 0, &queue_);
}

HostDevice::~HostDevice() {
    api_.vkDeviceWaitIdle(device_);
    api_.vkDestroyDevice(device_, nullptr);
}

hatch::DeviceHandles HostDevice::hatchHandles() const {
    hatch::DeviceHandles handles;
    handles.instance = instance_;
    handles.physicalDevice = physical_;
    handles.device = device_;
    handles.queue = queue_;
    handles.queueFamily = queueFamily_;
    handles.getInstanceProcAddr = vkGetInstanceProcAddr;
    handles.allocator = nullptr;
    handles.onMessage = printHatchMessage;
    return handles;
}

} // namespace host
