#include "gpu_memory.hpp"

#include "viewer_error.hpp"

namespace hatch::viewer {

namespace {

uint32_t memoryType(const Device& device, uint32_t typeBits, VkMemoryPropertyFlags wanted) {
    VkPhysicalDeviceMemoryProperties properties;
    vkGetPhysicalDeviceMemoryProperties(device.physical(), &properties);
    for (uint32_t i = 0; i < properties.memoryTypeCount; ++i)
        if ((typeBits & (1u << i)) && (properties.memoryTypes[i].propertyFlags & wanted) == wanted)
            return i;
    throwRuntime("no suitable Vulkan memory type");
}

DeviceObject<VkDeviceMemory> allocate(const Device& device, const VkMemoryRequirements& needs,
                                      VkMemoryPropertyFlags wanted) {
    VkMemoryAllocateInfo info{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
    info.allocationSize = needs.size;
    info.memoryTypeIndex = memoryType(device, needs.memoryTypeBits, wanted);
    VkDeviceMemory memory = VK_NULL_HANDLE;
    check(vkAllocateMemory(device.get(), &info, nullptr, &memory), "vkAllocateMemory");
    return {device.get(), memory, vkFreeMemory};
}

} // namespace

GpuImage makeImage(const Device& device, VkExtent2D extent, VkFormat format,
                   VkImageUsageFlags usage, VkImageAspectFlags aspect,
                   VkSampleCountFlagBits samples) {
    GpuImage result;
    VkImageCreateInfo info{VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO};
    info.imageType = VK_IMAGE_TYPE_2D;
    info.format = format;
    info.extent = {extent.width, extent.height, 1};
    info.mipLevels = 1;
    info.arrayLayers = 1;
    info.samples = samples;
    info.tiling = VK_IMAGE_TILING_OPTIMAL;
    info.usage = usage;
    info.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
    VkImage image = VK_NULL_HANDLE;
    check(vkCreateImage(device.get(), &info, nullptr, &image), "vkCreateImage");
    result.image = {device.get(), image, vkDestroyImage};
    VkMemoryRequirements needs;
    vkGetImageMemoryRequirements(device.get(), image, &needs);
    result.memory = allocate(device, needs, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT);
    check(vkBindImageMemory(device.get(), image, result.memory.get(), 0), "vkBindImageMemory");

    VkImageViewCreateInfo viewInfo{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
    viewInfo.image = image;
    viewInfo.viewType = VK_IMAGE_VIEW_TYPE_2D;
    viewInfo.format = format;
    viewInfo.subresourceRange = {aspect, 0, 1, 0, 1};
    VkImageView view = VK_NULL_HANDLE;
    check(vkCreateImageView(device.get(), &viewInfo, nullptr, &view), "vkCreateImageView");
    result.view = {device.get(), view, vkDestroyImageView};
    return result;
}

GpuBuffer makeReadbackBuffer(const Device& device, VkDeviceSize size) {
    return makeHostBuffer(device, size, VK_BUFFER_USAGE_TRANSFER_DST_BIT);
}

GpuBuffer makeHostBuffer(const Device& device, VkDeviceSize size, VkBufferUsageFlags usage) {
    GpuBuffer result;
    VkBufferCreateInfo info{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
    info.size = size;
    info.usage = usage;
    VkBuffer buffer = VK_NULL_HANDLE;
    check(vkCreateBuffer(device.get(), &info, nullptr, &buffer), "vkCreateBuffer");
    result.buffer = {device.get(), buffer, vkDestroyBuffer};
    VkMemoryRequirements needs;
    vkGetBufferMemoryRequirements(device.get(), buffer, &needs);
    result.memory = allocate(
        device, needs, VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT);
    check(vkBindBufferMemory(device.get(), buffer, result.memory.get(), 0), "vkBindBufferMemory");
    check(vkMapMemory(device.get(), result.memory.get(), 0, VK_WHOLE_SIZE, 0, &result.mapped),
          "vkMapMemory");
    result.size = size;
    return result;
}

} // namespace hatch::viewer
