// Images and buffers with their own memory: the depth (and multisampled colour) attachment and the
// screenshot's host-visible readback buffer.
#pragma once

#include "device_object.hpp"
#include "vulkan_device.hpp"

namespace hatch::viewer {

/// A 2D image with one mip level and layer, its memory and a view of it.
struct GpuImage {
    DeviceObject<VkImage> image;
    DeviceObject<VkDeviceMemory> memory;
    DeviceObject<VkImageView> view;
};

GpuImage makeImage(const Device& device, VkExtent2D extent, VkFormat format,
                   VkImageUsageFlags usage, VkImageAspectFlags aspect,
                   VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT);

/// A host-visible, host-coherent buffer, mapped while it lives.
struct GpuBuffer {
    DeviceObject<VkBuffer> buffer;
    DeviceObject<VkDeviceMemory> memory;
    void* mapped = nullptr;
    VkDeviceSize size = 0;
};

GpuBuffer makeReadbackBuffer(const Device& device, VkDeviceSize size);
/// The same with other usage (TRANSFER_SRC for pixels the host writes and a copy reads).
GpuBuffer makeHostBuffer(const Device& device, VkDeviceSize size, VkBufferUsageFlags usage);

} // namespace hatch::viewer
