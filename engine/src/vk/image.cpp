#include "hatch/vk/image.hpp"

namespace hatch::vk {

Result<Image> Image::create(const MemoryContext& ctx, const ImageDesc& desc) {
    const DeviceRef& d = ctx.device;
    VkImageCreateInfo info{VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO};
    info.imageType = VK_IMAGE_TYPE_2D;
    info.format = desc.format;
    info.extent = {desc.width, desc.height, 1};
    info.mipLevels = desc.mipLevels;
    info.arrayLayers = desc.layers;
    info.samples = desc.samples;
    info.tiling = VK_IMAGE_TILING_OPTIMAL;
    info.usage = desc.usage;
    info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
    info.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
    VkImage raw = VK_NULL_HANDLE;
    if (VkResult r = d.fn->vkCreateImage(d.device, &info, d.allocator, &raw); r != VK_SUCCESS)
        return vkError("vkCreateImage", r);
    Image img;
    img.desc_ = desc;
    img.image_ = Unique<VkImage>(d, raw);
    VkMemoryRequirements req{};
    d.fn->vkGetImageMemoryRequirements(d.device, raw, &req);
    auto type = findMemoryType(ctx, req.memoryTypeBits, MemoryUse::Device);
    if (!type)
        return type.error();
    VkMemoryAllocateInfo alloc{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
    alloc.allocationSize = req.size;
    alloc.memoryTypeIndex = *type;
    VkDeviceMemory memory = VK_NULL_HANDLE;
    if (VkResult r = d.fn->vkAllocateMemory(d.device, &alloc, d.allocator, &memory);
        r != VK_SUCCESS)
        return vkError("vkAllocateMemory", r);
    img.memory_ = Unique<VkDeviceMemory>(d, memory);
    if (VkResult r = d.fn->vkBindImageMemory(d.device, raw, memory, 0); r != VK_SUCCESS)
        return vkError("vkBindImageMemory", r);
    VkImageViewCreateInfo view{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
    view.image = raw;
    view.viewType = desc.viewType;
    view.format = desc.format;
    view.subresourceRange = img.fullRange();
    VkImageView rawView = VK_NULL_HANDLE;
    if (VkResult r = d.fn->vkCreateImageView(d.device, &view, d.allocator, &rawView);
        r != VK_SUCCESS)
        return vkError("vkCreateImageView", r);
    img.view_ = Unique<VkImageView>(d, rawView);
    return img;
}

} // namespace hatch::vk
