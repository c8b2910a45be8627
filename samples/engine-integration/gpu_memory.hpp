// The host's images and buffers with their own dedicated memory (a real engine would use a
// sub-allocator; one allocation each is plenty here).
#pragma once

#include "device_object.hpp"
#include "host_device.hpp"

namespace host {

// Members are destroyed in reverse order: view, then image or buffer, then memory.
struct GpuImage {
    DeviceObject<VkDeviceMemory> memory;
    DeviceObject<VkImage> image;
    DeviceObject<VkImageView> view;
    VkFormat format = VK_FORMAT_UNDEFINED;
};

struct GpuBuffer {
    DeviceObject<VkDeviceMemory> memory;
    DeviceObject<VkBuffer> buffer;
    VkDeviceSize size = 0;
    void* mapped = nullptr; ///< persistently mapped (host-visible buffers only)
    bool coherent = false;
};

/// A 2D device-local image with one mip and one layer, and a view of `aspect`.
GpuImage createImage(const HostDevice& device, VkExtent2D extent, VkFormat format,
                     VkImageUsageFlags usage, VkImageAspectFlags aspect);

/// A host-visible buffer (host-cached when the device offers it, for reading back), mapped.
GpuBuffer createReadbackBuffer(const HostDevice& device, VkDeviceSize size);

/// Makes the GPU's writes visible to the host (a no-op on coherent memory).
void invalidate(const HostDevice& device, const GpuBuffer& buffer);

} // namespace host
