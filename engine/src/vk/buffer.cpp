#include "hatch/vk/buffer.hpp"

namespace hatch::vk {

Result<uint32_t> findMemoryType(const MemoryContext& ctx, uint32_t typeBits, MemoryUse use) {
    VkMemoryPropertyFlags wanted = 0, preferred = 0;
    switch (use) {
    case MemoryUse::Device:
        wanted = VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT;
        break;
    case MemoryUse::Upload:
        wanted = VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT;
        preferred = VK_MEMORY_PROPERTY_HOST_COHERENT_BIT;
        break;
    case MemoryUse::Readback:
        wanted = VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT;
        preferred = VK_MEMORY_PROPERTY_HOST_CACHED_BIT;
        break;
    }
    int fallback = -1;
    for (uint32_t i = 0; i < ctx.memory.memoryTypeCount; ++i) {
        if ((typeBits & (1u << i)) == 0)
            continue;
        const VkMemoryPropertyFlags flags = ctx.memory.memoryTypes[i].propertyFlags;
        if ((flags & wanted) != wanted)
            continue;
        if ((flags & preferred) == preferred)
            return i;
        if (fallback < 0)
            fallback = int(i);
    }
    if (fallback >= 0)
        return uint32_t(fallback);
    if (use == MemoryUse::Device) // any type at all will do for device data
        for (uint32_t i = 0; i < ctx.memory.memoryTypeCount; ++i)
            if (typeBits & (1u << i))
                return i;
    return makeError("no suitable Vulkan memory type");
}

Result<Buffer> Buffer::create(const MemoryContext& ctx, VkDeviceSize size, VkBufferUsageFlags usage,
                              MemoryUse use) {
    const DeviceRef& d = ctx.device;
    VkBufferCreateInfo info{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
    info.size = size;
    info.usage = usage;
    info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
    VkBuffer raw = VK_NULL_HANDLE;
    if (VkResult r = d.fn->vkCreateBuffer(d.device, &info, d.allocator, &raw); r != VK_SUCCESS)
        return vkError("vkCreateBuffer", r);
    Buffer b;
    b.buffer_ = Unique<VkBuffer>(d, raw);
    b.size_ = size;
    VkMemoryRequirements req{};
    d.fn->vkGetBufferMemoryRequirements(d.device, raw, &req);
    auto type = findMemoryType(ctx, req.memoryTypeBits, use);
    if (!type)
        return type.error();
    VkMemoryAllocateInfo alloc{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
    alloc.allocationSize = req.size;
    alloc.memoryTypeIndex = *type;
    VkDeviceMemory memory = VK_NULL_HANDLE;
    if (VkResult r = d.fn->vkAllocateMemory(d.device, &alloc, d.allocator, &memory);
        r != VK_SUCCESS)
        return vkError("vkAllocateMemory", r);
    b.memory_ = Unique<VkDeviceMemory>(d, memory);
    if (VkResult r = d.fn->vkBindBufferMemory(d.device, raw, memory, 0); r != VK_SUCCESS)
        return vkError("vkBindBufferMemory", r);
    if (use != MemoryUse::Device) {
        b.coherent_ = (ctx.memory.memoryTypes[*type].propertyFlags &
                       VK_MEMORY_PROPERTY_HOST_COHERENT_BIT) != 0;
        if (VkResult r = d.fn->vkMapMemory(d.device, memory, 0, VK_WHOLE_SIZE, 0, &b.mapped_);
            r != VK_SUCCESS)
            return vkError("vkMapMemory", r);
    }
    return b;
}

void Buffer::flush() const {
    if (mapped_ == nullptr || coherent_)
        return;
    const DeviceRef& d = buffer_.device();
    VkMappedMemoryRange range{VK_STRUCTURE_TYPE_MAPPED_MEMORY_RANGE};
    range.memory = memory_.get();
    range.size = VK_WHOLE_SIZE;
    d.fn->vkFlushMappedMemoryRanges(d.device, 1, &range);
}

void Buffer::invalidate() const {
    if (mapped_ == nullptr || coherent_)
        return;
    const DeviceRef& d = buffer_.device();
    VkMappedMemoryRange range{VK_STRUCTURE_TYPE_MAPPED_MEMORY_RANGE};
    range.memory = memory_.get();
    range.size = VK_WHOLE_SIZE;
    d.fn->vkInvalidateMappedMemoryRanges(d.device, 1, &range);
}

} // namespace hatch::vk
