#include "resources/tam_images.hpp"

#include "hatch/vk/transfer.hpp"
#include "resources/tam_layers.hpp"

#include <array>
#include <string>

namespace hatch::detail {

Result<TamImages> uploadTam(const vk::MemoryContext& memory, const TamTexture& tam,
                            VkDescriptorSetLayout setLayout, VkSampler sampler,
                            const SubmitOnce& submit) {
    uint32_t fullChain = 1;
    for (uint32_t s = tam.size; s > 1; s >>= 1)
        ++fullChain;
    if (tam.size == 0 || (tam.size & (tam.size - 1)) != 0 || tam.size > 4096 || tam.layers == 0 ||
        tam.layers > 256 || tam.mipLevels != fullChain)
        return makeError("TAM texture must be a power-of-two square up to 4096 with 1..256 "
                         "layers and a full mip chain");
    vk::ImageDesc desc;
    desc.format = VK_FORMAT_R8_UNORM;
    desc.width = desc.height = tam.size;
    desc.mipLevels = tam.mipLevels;
    desc.layers = tam.layers;
    if (tam.texels.size() != vk::packedSize(desc, 1))
        return makeError("TAM texture holds " + std::to_string(tam.texels.size()) + " bytes; a " +
                         std::to_string(tam.size) + "² TAM of " + std::to_string(tam.layers) +
                         " layers needs " + std::to_string(vk::packedSize(desc, 1)));
    const std::vector<uint8_t> pairs = tonePairs(tam.texels, tam.size, tam.layers, tam.mipLevels);
    const std::vector<uint8_t> boxPairs =
        tonePairs(boxFilteredMips(tam), tam.size, tam.layers, tam.mipLevels);
    desc.format = VK_FORMAT_R8G8B8A8_UNORM;
    auto image = vk::Image::create(memory, desc);
    if (!image)
        return image.error();
    auto boxImage = vk::Image::create(memory, desc);
    if (!boxImage)
        return boxImage.error();
    auto stage = vk::makeStagingBuffer(memory, pairs);
    if (!stage)
        return stage.error();
    auto boxStage = vk::makeStagingBuffer(memory, boxPairs);
    if (!boxStage)
        return boxStage.error();
    const auto regions = vk::packedRegions(desc, 4);
    const vk::Dispatch& fn = *memory.device.fn;
    auto uploaded = submit([&](VkCommandBuffer cmd) {
        for (auto [img, buf] : {std::pair{&*image, &*stage}, std::pair{&*boxImage, &*boxStage}})
            vk::recordImageUpload(fn, cmd, buf->get(), *img, regions, VK_IMAGE_LAYOUT_UNDEFINED,
                                  VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                                  VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
                                  VK_ACCESS_2_SHADER_SAMPLED_READ_BIT);
    });
    if (!uploaded)
        return uploaded.error();
    return assembleTam(memory.device, std::move(*image), std::move(*boxImage), setLayout, sampler,
                       {tam.size, tam.layers, tam.mipLevels});
}

Result<TamImages> assembleTam(const vk::DeviceRef& device, vk::Image pairs, vk::Image boxPairs,
                              VkDescriptorSetLayout setLayout, VkSampler sampler,
                              const TamShape& shape) {
    const std::array<VkDescriptorImageInfo, 2> images{{
        {sampler, pairs.view(), VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL},
        {sampler, boxPairs.view(), VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL},
    }};
    auto set = createImageSet(device, setLayout, images, "TAM");
    if (!set)
        return set.error();
    TamImages t;
    t.pairs = std::move(pairs);
    t.boxPairs = std::move(boxPairs);
    t.set = std::move(*set);
    t.shape = shape;
    return t;
}

} // namespace hatch::detail
