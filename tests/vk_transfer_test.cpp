// The Vulkan core's image transfers: a TAM-shaped R8 2D array with a full mip chain goes up
// through a staging buffer and comes back unchanged, under validation and synchronization
// validation.
#include "hatch/vk/dispatch.hpp"
#include "hatch/vk/one_shot.hpp"
#include "hatch/vk/transfer.hpp"
#include "vulkan_fixture.hpp"

#include <cstring>
#include <numeric>

namespace {

using namespace hatch;

class VkTransfer : public test::VulkanTest {};

void roundTrip(HeadlessContext& context) {
    const DeviceHandles& h = context.handles();
    auto fn = vk::loadDispatch(h);
    ASSERT_TRUE(fn.ok()) << fn.error().message;
    const vk::DeviceRef device{h.device, &*fn, nullptr};
    vk::MemoryContext memory{device, {}};
    fn->vkGetPhysicalDeviceMemoryProperties(h.physicalDevice, &memory.memory);

    vk::ImageDesc desc;
    desc.width = desc.height = 32;
    desc.mipLevels = 6; // 32 … 1
    desc.layers = 3;
    desc.usage = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT |
                 VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
    auto image = vk::Image::create(memory, desc);
    ASSERT_TRUE(image.ok()) << image.error().message;

    std::vector<uint8_t> texels(vk::packedSize(desc, 1));
    for (size_t i = 0; i < texels.size(); ++i)
        texels[i] = static_cast<uint8_t>((i * 37 + i / 7) & 0xff);
    EXPECT_EQ(texels.size(), size_t(3 * (1024 + 256 + 64 + 16 + 4 + 1)));
    auto staging = vk::makeStagingBuffer(memory, texels);
    ASSERT_TRUE(staging.ok()) << staging.error().message;
    auto readback = vk::Buffer::create(memory, texels.size(), VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                                       vk::MemoryUse::Readback);
    ASSERT_TRUE(readback.ok()) << readback.error().message;
    std::memset(readback->mapped(), 0, texels.size());

    const auto regions = vk::packedRegions(desc, 1);
    ASSERT_EQ(regions.size(), 6u);
    auto oneShot = vk::OneShot::create(device, h.queue, h.queueFamily);
    ASSERT_TRUE(oneShot.ok()) << oneShot.error().message;
    auto cmd = oneShot->begin();
    ASSERT_TRUE(cmd.ok());
    vk::recordImageUpload(*fn, *cmd, staging->get(), *image, regions, VK_IMAGE_LAYOUT_UNDEFINED,
                          VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                          VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, VK_ACCESS_2_SHADER_READ_BIT);
    vk::recordImageReadback(*fn, *cmd, *image, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                            VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, VK_ACCESS_2_SHADER_READ_BIT,
                            readback->get(), regions);
    ASSERT_TRUE(oneShot->submitAndWait().ok());
    readback->invalidate();
    const auto* back = static_cast<const uint8_t*>(readback->mapped());
    EXPECT_TRUE(std::equal(texels.begin(), texels.end(), back)) << "image round trip differs";
}

TEST_F(VkTransfer, MipmappedArrayRoundTrip) {
    roundTrip(test::lavapipeContext());
}

TEST_F(VkTransfer, RoundTripIsSynchronizationClean) {
    roundTrip(test::syncValidationContext());
}

} // namespace
