// A TAM handed over on the GPU (Renderer::createTam / updateTam from an R8 image, as a GPU bake
// leaves it): compute passes in the caller's command buffer build the renderer's images, and
// the frames equal, pixel for pixel, those of the same TAM uploaded from the CPU, with and
// without the box-filtered mips, under validation.
#include "hatch/bake/bake_job.hpp"
#include "hatch/bake/baker.hpp"
#include "hatch/bake/gpu_baker.hpp"
#include "hatch/vk/buffer.hpp"
#include "hatch/vk/image.hpp"
#include "hatch/vk/one_shot.hpp"
#include "hatch/vk/transfer.hpp"
#include "renderer_fixture.hpp"

#include <memory>
#include <vector>

namespace {

using namespace hatch;
using test::RendererFixture;

class TamFromImageTest : public RendererFixture {
protected:
    /// The fixture's TAM as an R8 2D-array image on the device, in SHADER_READ_ONLY_OPTIMAL.
    void uploadSourceImage() {
        const DeviceHandles& h = context().handles();
        auto fn = vk::loadDispatch(h);
        ASSERT_TRUE(fn.ok()) << fn.error().message;
        fn_ = std::make_unique<vk::Dispatch>(*fn);
        memory_.device = {h.device, fn_.get(), nullptr};
        fn_->vkGetPhysicalDeviceMemoryProperties(h.physicalDevice, &memory_.memory);
        vk::ImageDesc desc;
        desc.format = VK_FORMAT_R8_UNORM;
        desc.width = desc.height = tam_.finestSize;
        desc.mipLevels = tam_.mipCount;
        desc.layers = tam_.toneCount;
        auto image = vk::Image::create(memory_, desc);
        ASSERT_TRUE(image.ok()) << image.error().message;
        source_ = std::move(*image);
        auto stage = vk::makeStagingBuffer(memory_, tam_.texels);
        ASSERT_TRUE(stage.ok()) << stage.error().message;
        auto oneShot = vk::OneShot::create(memory_.device, h.queue, h.queueFamily);
        ASSERT_TRUE(oneShot.ok());
        auto cmd = oneShot->begin();
        ASSERT_TRUE(cmd.ok());
        vk::recordImageUpload(*fn_, *cmd, stage->get(), source_, vk::packedRegions(desc, 1),
                              VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                              VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                              VK_ACCESS_2_SHADER_SAMPLED_READ_BIT);
        ASSERT_TRUE(oneShot->submitAndWait().ok());
    }

    TamImageSource source() const {
        TamImageSource s;
        s.view = source_.view();
        s.size = tam_.finestSize;
        s.layers = tam_.toneCount;
        s.mipLevels = tam_.mipCount;
        s.stage = VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT;
        s.access = VK_ACCESS_2_NONE; // the upload's barrier already made it visible
        return s;
    }

    /// A frame of a sphere hatched with `tam` (material 0), recorded after `before`.
    std::vector<uint8_t> frameWith(TamId tam, const Material& base,
                                   const std::function<void(VkCommandBuffer)>& before) {
        Material m = base;
        m.tam = tam;
        FrameParams frame;
        frame.camera = cameraAt({0, 0, 3}, 1.0f);
        const Light light = frontLight(0.6f);
        frame.lights = std::span(&light, 1);
        frame.materials = std::span(&m, 1);
        frame.frameIndex = nextFrame();
        DrawItem item;
        item.mesh = sphere_;
        Result<void> drawn;
        auto pixels = offscreen_->render([&](VkCommandBuffer cmd) {
            before(cmd);
            drawn = renderer_->draw(cmd, offscreen_->target(), frame, std::span(&item, 1));
        });
        EXPECT_TRUE(drawn.ok()) << drawn.error().message;
        EXPECT_TRUE(pixels.ok());
        return pixels ? *pixels : std::vector<uint8_t>{};
    }

    std::unique_ptr<vk::Dispatch> fn_;
    vk::MemoryContext memory_;
    vk::Image source_;
    MeshId sphere_ = 0;
};

TEST_F(TamFromImageTest, EqualsTheCpuUploadPixelForPixel) {
    auto sphere = renderer_->uploadMesh(makeSphere(32, 16));
    ASSERT_TRUE(sphere.ok());
    sphere_ = *sphere;
    uploadSourceImage();
    ASSERT_FALSE(HasFatalFailure());
    // The reference: the same texels uploaded from the CPU. `replaced` starts as another TAM
    // and gets the image's contents by updateTam(cmd, …).
    auto cpu = renderer_->createTam(bake::toTamTexture(tam_));
    ASSERT_TRUE(cpu.ok());
    bake::TamSpec spec = test::smallSpec(bake::HatchStyle::Parallel);
    spec.candidates = spec.candidatesDark = 8;
    auto other = bake::bakeCpu(spec, bake::builtinPenProfile());
    ASSERT_TRUE(other.ok());
    std::vector<uint8_t> withoutBox;
    for (uint32_t boxCell : {0u, tam_.finestSize / 2}) { // without and with the box mips
        Material m = material();
        m.boxFilterCellSize = boxCell;
        m.tiling = 12; // small cells on screen: the box-filtered mips show
        const auto fromCpu = frameWith(*cpu, m, [](VkCommandBuffer) {});
        if (boxCell == 0)
            withoutBox = fromCpu;
        else // the box-filtered mips do show, so the packed box images are compared too
            EXPECT_NE(fromCpu, withoutBox);
        auto replaced = renderer_->createTam(bake::toTamTexture(*other));
        ASSERT_TRUE(replaced.ok());
        EXPECT_NE(frameWith(*replaced, m, [](VkCommandBuffer) {}), fromCpu);
        // Packed in the command buffer of the frame that draws with it, and drawn again later.
        TamId fromImage = ~0u;
        const auto sameFrame = frameWith(*cpu, m, [&](VkCommandBuffer cmd) {
            auto created = renderer_->createTam(cmd, source());
            ASSERT_TRUE(created.ok()) << created.error().message;
            fromImage = *created;
            ASSERT_TRUE(renderer_->updateTam(cmd, *replaced, source()).ok());
        });
        ASSERT_NE(fromImage, ~0u);
        EXPECT_EQ(sameFrame, fromCpu);
        EXPECT_EQ(frameWith(fromImage, m, [](VkCommandBuffer) {}), fromCpu) << "box " << boxCell;
        EXPECT_EQ(frameWith(*replaced, m, [](VkCommandBuffer) {}), fromCpu) << "box " << boxCell;
    }
}

// A GPU bake's image straight into a TAM handle: the bake job keeps its TAM on the device, and
// the renderer packs it in the frame's command buffer; the frame equals one drawn with the same
// bake uploaded from the CPU.
TEST_F(TamFromImageTest, BakeJobImageGoesStraightIntoATamHandle) {
    auto sphere = renderer_->uploadMesh(makeSphere(32, 16));
    ASSERT_TRUE(sphere.ok());
    sphere_ = *sphere;
    auto baker = bake::GpuBaker::create(context().handles());
    ASSERT_TRUE(baker.ok()) << baker.error().message;
    bake::TamSpec spec = test::smallSpec(bake::HatchStyle::Cross45);
    spec.candidates = spec.candidatesDark = 16;
    bake::GpuBakeOptions options;
    options.keepImage = true;
    auto job = baker->begin(spec, bake::builtinPenProfile(), options);
    ASSERT_TRUE(job.ok()) << job.error().message;
    auto tam = job->finish(); // own submissions, to the end
    ASSERT_TRUE(tam.ok()) << tam.error().message;
    auto image = job->takeImage();
    ASSERT_TRUE(image.ok()) << image.error().message;
    TamImageSource source;
    source.view = image->view();
    source.size = image->size();
    source.layers = image->layerCount();
    source.mipLevels = image->mipCount();
    source.layout = image->state().layout;
    source.stage = image->state().stage;
    source.access = image->state().access;

    auto fromCpu = renderer_->createTam(bake::toTamTexture(*tam));
    ASSERT_TRUE(fromCpu.ok());
    const Material m = material();
    const auto expected = frameWith(*fromCpu, m, [](VkCommandBuffer) {});
    TamId fromGpu = ~0u;
    frameWith(*fromCpu, m, [&](VkCommandBuffer cmd) {
        auto created = renderer_->createTam(cmd, source);
        ASSERT_TRUE(created.ok()) << created.error().message;
        fromGpu = *created;
    });
    ASSERT_NE(fromGpu, ~0u);
    EXPECT_EQ(frameWith(fromGpu, m, [](VkCommandBuffer) {}), expected);
}

TEST_F(TamFromImageTest, BadSourcesAreErrors) {
    auto pixels = offscreen_->render([&](VkCommandBuffer cmd) {
        TamImageSource none;
        EXPECT_EQ(renderer_->createTam(cmd, none).error().code, ErrorCode::InvalidArgument);
        TamImageSource wrongChain;
        wrongChain.view = reinterpret_cast<VkImageView>(uintptr_t(1)); // never used
        wrongChain.size = 64;
        wrongChain.layers = 4;
        wrongChain.mipLevels = 3;
        EXPECT_FALSE(renderer_->createTam(cmd, wrongChain).ok());
        EXPECT_EQ(renderer_->updateTam(cmd, 999, none).error().code, ErrorCode::NotFound);
    });
    EXPECT_TRUE(pixels.ok());
}

} // namespace
