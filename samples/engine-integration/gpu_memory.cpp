#include "gpu_memory.hpp"

#include "host_error.hpp"

#include <optional>

namespace host {

namespace {

std::optional<uint32_t> findMemoryType(const VkPhysicalDeviceMemoryProperties& properties,
                                       uint32_t allowedTypes, VkMemoryPropertyFlags wanted) {
    for (uint32_t i = 0; i < properties.memoryTypeCount; ++i)
        if ((allowedTypes & (1u << i)) &&
            (properties.memoryTypes[i].propertyFlags & wanted) == wanted)
            return i;
    return std::nullopt;
}

struct Allocation {
    DeviceObject<VkDeviceMemory> memory;
    VkMemoryPropertyFlags flags = 0;
};

/// Dedicated memory of the first type with `preferred`, else with `required`.
Allocation allocate(const HostDevice& device, const VkMemoryRequirements& requirements,
                    VkMemoryPropertyFlags required, VkMemoryPropertyFlags preferred) {
    const VulkanApi& api = device.api();
    VkPhysicalDeviceMemoryProperties properties{};
    api.vkGetPhysicalDeviceMemoryProperties(device.physical(), &properties);
    auto type = findMemoryType(properties, requirements.memoryTypeBits, preferred);
    if (!type)
        type = findMemoryType(properties, requirements.memoryTypeBits, required);
    if (!type)
        throw HostError("no suitable Vulkan memory type");
    VkMemoryAllocateInfo info{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
    info.allocationSize = requirements.size;
    info.memoryTypeIndex = *type;
    VkDeviceMemory memory = VK_NULL_HANDLE;
    check(api.vkAllocateMemory(device.get(), &info, nullptr, &memory), "vkAllocateMemory");
    return {DeviceObject<VkDeviceMemory>(device.get(), memory, api.vkFreeMemory),
            properties.memoryTypes[*type].propertyFlags};
}

} // namespace

GpuImage createImage(const HostDevice& device, VkExtent2D extent, VkFormat format,
                     VkImageUsageFlags usage, VkImageAspectFlags aspect) {
    const VulkanApi& api = device.api();
    GpuImage result;
    result.format = format;

    VkImageCreateInfo info{VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO};
    info.imageType = VK_IMAGE_TYPE_2D;
    info.format = format;
    info.extent = {extent.width, extent.height, 1};
    info.mipLevels = 1;
    info.arrayLayers = 1;
    info.samples = VK_SAMPLE_COUNT_1_BIT;
    info.tiling = VK_IMAGE_TILING_OPTIMAL;
    info.usage = usage;
    info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
    info.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
    VkImage image = VK_NULL_HANDLE;
    check(api.vkCreateImage(device.get(), &info, nullptr, &image), "vkCreateImage");
    result.image = DeviceObject<VkImage>(device.get(), image, api.vkDestroyImage);

    VkMemoryRequirements requirements{};
    api.vkGetImageMemoryRequirements(device.get(), image, &requirements);
    result.memory = allocate(device, requirements, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT,
                             VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT)
                        .memory;
    check(api.vkBindImageMemory(device.get(), image, result.memory.get(), 0), "vkBindImageMemory");

    VkImageViewCreateInfo viewInfo{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
    viewInfo.image = image;
    viewInfo.viewType = VK_IMAGE_VIEW_TYPE_2D;
    viewInfo.format = format;
    viewInfo.subresourceRange = {aspect, 0, 1, 0, 1};
    VkImageView view = VK_NULL_HANDLE;
    check(api.vkCreateImageView(device.get(), &viewInfo, nullptr, &view), "vkCreateImageView");
    result.view = DeviceObject<VkImageView>(device.get(), view, api.vkDestroyImageView);
    return result;
}

GpuBuffer createReadbackBuffer(const HostDevice& device, VkDeviceSize size) {
    const VulkanApi& api = device.api();
    GpuBuffer result;
    result.size = size;
    VkBufferCreateInfo info{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
    info.size = size;
    info.usage = VK_BUFFER_USAGE_TRANSFER_DST_BIT;
    info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
    VkBuffer buffer = VK_NULL_HANDLE;
    check(api.vkCreateBuffer(device.get(), &info, nullptr, &buffer), "vkCreateBuffer");
    result.buffer = DeviceObject<VkBuffer>(device.get(), buffer, api.vkDestroyBuffer);

    VkMemoryRequirements requirements{};
    api.vkGetBufferMemoryRequirements(device.get(), buffer, &requirements);
    Allocation allocation =
        allocate(device, requirements, VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT,
                 VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_CACHED_BIT);
    result.memory = std::move(allocation.memory);
    result.coherent = allocation.flags & VK_MEMORY_PROPERTY_HOST_COHERENT_BIT;
    check(api.vkBindBufferMemory(device.get(), buffer, result.memory.get(), 0),
          "vkBindBufferMemory");
    // Unmapped implicitly when the memory is freed.
    check(api.vkMapMemory(device.get(), result.memory.get(), 0, VK_WHOLE_SIZE, 0, &result.mapped),
          "vkMapMemory");
    return result;
}

void invalidate(const HostDevice& device, const GpuBuffer& buffer) {
    if (buffer.coherent)
        return;
    VkMappedMemoryRange range{VK_STRUCTURE_TYPE_MAPPED_MEMORY_RANGE};
    range.memory = buffer.memory.get();
    range.offset = 0;
    range.size = VK_WHOLE_SIZE;
    check(device.api().vkInvalidateMappedMemoryRanges(device.get(), 1, &range),
          "vkInvalidateMappedMemoryRanges");
}

} // namespace host
