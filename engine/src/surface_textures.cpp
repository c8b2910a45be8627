#include "surface_textures.hpp"

#include "hatch/vk/transfer.hpp"
#include "texture_mips.hpp"

#include <array>
#include <string>

namespace hatch::detail {

namespace {

constexpr uint32_t kMaxTextureSize = 16384;

Result<vk::Unique<VkSampler>> createSampler(const vk::DeviceRef& d) {
    VkSamplerCreateInfo info{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
    info.magFilter = VK_FILTER_LINEAR;
    info.minFilter = VK_FILTER_LINEAR;
    info.mipmapMode = VK_SAMPLER_MIPMAP_MODE_LINEAR;
    info.addressModeU = VK_SAMPLER_ADDRESS_MODE_REPEAT;
    info.addressModeV = VK_SAMPLER_ADDRESS_MODE_REPEAT;
    info.addressModeW = VK_SAMPLER_ADDRESS_MODE_REPEAT;
    info.maxLod = VK_LOD_CLAMP_NONE;
    VkSampler sampler = VK_NULL_HANDLE;
    if (VkResult r = d.fn->vkCreateSampler(d.device, &info, d.allocator, &sampler); r != VK_SUCCESS)
        return vk::vkError("vkCreateSampler (surface texture)", r);
    return vk::Unique<VkSampler>(d, sampler);
}

} // namespace

Result<SurfaceTextures> SurfaceTextures::create(const vk::MemoryContext& memory,
                                                VkDescriptorSetLayout setLayout,
                                                const SubmitOnce& submit) {
    SurfaceTextures t;
    t.memory_ = memory;
    t.setLayout_ = setLayout;
    auto sampler = createSampler(memory.device);
    if (!sampler)
        return sampler.error();
    t.sampler_ = std::move(*sampler);
    const std::array<uint8_t, 4> white{255, 255, 255, 255};
    auto made = t.make({1, 1, white, false}, submit);
    if (!made)
        return made.error();
    t.white_ = std::move(*made);
    return t;
}

Result<TextureId> SurfaceTextures::upload(const TextureData& texture, const SubmitOnce& submit) {
    auto made = make(texture, submit);
    if (!made)
        return made.error();
    textures_.push_back(std::move(*made));
    return TextureId(textures_.size() - 1);
}

Result<SurfaceTextures::Texture> SurfaceTextures::make(const TextureData& texture,
                                                       const SubmitOnce& submit) const {
    if (texture.width == 0 || texture.height == 0 || texture.width > kMaxTextureSize ||
        texture.height > kMaxTextureSize)
        return makeError("texture: size " + std::to_string(texture.width) + "x" +
                         std::to_string(texture.height) + " is outside 1.." +
                         std::to_string(kMaxTextureSize));
    const size_t expected = size_t(texture.width) * texture.height * 4;
    if (texture.rgba.size() != expected)
        return makeError("texture: " + std::to_string(texture.rgba.size()) +
                         " bytes given, expected " + std::to_string(expected) + " (RGBA8)");
    const vk::DeviceRef& d = memory_.device;
    vk::ImageDesc desc;
    desc.format = texture.srgb ? VK_FORMAT_R8G8B8A8_SRGB : VK_FORMAT_R8G8B8A8_UNORM;
    desc.width = texture.width;
    desc.height = texture.height;
    desc.mipLevels = fullMipCount(texture.width, texture.height);
    desc.viewType = VK_IMAGE_VIEW_TYPE_2D;
    const std::vector<uint8_t> chain =
        rgbaMipChain(texture.width, texture.height, texture.rgba, texture.srgb);
    auto image = vk::Image::create(memory_, desc);
    if (!image)
        return image.error();
    auto stage = vk::makeStagingBuffer(memory_, chain);
    if (!stage)
        return stage.error();
    const auto regions = vk::packedRegions(desc, 4);
    auto uploaded = submit([&](VkCommandBuffer cmd) {
        vk::recordImageUpload(*d.fn, cmd, stage->get(), *image, regions, VK_IMAGE_LAYOUT_UNDEFINED,
                              VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                              VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
                              VK_ACCESS_2_SHADER_SAMPLED_READ_BIT);
    });
    if (!uploaded)
        return uploaded.error();

    Texture t;
    t.image = std::move(*image);
    const VkDescriptorPoolSize size{VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1};
    VkDescriptorPoolCreateInfo poolInfo{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
    poolInfo.maxSets = 1;
    poolInfo.poolSizeCount = 1;
    poolInfo.pPoolSizes = &size;
    VkDescriptorPool pool = VK_NULL_HANDLE;
    if (VkResult r = d.fn->vkCreateDescriptorPool(d.device, &poolInfo, d.allocator, &pool);
        r != VK_SUCCESS)
        return vk::vkError("vkCreateDescriptorPool (surface texture)", r);
    t.pool = vk::Unique<VkDescriptorPool>(d, pool);
    VkDescriptorSetAllocateInfo alloc{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
    alloc.descriptorPool = pool;
    alloc.descriptorSetCount = 1;
    alloc.pSetLayouts = &setLayout_;
    if (VkResult r = d.fn->vkAllocateDescriptorSets(d.device, &alloc, &t.set); r != VK_SUCCESS)
        return vk::vkError("vkAllocateDescriptorSets (surface texture)", r);
    const VkDescriptorImageInfo info{sampler_.get(), t.image.view(),
                                     VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
    VkWriteDescriptorSet write{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
    write.dstSet = t.set;
    write.dstBinding = 0;
    write.descriptorCount = 1;
    write.descriptorType = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
    write.pImageInfo = &info;
    d.fn->vkUpdateDescriptorSets(d.device, 1, &write, 0, nullptr);
    return t;
}

} // namespace hatch::detail
