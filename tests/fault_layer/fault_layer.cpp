// VK_LAYER_HATCH_fault_injection: a Vulkan layer, for tests only, that makes a device fail as
// real ones do when memory runs out or the device is lost, under any program (the CLIs
// included) without a hook in the program.
//
// Environment (read once, when the first instance is created):
//   HATCH_FAULT_OOM_AT=N   the Nth resource-creating call (memory, buffers, images, views,
//                          descriptor pools and sets, command pools and buffers, pipelines,
//                          shader modules, samplers, fences, query pools, maps) returns
//                          VK_ERROR_OUT_OF_DEVICE_MEMORY without reaching the driver.
//   HATCH_FAULT_LOST_AT=N  from the Nth queue submission or wait on, every submission, fence
//                          wait, fence status and idle wait returns VK_ERROR_DEVICE_LOST; the
//                          work already submitted is drained first, so that a program which
//                          then frees its resources frees idle ones, as after a real loss.
//   HATCH_FAULT_COUNTS=FILE at each vkDestroyDevice, appends "creations=A submissions=B
//                          injected=C": the calls counted, for a test that loops N over all of
//                          them, and how many faults this process injected (0 when its run
//                          made fewer calls than N: the number of fence waits of a bake that
//                          polls its progress depends on timing).
// Counting starts at 1 and covers every device of the process.
//
// The driver never sees an injected failure, so the faults exercise the program's handling,
// not the driver's (lavapipe crashes when its own allocations fail in the middle of recording).
#include <vulkan/vk_layer.h>
#include <vulkan/vulkan.h>

#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <string>
#include <unordered_map>

#define HATCH_LAYER_EXPORT extern "C" __attribute__((visibility("default")))

namespace {

// The device functions this layer intercepts or forwards to its own code.
struct DeviceTable {
    PFN_vkGetDeviceProcAddr getDeviceProcAddr = nullptr;
    PFN_vkDestroyDevice destroyDevice = nullptr;
    PFN_vkDeviceWaitIdle deviceWaitIdle = nullptr;
    PFN_vkQueueSubmit queueSubmit = nullptr;
    PFN_vkQueueSubmit2 queueSubmit2 = nullptr;
    PFN_vkQueueWaitIdle queueWaitIdle = nullptr;
    PFN_vkWaitForFences waitForFences = nullptr;
    PFN_vkGetFenceStatus getFenceStatus = nullptr;
    PFN_vkAllocateMemory allocateMemory = nullptr;
    PFN_vkCreateBuffer createBuffer = nullptr;
    PFN_vkCreateImage createImage = nullptr;
    PFN_vkCreateImageView createImageView = nullptr;
    PFN_vkCreateDescriptorPool createDescriptorPool = nullptr;
    PFN_vkAllocateDescriptorSets allocateDescriptorSets = nullptr;
    PFN_vkCreateCommandPool createCommandPool = nullptr;
    PFN_vkAllocateCommandBuffers allocateCommandBuffers = nullptr;
    PFN_vkCreateComputePipelines createComputePipelines = nullptr;
    PFN_vkCreateGraphicsPipelines createGraphicsPipelines = nullptr;
    PFN_vkCreateShaderModule createShaderModule = nullptr;
    PFN_vkCreateSampler createSampler = nullptr;
    PFN_vkCreateFence createFence = nullptr;
    PFN_vkCreateQueryPool createQueryPool = nullptr;
    PFN_vkMapMemory mapMemory = nullptr;
    VkDevice device = VK_NULL_HANDLE;
};

struct InstanceTable {
    PFN_vkGetInstanceProcAddr getInstanceProcAddr = nullptr;
    PFN_vkDestroyInstance destroyInstance = nullptr;
};

struct FaultPlan {
    uint64_t oomAt = 0;  // 0: never
    uint64_t lostAt = 0; // 0: never
    std::string countsFile;
};

// A layer is loaded once per process and its entry points carry no user data, so its state
// lives here, behind one mutex (tables) and atomics (counters).
struct LayerState {
    std::mutex mutex;
    std::unordered_map<void*, InstanceTable> instances; // by dispatch key
    std::unordered_map<void*, DeviceTable> devices;     // by dispatch key (device and queues)
    FaultPlan plan;
    bool planRead = false;
    std::atomic<uint64_t> creations{0};
    std::atomic<uint64_t> submissions{0};
    std::atomic<bool> lost{false};
    std::atomic<uint64_t> injected{0};
};

LayerState& state() {
    static LayerState layerState;
    return layerState;
}

void* dispatchKey(const void* handle) {
    return *static_cast<void* const*>(handle);
}

uint64_t envNumber(const char* name) {
    const char* text = std::getenv(name);
    return text ? std::strtoull(text, nullptr, 10) : 0;
}

void readPlanOnce() {
    LayerState& s = state();
    std::lock_guard<std::mutex> lock(s.mutex);
    if (s.planRead)
        return;
    s.plan.oomAt = envNumber("HATCH_FAULT_OOM_AT");
    s.plan.lostAt = envNumber("HATCH_FAULT_LOST_AT");
    if (const char* path = std::getenv("HATCH_FAULT_COUNTS"))
        s.plan.countsFile = path;
    s.planRead = true;
}

DeviceTable& deviceTable(const void* handle) {
    LayerState& s = state();
    std::lock_guard<std::mutex> lock(s.mutex);
    return s.devices.at(dispatchKey(handle));
}

// True when this resource-creating call is the one to fail.
bool failThisCreation() {
    const uint64_t n = ++state().creations;
    const bool fail = state().plan.oomAt != 0 && n == state().plan.oomAt;
    if (fail)
        ++state().injected;
    return fail;
}

// True when the device is (now) lost; on the transition, drains the real device.
bool deviceLostAt(DeviceTable& table, bool countsAsSubmission) {
    LayerState& s = state();
    if (countsAsSubmission) {
        const uint64_t n = ++s.submissions;
        if (s.plan.lostAt != 0 && n >= s.plan.lostAt && !s.lost.exchange(true)) {
            ++s.injected;
            table.deviceWaitIdle(table.device);
        }
    }
    return s.lost.load();
}

// ---- device functions ------------------------------------------------------------------

VKAPI_ATTR VkResult VKAPI_CALL QueueSubmit(VkQueue queue, uint32_t count,
                                           const VkSubmitInfo* submits, VkFence fence) {
    DeviceTable& t = deviceTable(queue);
    if (deviceLostAt(t, true))
        return VK_ERROR_DEVICE_LOST;
    return t.queueSubmit(queue, count, submits, fence);
}

VKAPI_ATTR VkResult VKAPI_CALL QueueSubmit2(VkQueue queue, uint32_t count,
                                            const VkSubmitInfo2* submits, VkFence fence) {
    DeviceTable& t = deviceTable(queue);
    if (deviceLostAt(t, true))
        return VK_ERROR_DEVICE_LOST;
    return t.queueSubmit2(queue, count, submits, fence);
}

VKAPI_ATTR VkResult VKAPI_CALL QueueWaitIdle(VkQueue queue) {
    DeviceTable& t = deviceTable(queue);
    if (deviceLostAt(t, true))
        return VK_ERROR_DEVICE_LOST;
    return t.queueWaitIdle(queue);
}

VKAPI_ATTR VkResult VKAPI_CALL WaitForFences(VkDevice device, uint32_t count, const VkFence* fences,
                                             VkBool32 waitAll, uint64_t timeout) {
    DeviceTable& t = deviceTable(device);
    if (deviceLostAt(t, true))
        return VK_ERROR_DEVICE_LOST;
    return t.waitForFences(device, count, fences, waitAll, timeout);
}

VKAPI_ATTR VkResult VKAPI_CALL GetFenceStatus(VkDevice device, VkFence fence) {
    DeviceTable& t = deviceTable(device);
    if (deviceLostAt(t, false))
        return VK_ERROR_DEVICE_LOST;
    return t.getFenceStatus(device, fence);
}

VKAPI_ATTR VkResult VKAPI_CALL DeviceWaitIdle(VkDevice device) {
    DeviceTable& t = deviceTable(device);
    const VkResult idle = t.deviceWaitIdle(device);
    return deviceLostAt(t, false) ? VK_ERROR_DEVICE_LOST : idle;
}

VKAPI_ATTR VkResult VKAPI_CALL AllocateMemory(VkDevice device, const VkMemoryAllocateInfo* info,
                                              const VkAllocationCallbacks* allocator,
                                              VkDeviceMemory* memory) {
    if (failThisCreation())
        return VK_ERROR_OUT_OF_DEVICE_MEMORY;
    return deviceTable(device).allocateMemory(device, info, allocator, memory);
}

VKAPI_ATTR VkResult VKAPI_CALL CreateBuffer(VkDevice device, const VkBufferCreateInfo* info,
                                            const VkAllocationCallbacks* allocator,
                                            VkBuffer* buffer) {
    if (failThisCreation())
        return VK_ERROR_OUT_OF_DEVICE_MEMORY;
    return deviceTable(device).createBuffer(device, info, allocator, buffer);
}

VKAPI_ATTR VkResult VKAPI_CALL CreateImage(VkDevice device, const VkImageCreateInfo* info,
                                           const VkAllocationCallbacks* allocator, VkImage* image) {
    if (failThisCreation())
        return VK_ERROR_OUT_OF_DEVICE_MEMORY;
    return deviceTable(device).createImage(device, info, allocator, image);
}

VKAPI_ATTR VkResult VKAPI_CALL CreateImageView(VkDevice device, const VkImageViewCreateInfo* info,
                                               const VkAllocationCallbacks* allocator,
                                               VkImageView* view) {
    if (failThisCreation())
        return VK_ERROR_OUT_OF_DEVICE_MEMORY;
    return deviceTable(device).createImageView(device, info, allocator, view);
}

VKAPI_ATTR VkResult VKAPI_CALL CreateDescriptorPool(VkDevice device,
                                                    const VkDescriptorPoolCreateInfo* info,
                                                    const VkAllocationCallbacks* allocator,
                                                    VkDescriptorPool* pool) {
    if (failThisCreation())
        return VK_ERROR_OUT_OF_DEVICE_MEMORY;
    return deviceTable(device).createDescriptorPool(device, info, allocator, pool);
}

VKAPI_ATTR VkResult VKAPI_CALL AllocateDescriptorSets(VkDevice device,
                                                      const VkDescriptorSetAllocateInfo* info,
                                                      VkDescriptorSet* sets) {
    if (failThisCreation()) {
        for (uint32_t i = 0; i < info->descriptorSetCount; ++i)
            sets[i] = VK_NULL_HANDLE;
        return VK_ERROR_OUT_OF_DEVICE_MEMORY;
    }
    return deviceTable(device).allocateDescriptorSets(device, info, sets);
}

VKAPI_ATTR VkResult VKAPI_CALL CreateCommandPool(VkDevice device,
                                                 const VkCommandPoolCreateInfo* info,
                                                 const VkAllocationCallbacks* allocator,
                                                 VkCommandPool* pool) {
    if (failThisCreation())
        return VK_ERROR_OUT_OF_DEVICE_MEMORY;
    return deviceTable(device).createCommandPool(device, info, allocator, pool);
}

VKAPI_ATTR VkResult VKAPI_CALL AllocateCommandBuffers(VkDevice device,
                                                      const VkCommandBufferAllocateInfo* info,
                                                      VkCommandBuffer* buffers) {
    if (failThisCreation()) {
        for (uint32_t i = 0; i < info->commandBufferCount; ++i)
            buffers[i] = VK_NULL_HANDLE;
        return VK_ERROR_OUT_OF_DEVICE_MEMORY;
    }
    return deviceTable(device).allocateCommandBuffers(device, info, buffers);
}

VKAPI_ATTR VkResult VKAPI_CALL CreateComputePipelines(VkDevice device, VkPipelineCache cache,
                                                      uint32_t count,
                                                      const VkComputePipelineCreateInfo* infos,
                                                      const VkAllocationCallbacks* allocator,
                                                      VkPipeline* pipelines) {
    if (failThisCreation()) {
        for (uint32_t i = 0; i < count; ++i)
            pipelines[i] = VK_NULL_HANDLE;
        return VK_ERROR_OUT_OF_DEVICE_MEMORY;
    }
    return deviceTable(device).createComputePipelines(device, cache, count, infos, allocator,
                                                      pipelines);
}

VKAPI_ATTR VkResult VKAPI_CALL CreateGraphicsPipelines(VkDevice device, VkPipelineCache cache,
                                                       uint32_t count,
                                                       const VkGraphicsPipelineCreateInfo* infos,
                                                       const VkAllocationCallbacks* allocator,
                                                       VkPipeline* pipelines) {
    if (failThisCreation()) {
        for (uint32_t i = 0; i < count; ++i)
            pipelines[i] = VK_NULL_HANDLE;
        return VK_ERROR_OUT_OF_DEVICE_MEMORY;
    }
    return deviceTable(device).createGraphicsPipelines(device, cache, count, infos, allocator,
                                                       pipelines);
}

VKAPI_ATTR VkResult VKAPI_CALL CreateShaderModule(VkDevice device,
                                                  const VkShaderModuleCreateInfo* info,
                                                  const VkAllocationCallbacks* allocator,
                                                  VkShaderModule* module) {
    if (failThisCreation())
        return VK_ERROR_OUT_OF_DEVICE_MEMORY;
    return deviceTable(device).createShaderModule(device, info, allocator, module);
}

VKAPI_ATTR VkResult VKAPI_CALL CreateSampler(VkDevice device, const VkSamplerCreateInfo* info,
                                             const VkAllocationCallbacks* allocator,
                                             VkSampler* sampler) {
    if (failThisCreation())
        return VK_ERROR_OUT_OF_DEVICE_MEMORY;
    return deviceTable(device).createSampler(device, info, allocator, sampler);
}

VKAPI_ATTR VkResult VKAPI_CALL CreateFence(VkDevice device, const VkFenceCreateInfo* info,
                                           const VkAllocationCallbacks* allocator, VkFence* fence) {
    if (failThisCreation())
        return VK_ERROR_OUT_OF_DEVICE_MEMORY;
    return deviceTable(device).createFence(device, info, allocator, fence);
}

VKAPI_ATTR VkResult VKAPI_CALL CreateQueryPool(VkDevice device, const VkQueryPoolCreateInfo* info,
                                               const VkAllocationCallbacks* allocator,
                                               VkQueryPool* pool) {
    if (failThisCreation())
        return VK_ERROR_OUT_OF_DEVICE_MEMORY;
    return deviceTable(device).createQueryPool(device, info, allocator, pool);
}

VKAPI_ATTR VkResult VKAPI_CALL MapMemory(VkDevice device, VkDeviceMemory memory,
                                         VkDeviceSize offset, VkDeviceSize size,
                                         VkMemoryMapFlags flags, void** data) {
    if (failThisCreation())
        return VK_ERROR_MEMORY_MAP_FAILED;
    return deviceTable(device).mapMemory(device, memory, offset, size, flags, data);
}

void appendCounts() {
    LayerState& s = state();
    if (s.plan.countsFile.empty())
        return;
    if (FILE* file = std::fopen(s.plan.countsFile.c_str(), "a")) {
        std::fprintf(file, "creations=%llu submissions=%llu injected=%llu\n",
                     static_cast<unsigned long long>(s.creations.load()),
                     static_cast<unsigned long long>(s.submissions.load()),
                     static_cast<unsigned long long>(s.injected.load()));
        std::fclose(file);
    }
}

VKAPI_ATTR void VKAPI_CALL DestroyDevice(VkDevice device, const VkAllocationCallbacks* allocator) {
    if (device == VK_NULL_HANDLE)
        return;
    DeviceTable table = deviceTable(device);
    appendCounts();
    {
        std::lock_guard<std::mutex> lock(state().mutex);
        state().devices.erase(dispatchKey(device));
    }
    table.destroyDevice(device, allocator);
}

PFN_vkVoidFunction interceptedDeviceFunction(const char* name);

VKAPI_ATTR PFN_vkVoidFunction VKAPI_CALL GetDeviceProcAddr(VkDevice device, const char* name) {
    if (PFN_vkVoidFunction own = interceptedDeviceFunction(name))
        return own;
    return deviceTable(device).getDeviceProcAddr(device, name);
}

template <typename Pfn> PFN_vkVoidFunction asVoid(Pfn function) {
    return reinterpret_cast<PFN_vkVoidFunction>(function);
}

PFN_vkVoidFunction interceptedDeviceFunction(const char* name) {
    struct Entry {
        const char* name;
        PFN_vkVoidFunction function;
    };
    static const Entry entries[] = {
        {"vkGetDeviceProcAddr", asVoid(&GetDeviceProcAddr)},
        {"vkDestroyDevice", asVoid(&DestroyDevice)},
        {"vkDeviceWaitIdle", asVoid(&DeviceWaitIdle)},
        {"vkQueueSubmit", asVoid(&QueueSubmit)},
        {"vkQueueSubmit2", asVoid(&QueueSubmit2)},
        {"vkQueueSubmit2KHR", asVoid(&QueueSubmit2)},
        {"vkQueueWaitIdle", asVoid(&QueueWaitIdle)},
        {"vkWaitForFences", asVoid(&WaitForFences)},
        {"vkGetFenceStatus", asVoid(&GetFenceStatus)},
        {"vkAllocateMemory", asVoid(&AllocateMemory)},
        {"vkCreateBuffer", asVoid(&CreateBuffer)},
        {"vkCreateImage", asVoid(&CreateImage)},
        {"vkCreateImageView", asVoid(&CreateImageView)},
        {"vkCreateDescriptorPool", asVoid(&CreateDescriptorPool)},
        {"vkAllocateDescriptorSets", asVoid(&AllocateDescriptorSets)},
        {"vkCreateCommandPool", asVoid(&CreateCommandPool)},
        {"vkAllocateCommandBuffers", asVoid(&AllocateCommandBuffers)},
        {"vkCreateComputePipelines", asVoid(&CreateComputePipelines)},
        {"vkCreateGraphicsPipelines", asVoid(&CreateGraphicsPipelines)},
        {"vkCreateShaderModule", asVoid(&CreateShaderModule)},
        {"vkCreateSampler", asVoid(&CreateSampler)},
        {"vkCreateFence", asVoid(&CreateFence)},
        {"vkCreateQueryPool", asVoid(&CreateQueryPool)},
        {"vkMapMemory", asVoid(&MapMemory)},
    };
    for (const Entry& entry : entries)
        if (std::strcmp(entry.name, name) == 0)
            return entry.function;
    return nullptr;
}

// ---- instance functions ----------------------------------------------------------------

template <typename Info> Info* findLinkInfo(const void* next, VkStructureType type) {
    auto* info = static_cast<Info*>(const_cast<void*>(next));
    while (info && !(info->sType == type && info->function == VK_LAYER_LINK_INFO))
        info = static_cast<Info*>(const_cast<void*>(info->pNext));
    return info;
}

VKAPI_ATTR VkResult VKAPI_CALL CreateInstance(const VkInstanceCreateInfo* info,
                                              const VkAllocationCallbacks* allocator,
                                              VkInstance* instance) {
    readPlanOnce();
    auto* link = findLinkInfo<VkLayerInstanceCreateInfo>(
        info->pNext, VK_STRUCTURE_TYPE_LOADER_INSTANCE_CREATE_INFO);
    if (!link || !link->u.pLayerInfo)
        return VK_ERROR_INITIALIZATION_FAILED;
    PFN_vkGetInstanceProcAddr nextGipa = link->u.pLayerInfo->pfnNextGetInstanceProcAddr;
    link->u.pLayerInfo = link->u.pLayerInfo->pNext; // the next layer's view of the chain
    auto nextCreate =
        reinterpret_cast<PFN_vkCreateInstance>(nextGipa(VK_NULL_HANDLE, "vkCreateInstance"));
    const VkResult result = nextCreate(info, allocator, instance);
    if (result != VK_SUCCESS)
        return result;
    InstanceTable table;
    table.getInstanceProcAddr = nextGipa;
    table.destroyInstance =
        reinterpret_cast<PFN_vkDestroyInstance>(nextGipa(*instance, "vkDestroyInstance"));
    std::lock_guard<std::mutex> lock(state().mutex);
    state().instances[dispatchKey(*instance)] = table;
    return VK_SUCCESS;
}

VKAPI_ATTR void VKAPI_CALL DestroyInstance(VkInstance instance,
                                           const VkAllocationCallbacks* allocator) {
    if (instance == VK_NULL_HANDLE)
        return;
    InstanceTable table;
    {
        std::lock_guard<std::mutex> lock(state().mutex);
        auto found = state().instances.find(dispatchKey(instance));
        if (found == state().instances.end())
            return;
        table = found->second;
        state().instances.erase(found);
    }
    table.destroyInstance(instance, allocator);
}

template <typename Pfn>
Pfn loadDevice(PFN_vkGetDeviceProcAddr gdpa, VkDevice device, const char* name) {
    return reinterpret_cast<Pfn>(gdpa(device, name));
}

VKAPI_ATTR VkResult VKAPI_CALL CreateDevice(VkPhysicalDevice physicalDevice,
                                            const VkDeviceCreateInfo* info,
                                            const VkAllocationCallbacks* allocator,
                                            VkDevice* device) {
    auto* link = findLinkInfo<VkLayerDeviceCreateInfo>(info->pNext,
                                                       VK_STRUCTURE_TYPE_LOADER_DEVICE_CREATE_INFO);
    if (!link || !link->u.pLayerInfo)
        return VK_ERROR_INITIALIZATION_FAILED;
    PFN_vkGetInstanceProcAddr nextGipa = link->u.pLayerInfo->pfnNextGetInstanceProcAddr;
    PFN_vkGetDeviceProcAddr nextGdpa = link->u.pLayerInfo->pfnNextGetDeviceProcAddr;
    link->u.pLayerInfo = link->u.pLayerInfo->pNext;
    auto nextCreate =
        reinterpret_cast<PFN_vkCreateDevice>(nextGipa(VK_NULL_HANDLE, "vkCreateDevice"));
    const VkResult result = nextCreate(physicalDevice, info, allocator, device);
    if (result != VK_SUCCESS)
        return result;
    DeviceTable t;
    VkDevice d = *device;
    t.device = d;
    t.getDeviceProcAddr = nextGdpa;
    t.destroyDevice = loadDevice<PFN_vkDestroyDevice>(nextGdpa, d, "vkDestroyDevice");
    t.deviceWaitIdle = loadDevice<PFN_vkDeviceWaitIdle>(nextGdpa, d, "vkDeviceWaitIdle");
    t.queueSubmit = loadDevice<PFN_vkQueueSubmit>(nextGdpa, d, "vkQueueSubmit");
    t.queueSubmit2 = loadDevice<PFN_vkQueueSubmit2>(nextGdpa, d, "vkQueueSubmit2");
    if (!t.queueSubmit2)
        t.queueSubmit2 = loadDevice<PFN_vkQueueSubmit2>(nextGdpa, d, "vkQueueSubmit2KHR");
    t.queueWaitIdle = loadDevice<PFN_vkQueueWaitIdle>(nextGdpa, d, "vkQueueWaitIdle");
    t.waitForFences = loadDevice<PFN_vkWaitForFences>(nextGdpa, d, "vkWaitForFences");
    t.getFenceStatus = loadDevice<PFN_vkGetFenceStatus>(nextGdpa, d, "vkGetFenceStatus");
    t.allocateMemory = loadDevice<PFN_vkAllocateMemory>(nextGdpa, d, "vkAllocateMemory");
    t.createBuffer = loadDevice<PFN_vkCreateBuffer>(nextGdpa, d, "vkCreateBuffer");
    t.createImage = loadDevice<PFN_vkCreateImage>(nextGdpa, d, "vkCreateImage");
    t.createImageView = loadDevice<PFN_vkCreateImageView>(nextGdpa, d, "vkCreateImageView");
    t.createDescriptorPool =
        loadDevice<PFN_vkCreateDescriptorPool>(nextGdpa, d, "vkCreateDescriptorPool");
    t.allocateDescriptorSets =
        loadDevice<PFN_vkAllocateDescriptorSets>(nextGdpa, d, "vkAllocateDescriptorSets");
    t.createCommandPool = loadDevice<PFN_vkCreateCommandPool>(nextGdpa, d, "vkCreateCommandPool");
    t.allocateCommandBuffers =
        loadDevice<PFN_vkAllocateCommandBuffers>(nextGdpa, d, "vkAllocateCommandBuffers");
    t.createComputePipelines =
        loadDevice<PFN_vkCreateComputePipelines>(nextGdpa, d, "vkCreateComputePipelines");
    t.createGraphicsPipelines =
        loadDevice<PFN_vkCreateGraphicsPipelines>(nextGdpa, d, "vkCreateGraphicsPipelines");
    t.createShaderModule =
        loadDevice<PFN_vkCreateShaderModule>(nextGdpa, d, "vkCreateShaderModule");
    t.createSampler = loadDevice<PFN_vkCreateSampler>(nextGdpa, d, "vkCreateSampler");
    t.createFence = loadDevice<PFN_vkCreateFence>(nextGdpa, d, "vkCreateFence");
    t.createQueryPool = loadDevice<PFN_vkCreateQueryPool>(nextGdpa, d, "vkCreateQueryPool");
    t.mapMemory = loadDevice<PFN_vkMapMemory>(nextGdpa, d, "vkMapMemory");
    std::lock_guard<std::mutex> lock(state().mutex);
    state().devices[dispatchKey(d)] = t;
    return VK_SUCCESS;
}

VKAPI_ATTR PFN_vkVoidFunction VKAPI_CALL GetInstanceProcAddr(VkInstance instance,
                                                             const char* name) {
    if (std::strcmp(name, "vkGetInstanceProcAddr") == 0)
        return asVoid(&GetInstanceProcAddr);
    if (std::strcmp(name, "vkCreateInstance") == 0)
        return asVoid(&CreateInstance);
    if (std::strcmp(name, "vkDestroyInstance") == 0)
        return asVoid(&DestroyInstance);
    if (std::strcmp(name, "vkCreateDevice") == 0)
        return asVoid(&CreateDevice);
    if (PFN_vkVoidFunction own = interceptedDeviceFunction(name))
        return own;
    if (instance == VK_NULL_HANDLE)
        return nullptr;
    PFN_vkGetInstanceProcAddr next = nullptr;
    {
        std::lock_guard<std::mutex> lock(state().mutex);
        auto found = state().instances.find(dispatchKey(instance));
        if (found == state().instances.end())
            return nullptr;
        next = found->second.getInstanceProcAddr;
    }
    return next(instance, name);
}

} // namespace

HATCH_LAYER_EXPORT VKAPI_ATTR VkResult VKAPI_CALL
vkNegotiateLoaderLayerInterfaceVersion(VkNegotiateLayerInterface* version) {
    if (!version || version->sType != LAYER_NEGOTIATE_INTERFACE_STRUCT)
        return VK_ERROR_INITIALIZATION_FAILED;
    if (version->loaderLayerInterfaceVersion > 2)
        version->loaderLayerInterfaceVersion = 2;
    version->pfnGetInstanceProcAddr = &GetInstanceProcAddr;
    version->pfnGetDeviceProcAddr = &GetDeviceProcAddr;
    version->pfnGetPhysicalDeviceProcAddr = nullptr;
    return VK_SUCCESS;
}
