// Image: a 2D (array) VkImage with its own device-local memory and a view of all levels and
// layers.
#pragma once

#include "hatch/vk/buffer.hpp"

namespace hatch::vk {

struct ImageDesc {
    VkFormat format = VK_FORMAT_R8_UNORM;
    uint32_t width = 1, height = 1;
    uint32_t mipLevels = 1;
    uint32_t layers = 1;
    VkImageUsageFlags usage = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT;
    VkImageViewType viewType = VK_IMAGE_VIEW_TYPE_2D_ARRAY;
    VkImageAspectFlags aspect = VK_IMAGE_ASPECT_COLOR_BIT;
    VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT;
};

class Image {
public:
    static Result<Image> create(const MemoryContext& ctx, const ImageDesc& desc);
    Image() = default;

    VkImage get() const { return image_.get(); }
    VkImageView view() const { return view_.get(); }
    const ImageDesc& desc() const { return desc_; }
    VkImageSubresourceRange fullRange() const {
        return {desc_.aspect, 0, desc_.mipLevels, 0, desc_.layers};
    }

private:
    Unique<VkDeviceMemory> memory_;
    Unique<VkImage> image_;
    Unique<VkImageView> view_;
    ImageDesc desc_;
};

} // namespace hatch::vk
