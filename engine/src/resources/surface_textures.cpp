#include "resources/surface_textures.hpp"

#include "hatch/vk/transfer.hpp"
#include "resources/samplers.hpp"
#include "resources/texture_mips.hpp"

#include <array>
#include <string>

namespace hatch::detail {

namespace {

constexpr uint32_t kMaxTextureSize = 16384;

} // namespace

Result<SurfaceTextures> SurfaceTextures::create(const vk::MemoryContext& memory,
                                                VkDescriptorSetLayout setLayout,
                                                float maxAnisotropy, const SubmitOnce& submit) {
    SurfaceTextures t;
    t.memory_ = memory;
    t.setLayout_ = setLayout;
    auto sampler = createRepeatingSampler(memory.device, VK_SAMPLER_ADDRESS_MODE_REPEAT,
                                          maxAnisotropy, "surface texture");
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
    return textures_.insert(std::move(*made));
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

    const VkDescriptorImageInfo info{sampler_.get(), image->view(),
                                     VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
    auto set = createImageSet(d, setLayout_, std::span(&info, 1), "surface texture");
    if (!set)
        return set.error();
    Texture t;
    t.image = std::move(*image);
    t.set = std::move(*set);
    return t;
}

} // namespace hatch::detail
