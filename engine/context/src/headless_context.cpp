#include "hatch/context.hpp"

#include "hatch/vk/dispatch.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <string>

// The context is the one place that links the Vulkan loader; the library itself is built
// with VK_NO_PROTOTYPES and gets every entry point through this function.
extern "C" VKAPI_ATTR PFN_vkVoidFunction VKAPI_CALL vkGetInstanceProcAddr(VkInstance instance,
                                                                          const char* name);

namespace hatch {

struct HeadlessContext::State {
    DeviceHandles handles;
    std::string deviceName;
    bool cpuDevice = false;
    bool anisotropy = false; ///< samplerAnisotropy enabled
    VkDebugUtilsMessengerEXT messenger = VK_NULL_HANDLE;
    PFN_vkDestroyDebugUtilsMessengerEXT destroyMessenger = nullptr;
    PFN_vkDestroyInstance destroyInstance = nullptr;
    PFN_vkDestroyDevice destroyDevice = nullptr;
    PFN_vkDeviceWaitIdle deviceWaitIdle = nullptr;
    mutable std::mutex mutex;
    ValidationCounts counts;

    ~State() {
        if (handles.device != VK_NULL_HANDLE) {
            deviceWaitIdle(handles.device);
            destroyDevice(handles.device, nullptr);
        }
        if (messenger != VK_NULL_HANDLE)
            destroyMessenger(handles.instance, messenger, nullptr);
        if (handles.instance != VK_NULL_HANDLE)
            destroyInstance(handles.instance, nullptr);
    }
};

namespace {

template <class F> F load(VkInstance instance, const char* name) {
    return reinterpret_cast<F>(vkGetInstanceProcAddr(instance, name));
}

VKAPI_ATTR VkBool32 VKAPI_CALL onValidationMessage(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                                   VkDebugUtilsMessageTypeFlagsEXT,
                                                   const VkDebugUtilsMessengerCallbackDataEXT* data,
                                                   void* user) {
    auto* state = static_cast<HeadlessContext::State*>(user);
    const bool error = severity & VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
    const bool warning = severity & VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT;
    if (!error && !warning)
        return VK_FALSE;
    const std::string text = data->pMessage ? data->pMessage : "(no message)";
    {
        std::lock_guard lock(state->mutex);
        (error ? state->counts.errors : state->counts.warnings)++;
        state->counts.messages.push_back(text);
    }
    std::fprintf(stderr, "hatch: validation %s: %s\n", error ? "error" : "warning", text.c_str());
    return VK_FALSE;
}

bool hasLayer(const char* name) {
    auto enumerate = load<PFN_vkEnumerateInstanceLayerProperties>(
        VK_NULL_HANDLE, "vkEnumerateInstanceLayerProperties");
    uint32_t count = 0;
    enumerate(&count, nullptr);
    std::vector<VkLayerProperties> layers(count);
    enumerate(&count, layers.data());
    return std::any_of(layers.begin(), layers.end(), [&](const VkLayerProperties& l) {
        return std::strcmp(l.layerName, name) == 0;
    });
}

std::string lower(std::string s) {
    std::transform(s.begin(), s.end(), s.begin(),
                   [](unsigned char c) { return char(std::tolower(c)); });
    return s;
}

} // namespace

HeadlessContext::HeadlessContext(std::unique_ptr<State> state) : state_(std::move(state)) {}
HeadlessContext::HeadlessContext(HeadlessContext&&) noexcept = default;
HeadlessContext& HeadlessContext::operator=(HeadlessContext&&) noexcept = default;
HeadlessContext::~HeadlessContext() = default;

const DeviceHandles& HeadlessContext::handles() const {
    return state_->handles;
}
std::string HeadlessContext::deviceName() const {
    return state_->deviceName;
}
bool HeadlessContext::hasAnisotropy() const {
    return state_->anisotropy;
}

bool HeadlessContext::isCpuDevice() const {
    return state_->cpuDevice;
}

ValidationCounts HeadlessContext::validation() const {
    std::lock_guard lock(state_->mutex);
    return state_->counts;
}

void HeadlessContext::clearValidation() {
    std::lock_guard lock(state_->mutex);
    state_->counts = {};
}

Result<HeadlessContext> HeadlessContext::create(const ContextOptions& options) {
    auto state = std::make_unique<State>();
    std::string choice = options.device;
    if (choice == "auto")
        if (const char* env = std::getenv("HATCH_DEVICE"); env && *env)
            choice = env;
    choice = lower(choice);

    const bool validation =
        options.validation || options.synchronizationValidation || options.gpuAssistedValidation;
    const char* layerName = "VK_LAYER_KHRONOS_validation";
    if (validation && !hasLayer(layerName))
        return makeError("validation requested but VK_LAYER_KHRONOS_validation is not "
                         "installed (apt-get install vulkan-validationlayers)");

    VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO};
    app.pApplicationName = "hatch";
    app.apiVersion = VK_API_VERSION_1_3;
    std::vector<const char*> extensions;
    std::vector<const char*> layers;
    if (validation) {
        extensions.push_back(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
        layers.push_back(layerName);
    }
    VkDebugUtilsMessengerCreateInfoEXT messengerInfo{
        VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT};
    messengerInfo.messageSeverity = VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT |
                                    VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
    messengerInfo.messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT |
                                VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT |
                                VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT;
    messengerInfo.pfnUserCallback = onValidationMessage;
    messengerInfo.pUserData = state.get();
    std::vector<VkValidationFeatureEnableEXT> enabledFeatures;
    if (options.synchronizationValidation)
        enabledFeatures.push_back(VK_VALIDATION_FEATURE_ENABLE_SYNCHRONIZATION_VALIDATION_EXT);
    if (options.gpuAssistedValidation) {
        enabledFeatures.push_back(VK_VALIDATION_FEATURE_ENABLE_GPU_ASSISTED_EXT);
        enabledFeatures.push_back(
            VK_VALIDATION_FEATURE_ENABLE_GPU_ASSISTED_RESERVE_BINDING_SLOT_EXT);
    }
    VkValidationFeaturesEXT features{VK_STRUCTURE_TYPE_VALIDATION_FEATURES_EXT};
    features.enabledValidationFeatureCount = uint32_t(enabledFeatures.size());
    features.pEnabledValidationFeatures = enabledFeatures.data();
    features.pNext = &messengerInfo;

    VkInstanceCreateInfo info{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
    info.pApplicationInfo = &app;
    info.enabledExtensionCount = uint32_t(extensions.size());
    info.ppEnabledExtensionNames = extensions.data();
    info.enabledLayerCount = uint32_t(layers.size());
    info.ppEnabledLayerNames = layers.data();
    if (validation)
        info.pNext = enabledFeatures.empty() ? static_cast<const void*>(&messengerInfo)
                                             : static_cast<const void*>(&features);
    auto createInstance = load<PFN_vkCreateInstance>(VK_NULL_HANDLE, "vkCreateInstance");
    if (createInstance == nullptr)
        return makeError("no Vulkan loader (apt-get install libvulkan1 mesa-vulkan-drivers)");
    VkInstance instance = VK_NULL_HANDLE;
    if (VkResult r = createInstance(&info, nullptr, &instance); r != VK_SUCCESS)
        return vk::vkError("vkCreateInstance (Vulkan 1.3)", r);
    state->handles.instance = instance;
    state->destroyInstance = load<PFN_vkDestroyInstance>(instance, "vkDestroyInstance");
    if (validation) {
        auto createMessenger =
            load<PFN_vkCreateDebugUtilsMessengerEXT>(instance, "vkCreateDebugUtilsMessengerEXT");
        state->destroyMessenger =
            load<PFN_vkDestroyDebugUtilsMessengerEXT>(instance, "vkDestroyDebugUtilsMessengerEXT");
        messengerInfo.pNext = nullptr;
        if (VkResult r = createMessenger(instance, &messengerInfo, nullptr, &state->messenger);
            r != VK_SUCCESS)
            return vk::vkError("vkCreateDebugUtilsMessengerEXT", r);
    }

    auto enumerateDevices =
        load<PFN_vkEnumeratePhysicalDevices>(instance, "vkEnumeratePhysicalDevices");
    auto getProperties =
        load<PFN_vkGetPhysicalDeviceProperties>(instance, "vkGetPhysicalDeviceProperties");
    uint32_t count = 0;
    enumerateDevices(instance, &count, nullptr);
    std::vector<VkPhysicalDevice> devices(count);
    enumerateDevices(instance, &count, devices.data());
    VkPhysicalDevice chosen = VK_NULL_HANDLE;
    VkPhysicalDeviceProperties chosenProps{};
    std::string available;
    auto pick = [&](auto accept) {
        for (VkPhysicalDevice pd : devices) {
            VkPhysicalDeviceProperties p{};
            getProperties(pd, &p);
            if (p.apiVersion < VK_API_VERSION_1_3 || !accept(p))
                continue;
            chosen = pd;
            chosenProps = p;
            return true;
        }
        return false;
    };
    for (VkPhysicalDevice pd : devices) {
        VkPhysicalDeviceProperties p{};
        getProperties(pd, &p);
        available += std::string(available.empty() ? "" : ", ") + p.deviceName;
    }
    auto isCpu = [](const VkPhysicalDeviceProperties& p) {
        return p.deviceType == VK_PHYSICAL_DEVICE_TYPE_CPU;
    };
    if (choice == "lavapipe" || choice == "cpu") {
        pick(isCpu);
    } else if (choice == "gpu") {
        pick([&](const VkPhysicalDeviceProperties& p) { return !isCpu(p); });
    } else if (choice == "auto") {
        if (!pick([&](const VkPhysicalDeviceProperties& p) { return !isCpu(p); }))
            pick(isCpu);
    } else {
        pick([&](const VkPhysicalDeviceProperties& p) {
            return lower(p.deviceName).find(choice) != std::string::npos;
        });
    }
    if (chosen == VK_NULL_HANDLE)
        return makeError("no Vulkan 1.3 device matches '" + choice +
                         "' (available: " + (available.empty() ? "none" : available) + ")");
    state->deviceName = chosenProps.deviceName;
    state->cpuDevice = isCpu(chosenProps);

    auto getQueues = load<PFN_vkGetPhysicalDeviceQueueFamilyProperties>(
        instance, "vkGetPhysicalDeviceQueueFamilyProperties");
    uint32_t familyCount = 0;
    getQueues(chosen, &familyCount, nullptr);
    std::vector<VkQueueFamilyProperties> families(familyCount);
    getQueues(chosen, &familyCount, families.data());
    uint32_t family = UINT32_MAX;
    for (uint32_t i = 0; i < familyCount; ++i)
        if ((families[i].queueFlags & VK_QUEUE_GRAPHICS_BIT) &&
            (families[i].queueFlags & VK_QUEUE_COMPUTE_BIT)) {
            family = i;
            break;
        }
    if (family == UINT32_MAX)
        return makeError(state->deviceName + " has no graphics+compute queue family");

    // Enable what hatch::requiredDeviceFeatures() asks for.
    const RequiredFeatures required = requiredDeviceFeatures();
    VkPhysicalDeviceVulkan13Features f13{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
    VkPhysicalDeviceFeatures2 supported{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2};
    supported.pNext = &f13;
    load<PFN_vkGetPhysicalDeviceFeatures2>(instance, "vkGetPhysicalDeviceFeatures2")(chosen,
                                                                                     &supported);
    if ((required.shaderInt64 && !supported.features.shaderInt64) ||
        (required.maintenance4 && !f13.maintenance4) ||
        (required.synchronization2 && !f13.synchronization2) ||
        (required.dynamicRendering && !f13.dynamicRendering))
        return makeError(state->deviceName + " lacks a feature hatch needs (shaderInt64, "
                                             "maintenance4, synchronization2, dynamicRendering)");
    VkPhysicalDeviceVulkan13Features enable13{
        VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
    enable13.maintenance4 = required.maintenance4;
    enable13.synchronization2 = required.synchronization2;
    enable13.dynamicRendering = required.dynamicRendering;
    VkPhysicalDeviceFeatures2 enable{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2};
    enable.pNext = &enable13;
    enable.features.shaderInt64 = required.shaderInt64;
    // Optional: anisotropic filtering (RendererDesc::maxAnisotropy) where the device has it.
    enable.features.samplerAnisotropy = supported.features.samplerAnisotropy;
    state->anisotropy = supported.features.samplerAnisotropy == VK_TRUE;

    const float priority = 1.0f;
    VkDeviceQueueCreateInfo queueInfo{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
    queueInfo.queueFamilyIndex = family;
    queueInfo.queueCount = 1;
    queueInfo.pQueuePriorities = &priority;
    VkDeviceCreateInfo deviceInfo{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO};
    deviceInfo.pNext = &enable;
    deviceInfo.queueCreateInfoCount = 1;
    deviceInfo.pQueueCreateInfos = &queueInfo;
    auto createDevice = load<PFN_vkCreateDevice>(instance, "vkCreateDevice");
    VkDevice device = VK_NULL_HANDLE;
    if (VkResult r = createDevice(chosen, &deviceInfo, nullptr, &device); r != VK_SUCCESS)
        return vk::vkError("vkCreateDevice", r);
    auto getDeviceProc = load<PFN_vkGetDeviceProcAddr>(instance, "vkGetDeviceProcAddr");
    state->destroyDevice =
        reinterpret_cast<PFN_vkDestroyDevice>(getDeviceProc(device, "vkDestroyDevice"));
    state->deviceWaitIdle =
        reinterpret_cast<PFN_vkDeviceWaitIdle>(getDeviceProc(device, "vkDeviceWaitIdle"));
    auto getQueue =
        reinterpret_cast<PFN_vkGetDeviceQueue>(getDeviceProc(device, "vkGetDeviceQueue"));
    state->handles.physicalDevice = chosen;
    state->handles.device = device;
    state->handles.queueFamily = family;
    getQueue(device, family, 0, &state->handles.queue);
    state->handles.getInstanceProcAddr = vkGetInstanceProcAddr;
    if (options.printDevice)
        std::fprintf(stderr, "hatch: using %s (%s)\n", state->deviceName.c_str(),
                     state->cpuDevice ? "CPU" : "GPU");
    return HeadlessContext(std::move(state));
}

} // namespace hatch
