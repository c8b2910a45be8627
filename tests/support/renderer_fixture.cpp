#include "renderer_fixture.hpp"

#include "hatch/bake/baker.hpp"
#include "hatch/bake/contact_sheet.hpp"

#include <cstdlib>
#include <filesystem>

namespace hatch::test {

void RendererFixture::SetUp() {
    VulkanTest::SetUp();
    auto& ctx = lavapipeContext();
    auto renderer = Renderer::create(ctx.handles());
    ASSERT_TRUE(renderer.ok()) << renderer.error().message;
    renderer_.emplace(std::move(*renderer));
    bake::TamSpec spec;
    spec.finestSize = 64;
    spec.levelCount = 3;
    spec.toneCount = 6;
    spec.candidates = spec.candidatesDark = 32;
    auto tam = bake::bakeCpu(spec, bake::builtinPenProfile());
    ASSERT_TRUE(tam.ok()) << tam.error().message;
    tam_ = std::move(*tam);
    auto tamId =
        renderer_->createTam({tam_.finestSize, tam_.toneCount, tam_.mipCount, tam_.texels});
    ASSERT_TRUE(tamId.ok()) << tamId.error().message;
    tamId_ = *tamId;
    auto offscreen = Offscreen::create(ctx.handles(), kSize, kSize);
    ASSERT_TRUE(offscreen.ok()) << offscreen.error().message;
    offscreen_.emplace(std::move(*offscreen));
}

std::vector<uint8_t> RendererFixture::render(const Material& material,
                                             std::span<const Light> lights,
                                             std::span<const DrawItem> items,
                                             const std::array<float, 3>& eye) {
    Material hatched = material;
    hatched.tam = tamId_;
    FrameParams frame;
    frame.camera = cameraAt(eye, 1.0f);
    frame.lights = lights;
    frame.materials = std::span(&hatched, 1);
    return renderFrame(frame, items);
}

std::vector<uint8_t> RendererFixture::renderFrame(FrameParams frame,
                                                  std::span<const DrawItem> items) {
    frame.frameIndex = nextFrame();
    auto pixels = offscreen_->render([&](VkCommandBuffer cmd) {
        auto r = renderer_->draw(cmd, offscreen_->target(), frame, items);
        EXPECT_TRUE(r.ok()) << r.error().message;
    });
    EXPECT_TRUE(pixels.ok()) << pixels.error().message;
    return pixels ? *pixels : std::vector<uint8_t>{};
}

std::vector<uint8_t> RendererFixture::renderMesh(MeshId mesh, const Material& material,
                                                 std::span<const Light> lights) {
    DrawItem item;
    item.mesh = mesh;
    return render(material, lights, std::span(&item, 1));
}

Light RendererFixture::frontLight(float intensity) {
    Light l;
    l.direction[0] = 0;
    l.direction[1] = 0;
    l.direction[2] = -1;
    l.intensity = intensity;
    return l;
}

void RendererFixture::saveForInspection(const std::string& name, const std::vector<uint8_t>& rgba) {
    if (!std::getenv("HATCH_TEST_IMAGES"))
        return;
    const std::filesystem::path dir = std::filesystem::path(HATCH_BINARY_DIR) / "test-images";
    std::filesystem::create_directories(dir);
    bake::Image8 image{kSize, kSize, 4, rgba};
    (void)bake::writePng(image, (dir / (name + ".png")).string());
}

} // namespace hatch::test
