// Issue 8's renderer API under validation on lavapipe: several materials and TAMs in one draw,
// resource lifetimes while frames are in flight (retire, drain, NotFound), frame indices and
// views, and the host's render state (its own pass, split-screen views, reverse-Z).
#include "hatch/bake/baker.hpp"
#include "hatch/mesh.hpp"
#include "image_compare.hpp"
#include "renderer_fixture.hpp"

#include <array>
#include <cmath>
#include <cstring>
#include <vector>

namespace {

using namespace hatch;
using test::RendererFixture;

/// A column-major translation by (x, y, z) times a uniform scale.
void placeAt(DrawItem& item, float x, float y, float z, float scale) {
    std::fill(std::begin(item.model), std::end(item.model), 0.0f);
    item.model[0] = item.model[5] = item.model[10] = scale;
    item.model[12] = x, item.model[13] = y, item.model[14] = z;
    item.model[15] = 1;
}

size_t differingPixels(const std::vector<uint8_t>& a, const std::vector<uint8_t>& b,
                       int tolerance = 0) {
    size_t n = 0;
    for (size_t i = 0; i < a.size(); i += 4)
        for (size_t c = 0; c < 3; ++c)
            if (std::abs(int(a[i + c]) - int(b[i + c])) > tolerance) {
                ++n;
                break;
            }
    return n;
}

class RendererFramesTest : public RendererFixture {
protected:
    void SetUp() override {
        RendererFixture::SetUp();
        if (HasFatalFailure())
            return;
        auto sphere = renderer_->uploadMesh(makeSphere(32, 16));
        ASSERT_TRUE(sphere.ok()) << sphere.error().message;
        sphere_ = *sphere;
        // A second TAM, unlike the fixture's: parallel strokes at 30°.
        bake::TamSpec spec = test::smallSpec(bake::HatchStyle::Parallel);
        spec.baseAngle = 30;
        spec.candidates = spec.candidatesDark = 16;
        auto other = bake::bakeCpu(spec, bake::builtinPenProfile());
        ASSERT_TRUE(other.ok()) << other.error().message;
        otherTam_ = std::move(*other);
        auto id = renderer_->createTam(bake::toTamTexture(otherTam_));
        ASSERT_TRUE(id.ok()) << id.error().message;
        otherTamId_ = *id;
        light_ = frontLight(0.55f);
    }

    FrameParams frameWith(std::span<const Material> materials) const {
        FrameParams frame;
        frame.camera = cameraAt({0, 0, 3}, 1.0f);
        frame.lights = std::span(&light_, 1);
        frame.materials = materials;
        return frame;
    }

    /// Records `record` into one offscreen frame and returns the pixels.
    std::vector<uint8_t> offscreenFrame(const std::function<void(VkCommandBuffer)>& record) {
        auto pixels = offscreen_->render(record);
        EXPECT_TRUE(pixels.ok()) << pixels.error().message;
        return pixels ? *pixels : std::vector<uint8_t>{};
    }

    /// A device-level Vulkan command the renderer's caller would call itself.
    template <class Fn> Fn deviceFunction(const char* name) {
        const DeviceHandles& h = test::lavapipeContext().handles();
        auto getDevice = reinterpret_cast<PFN_vkGetDeviceProcAddr>(
            h.getInstanceProcAddr(h.instance, "vkGetDeviceProcAddr"));
        return reinterpret_cast<Fn>(getDevice(h.device, name));
    }

    MeshId sphere_ = 0;
    bake::Tam otherTam_;
    TamId otherTamId_ = 0;
    Light light_;
};

// Two items, each with its own material and TAM, in one draw(): exactly the pixels of each
// drawn alone with its material, in either item order.
TEST_F(RendererFramesTest, TwoMaterialsAndTamsInOneDrawEqualEachDrawnAlone) {
    std::array<Material, 2> materials;
    materials[0] = material();
    materials[0].tiling = 3;
    materials[0].hatchForeground[0] = 0.7f; // red ink
    materials[1].tam = otherTamId_;
    materials[1].tone = ToneEvaluation::Filtered;
    materials[1].tiling = 2;
    materials[1].showObjectColor = true;
    materials[1].outlineWidth = 1.5f;
    std::array<DrawItem, 2> items;
    items[0].mesh = items[1].mesh = sphere_;
    placeAt(items[0], -0.55f, 0, 0, 0.45f); // left half of the image
    placeAt(items[1], 0.55f, 0, 0, 0.45f);  // right half
    items[1].material = 1;
    items[1].objectColor[0] = 0.5f, items[1].objectColor[1] = 0.8f;

    const auto together = renderFrame(frameWith(materials), items);
    std::array<DrawItem, 2> reversed = {items[1], items[0]};
    const auto reversedOrder = renderFrame(frameWith(materials), reversed);
    DrawItem left = items[0], right = items[1];
    right.material = 0;
    const auto leftAlone = renderFrame(frameWith(std::span(&materials[0], 1)), {&left, 1});
    const auto rightAlone = renderFrame(frameWith(std::span(&materials[1], 1)), {&right, 1});
    saveForInspection("two_materials", together);
    ASSERT_EQ(together.size(), size_t(kSize) * kSize * 4);

    size_t leftDrawn = 0, rightDrawn = 0;
    for (uint32_t y = 0; y < kSize; ++y)
        for (uint32_t x = 0; x < kSize; ++x) {
            const size_t i = (size_t(y) * kSize + x) * 4;
            const bool isLeft = x < kSize / 2;
            const auto& alone = isLeft ? leftAlone : rightAlone;
            const auto& other = isLeft ? rightAlone : leftAlone;
            ASSERT_TRUE(std::equal(&together[i], &together[i] + 4, &alone[i])) << x << ", " << y;
            ASSERT_EQ(other[i], 255) << "the items' regions must be disjoint: " << x << ", " << y;
            (isLeft ? leftDrawn : rightDrawn) += alone[i] < 250 || alone[i + 1] < 250;
        }
    EXPECT_EQ(reversedOrder, together);
    EXPECT_GT(leftDrawn, size_t(kSize) * kSize / 20);
    EXPECT_GT(rightDrawn, size_t(kSize) * kSize / 20);
    // Each item really uses its own TAM: with the TAMs swapped the image changes.
    std::array<Material, 2> swapped = materials;
    std::swap(swapped[0].tam, swapped[1].tam);
    EXPECT_GT(differingPixels(renderFrame(frameWith(swapped), items), together),
              size_t(kSize) * kSize / 20);
}

// updateTam while a frame that samples the TAM is recorded but not yet submitted: the frame
// still shows the old TAM (its images are retired, not freed: validation would report a
// destroyed image in the submitted command buffer), later frames show the new one, and the
// retired images are freed at the first draw of frame (last frame + framesInFlight).
TEST_F(RendererFramesTest, UpdateTamKeepsRecordedFramesOnTheOldTam) {
    Material m = material();
    m.tiling = 3;
    DrawItem item;
    item.mesh = sphere_;
    // References: the old and the new contents drawn by TAMs of their own.
    auto newId = renderer_->createTam(bake::toTamTexture(otherTam_));
    ASSERT_TRUE(newId.ok());
    Material withNew = m;
    withNew.tam = *newId;
    const auto oldImage = renderFrame(frameWith(std::span(&m, 1)), {&item, 1});
    const auto newImage = renderFrame(frameWith(std::span(&withNew, 1)), {&item, 1});
    ASSERT_GT(differingPixels(oldImage, newImage), size_t(kSize) * kSize / 20);

    for (uint32_t framesInFlight : {2u, 3u}) {
        RendererDesc desc;
        desc.framesInFlight = framesInFlight;
        auto created = Renderer::create(test::lavapipeContext().handles(), desc);
        ASSERT_TRUE(created.ok()) << created.error().message;
        Renderer& r = *created;
        auto tam = r.createTam(bake::toTamTexture(tam_));
        auto mesh = r.uploadMesh(makeSphere(32, 16));
        ASSERT_TRUE(tam.ok() && mesh.ok());
        Material mine = m;
        mine.tam = *tam;
        DrawItem mineItem;
        mineItem.mesh = *mesh;
        auto drawFrame = [&](uint64_t frameIndex, const std::function<void()>& afterRecording) {
            FrameParams frame = frameWith(std::span(&mine, 1));
            frame.frameIndex = frameIndex;
            return offscreenFrame([&](VkCommandBuffer cmd) {
                auto drawn = r.draw(cmd, offscreen_->target(), frame, {&mineItem, 1});
                EXPECT_TRUE(drawn.ok()) << drawn.error().message;
                if (afterRecording)
                    afterRecording();
            });
        };
        const uint64_t first = 10;
        const auto recordedBefore = drawFrame(first, [&] {
            auto updated = r.updateTam(*tam, bake::toTamTexture(otherTam_));
            EXPECT_TRUE(updated.ok()) << updated.error().message;
            EXPECT_EQ(r.stats().retiredPending, 1u);
        });
        EXPECT_EQ(recordedBefore, oldImage) << "the recorded frame must keep the old TAM";
        for (uint64_t f = first + 1; f < first + framesInFlight; ++f) {
            EXPECT_EQ(drawFrame(f, {}), newImage) << "frame " << f;
            EXPECT_EQ(r.stats().retiredPending, 1u)
                << "frame " << f << " may still run beside frame " << first;
        }
        EXPECT_EQ(drawFrame(first + framesInFlight, {}), newImage);
        EXPECT_EQ(r.stats().retiredPending, 0u)
            << "freed at frame " << first + framesInFlight << " with " << framesInFlight
            << " frames in flight";
        EXPECT_EQ(r.stats().tams, 1u);
    }
}

// destroyMesh / destroyTexture / destroyTam right after a frame using them was recorded: the
// frame draws as if nothing happened, the ids are NotFound from then on (never a crash), and
// the resources are freed framesInFlight frames later or at releaseRetired().
TEST_F(RendererFramesTest, DestroyWhileInFlightThenNotFound) {
    const std::vector<uint8_t> rgba(8 * 8 * 4, 180);
    auto texture = renderer_->uploadTexture({8, 8, rgba, true});
    auto mesh = renderer_->uploadMesh(makeTorus(24, 12));
    auto tam = renderer_->createTam(bake::toTamTexture(otherTam_));
    ASSERT_TRUE(texture.ok() && mesh.ok() && tam.ok());
    Material m = material();
    m.tam = *tam;
    DrawItem item;
    item.mesh = *mesh;
    item.texture = *texture;
    const RendererStats before = renderer_->stats();
    const auto reference = renderFrame(frameWith(std::span(&m, 1)), {&item, 1});

    FrameParams frame = frameWith(std::span(&m, 1));
    frame.frameIndex = nextFrame();
    const uint64_t recorded = frame.frameIndex;
    const auto drawn = offscreenFrame([&](VkCommandBuffer cmd) {
        ASSERT_TRUE(renderer_->draw(cmd, offscreen_->target(), frame, {&item, 1}).ok());
        EXPECT_TRUE(renderer_->destroyMesh(*mesh).ok());
        EXPECT_TRUE(renderer_->destroyTexture(*texture).ok());
        EXPECT_TRUE(renderer_->destroyTam(*tam).ok());
    });
    EXPECT_EQ(drawn, reference);
    const RendererStats after = renderer_->stats();
    EXPECT_EQ(after.retiredPending, 3u);
    EXPECT_EQ(after.meshes, before.meshes - 1);
    EXPECT_EQ(after.textures, before.textures - 1);
    EXPECT_EQ(after.tams, before.tams - 1);

    // Every use of a destroyed id is NotFound.
    auto expectNotFound = [](const Result<void>& r, const char* what) {
        ASSERT_FALSE(r.ok()) << what;
        EXPECT_EQ(r.error().code, ErrorCode::NotFound) << what << ": " << r.error().message;
    };
    expectNotFound(renderer_->destroyMesh(*mesh), "destroyMesh twice");
    expectNotFound(renderer_->destroyTexture(*texture), "destroyTexture twice");
    expectNotFound(renderer_->destroyTam(*tam), "destroyTam twice");
    expectNotFound(renderer_->updateTam(*tam, bake::toTamTexture(otherTam_)), "updateTam");
    expectNotFound(renderer_->destroyMesh(12345), "unknown mesh");
    expectNotFound(renderer_->destroyTexture(12345), "unknown texture");
    expectNotFound(renderer_->destroyTam(12345), "unknown TAM");
    expectNotFound(renderer_->prepare(std::span(&m, 1), {}), "prepare with a destroyed TAM");
    auto drawResult = [&](const Material& material, const DrawItem& what) {
        FrameParams f = frameWith(std::span(&material, 1));
        f.frameIndex = nextFrame();
        Result<void> result;
        offscreenFrame([&](VkCommandBuffer cmd) {
            result = renderer_->draw(cmd, offscreen_->target(), f, {&what, 1});
        });
        return result;
    };
    const Material good = material();
    DrawItem goodItem;
    goodItem.mesh = sphere_;
    EXPECT_TRUE(drawResult(good, goodItem).ok()) << "the control draws";
    ASSERT_EQ(frameIndex_, recorded + 2) << "the control drew frame recorded + 1";
    EXPECT_EQ(renderer_->stats().retiredPending, 3u) << "frame recorded + 1 may run beside it";
    DrawItem noMesh = goodItem;
    noMesh.mesh = *mesh;
    expectNotFound(drawResult(good, noMesh), "draw a destroyed mesh");
    DrawItem noTexture = goodItem;
    noTexture.texture = *texture;
    expectNotFound(drawResult(good, noTexture), "draw a destroyed texture");
    expectNotFound(drawResult(m, goodItem), "draw with a destroyed TAM");
    // Ids are never reused.
    auto again = renderer_->createTam(bake::toTamTexture(otherTam_));
    ASSERT_TRUE(again.ok());
    EXPECT_NE(*again, *tam);
    // Refused draws record nothing and free nothing; the first draw of a frame from
    // recorded + framesInFlight (2) on frees what was retired.
    EXPECT_EQ(renderer_->stats().retiredPending, 3u);
    EXPECT_TRUE(drawResult(good, goodItem).ok());
    EXPECT_EQ(renderer_->stats().retiredPending, 0u);
    // releaseRetired() frees at once (after the host waited for the device).
    ASSERT_TRUE(renderer_->destroyTam(*again).ok());
    EXPECT_EQ(renderer_->stats().retiredPending, 1u);
    renderer_->releaseRetired();
    EXPECT_EQ(renderer_->stats().retiredPending, 0u);
}

TEST_F(RendererFramesTest, FrameIndexGoingBackAndTooManyViewsAreErrors) {
    const Material m = material();
    DrawItem item;
    item.mesh = sphere_;
    auto drawAt = [&](uint64_t frameIndex) {
        FrameParams frame = frameWith(std::span(&m, 1));
        frame.frameIndex = frameIndex;
        RenderTarget target = offscreen_->target();
        Result<void> result;
        offscreenFrame([&](VkCommandBuffer cmd) {
            result = renderer_->draw(cmd, target, frame, {&item, 1});
        });
        return result;
    };
    ASSERT_TRUE(drawAt(7).ok());
    const auto back = drawAt(6);
    ASSERT_FALSE(back.ok()) << "frame 6 after frame 7";
    EXPECT_NE(back.error().message.find("goes back"), std::string::npos) << back.error().message;
    EXPECT_TRUE(drawAt(8).ok()) << "the renderer goes on after the refused draw";

    // Four views of frame 9 (RendererDesc::maxViewsPerFrame = 4), then a fifth is refused.
    Result<void> results[5];
    offscreenFrame([&](VkCommandBuffer cmd) {
        FrameParams frame = frameWith(std::span(&m, 1));
        frame.frameIndex = 9;
        RenderTarget target = offscreen_->target();
        for (Result<void>& r : results) {
            r = renderer_->draw(cmd, target, frame, {&item, 1});
            target.clear = target.clearDepth = false;
        }
    });
    for (int i = 0; i < 4; ++i)
        EXPECT_TRUE(results[i].ok()) << "view " << i << ": " << results[i].error().message;
    ASSERT_FALSE(results[4].ok()) << "a fifth view";
    EXPECT_EQ(results[4].error().code, ErrorCode::InvalidState);
    EXPECT_NE(results[4].error().message.find("maxViewsPerFrame"), std::string::npos);
    EXPECT_TRUE(drawAt(10).ok()) << "the next frame has its views again";
}

/// A projection with depth reversed (near 1, far 0): reverse-Z.
void reverseDepth(Camera& camera, float nearZ, float farZ) {
    camera.projection[10] = nearZ / (farZ - nearZ);
    camera.projection[14] = nearZ * farZ / (farZ - nearZ);
}

// Reverse-Z: a reversed projection, depth cleared to 0 and compared GREATER draws the image
// of the ordinary depth range, on a torus that hides parts of itself, with and without the
// depth prepass and the outline pass; the reversed projection with LESS does not.
TEST_F(RendererFramesTest, ReverseZDrawsTheNormalImage) {
    auto torus = renderer_->uploadMesh(makeTorus(48, 24));
    ASSERT_TRUE(torus.ok());
    DrawItem item;
    item.mesh = *torus;
    Material m = material();
    m.tiling = 3;
    m.outlineWidth = 1.5f;
    const test::Tolerance tolerance{8, 0.005};
    for (bool prepass : {false, true}) {
        FrameParams frame = frameWith(std::span(&m, 1));
        frame.camera = cameraAt({0, 1.2f, 1.6f}, 1.0f);
        frame.depthPrepass = prepass;
        auto drawWith = [&](const FrameParams& f, const RenderTarget& target) {
            FrameParams next = f;
            next.frameIndex = nextFrame();
            return offscreenFrame([&](VkCommandBuffer cmd) {
                auto r = renderer_->draw(cmd, target, next, {&item, 1});
                EXPECT_TRUE(r.ok()) << r.error().message;
            });
        };
        const auto normal = drawWith(frame, offscreen_->target());
        FrameParams reversed = frame;
        reverseDepth(reversed.camera, 0.1f, 50.0f);
        RenderTarget target = offscreen_->target();
        target.clearDepthValue = 0;
        target.depthCompare = VK_COMPARE_OP_GREATER;
        const auto reverseZ = drawWith(reversed, target);
        saveForInspection(std::string("reverse_z_") + (prepass ? "prepass" : "direct"), reverseZ);
        const test::RgbaImage a{kSize, kSize, normal}, b{kSize, kSize, reverseZ};
        const auto same = test::compareImages(a, b, tolerance);
        EXPECT_TRUE(same.passed) << "prepass " << prepass << ": " << same.describe();
        // The test can fail: reversed depth tested LESS against a clear of 0 draws nothing.
        RenderTarget wrong = target;
        wrong.depthCompare = VK_COMPARE_OP_LESS;
        const test::RgbaImage c{kSize, kSize, drawWith(reversed, wrong)};
        EXPECT_FALSE(test::compareImages(a, c, tolerance).passed);
    }
}

// recordInPass() into a pass the host began on its own attachments draws exactly what draw()
// draws in its own pass.
TEST_F(RendererFramesTest, RecordInPassIntoAHostPassEqualsDraw) {
    Material m = material();
    m.tiling = 3;
    m.outlineWidth = 2;
    DrawItem item;
    item.mesh = sphere_;
    const auto drawn = renderFrame(frameWith(std::span(&m, 1)), {&item, 1});
    auto beginRendering = deviceFunction<PFN_vkCmdBeginRendering>("vkCmdBeginRendering");
    auto endRendering = deviceFunction<PFN_vkCmdEndRendering>("vkCmdEndRendering");
    ASSERT_TRUE(beginRendering && endRendering);
    FrameParams frame = frameWith(std::span(&m, 1));
    frame.frameIndex = nextFrame();
    const auto hosted = offscreenFrame([&](VkCommandBuffer cmd) {
        const RenderTarget t = offscreen_->target();
        VkRenderingAttachmentInfo color{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
        color.imageView = t.color;
        color.imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
        color.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
        color.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
        color.clearValue.color = {{1, 1, 1, 1}};
        VkRenderingAttachmentInfo depth{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
        depth.imageView = t.depth;
        depth.imageLayout = VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL;
        depth.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
        depth.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
        depth.clearValue.depthStencil = {1, 0};
        VkRenderingInfo rendering{VK_STRUCTURE_TYPE_RENDERING_INFO};
        rendering.renderArea = {{0, 0}, t.extent};
        rendering.layerCount = 1;
        rendering.colorAttachmentCount = 1;
        rendering.pColorAttachments = &color;
        rendering.pDepthAttachment = &depth;
        beginRendering(cmd, &rendering);
        PassState pass;
        pass.extent = t.extent;
        auto r = renderer_->recordInPass(cmd, pass, frame, {&item, 1});
        EXPECT_TRUE(r.ok()) << r.error().message;
        endRendering(cmd);
    });
    EXPECT_EQ(hosted, drawn);
    EXPECT_GT(differingPixels(hosted, std::vector<uint8_t>(hosted.size(), 255)),
              size_t(kSize) * kSize / 10);
}

// Two views of one frame (split screen): the same frameIndex, each with its own camera and
// viewport, as two self-begun passes or as two recordInPass() calls in one host pass; each
// half shows its own camera, as it does when drawn as a frame of its own.
TEST_F(RendererFramesTest, TwoViewsInOneFrameEachShowTheirCamera) {
    Material m = material();
    m.tiling = 3;
    auto torus = renderer_->uploadMesh(makeTorus(48, 24));
    ASSERT_TRUE(torus.ok());
    DrawItem item;
    item.mesh = *torus;
    const float half = float(kSize / 2);
    const VkViewport left{0, 0, half, float(kSize), 0, 1}, right{half, 0, half, float(kSize), 0, 1};
    const Camera front = cameraAt({0, 0.4f, 2.6f}, 0.5f), top = cameraAt({0.01f, 2.6f, 0.4f}, 0.5f);
    // Each half as a frame of its own (the other half cleared white).
    auto single = [&](const Camera& camera, const VkViewport& viewport) {
        FrameParams frame = frameWith(std::span(&m, 1));
        frame.camera = camera;
        frame.frameIndex = nextFrame();
        RenderTarget target = offscreen_->target();
        target.viewport = viewport;
        return offscreenFrame([&](VkCommandBuffer cmd) {
            ASSERT_TRUE(renderer_->draw(cmd, target, frame, {&item, 1}).ok());
        });
    };
    const auto leftOnly = single(front, left), rightOnly = single(top, right);

    FrameParams frame = frameWith(std::span(&m, 1));
    frame.frameIndex = nextFrame();
    const auto twoPasses = offscreenFrame([&](VkCommandBuffer cmd) {
        RenderTarget target = offscreen_->target();
        target.viewport = left;
        frame.camera = front;
        ASSERT_TRUE(renderer_->draw(cmd, target, frame, {&item, 1}).ok());
        target.viewport = right;
        target.clear = target.clearDepth = false; // keep the left half
        frame.camera = top;
        ASSERT_TRUE(renderer_->draw(cmd, target, frame, {&item, 1}).ok());
    });
    auto beginRendering = deviceFunction<PFN_vkCmdBeginRendering>("vkCmdBeginRendering");
    auto endRendering = deviceFunction<PFN_vkCmdEndRendering>("vkCmdEndRendering");
    frame.frameIndex = nextFrame();
    const auto onePass = offscreenFrame([&](VkCommandBuffer cmd) {
        const RenderTarget t = offscreen_->target();
        VkRenderingAttachmentInfo color{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
        color.imageView = t.color;
        color.imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
        color.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
        color.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
        color.clearValue.color = {{1, 1, 1, 1}};
        VkRenderingAttachmentInfo depth = color;
        depth.imageView = t.depth;
        depth.imageLayout = VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL;
        depth.clearValue.depthStencil = {1, 0};
        VkRenderingInfo rendering{VK_STRUCTURE_TYPE_RENDERING_INFO};
        rendering.renderArea = {{0, 0}, t.extent};
        rendering.layerCount = 1;
        rendering.colorAttachmentCount = 1;
        rendering.pColorAttachments = &color;
        rendering.pDepthAttachment = &depth;
        beginRendering(cmd, &rendering);
        PassState pass;
        pass.extent = t.extent;
        pass.viewport = left;
        frame.camera = front;
        EXPECT_TRUE(renderer_->recordInPass(cmd, pass, frame, {&item, 1}).ok());
        pass.viewport = right;
        frame.camera = top;
        EXPECT_TRUE(renderer_->recordInPass(cmd, pass, frame, {&item, 1}).ok());
        endRendering(cmd);
    });
    saveForInspection("two_views", twoPasses);
    ASSERT_EQ(twoPasses.size(), size_t(kSize) * kSize * 4);
    for (uint32_t y = 0; y < kSize; ++y)
        for (uint32_t x = 0; x < kSize; ++x) {
            const size_t i = (size_t(y) * kSize + x) * 4;
            const auto& expected = x < kSize / 2 ? leftOnly : rightOnly;
            ASSERT_TRUE(std::equal(&twoPasses[i], &twoPasses[i] + 4, &expected[i]))
                << "two passes, " << x << ", " << y;
            ASSERT_TRUE(std::equal(&onePass[i], &onePass[i] + 4, &expected[i]))
                << "one host pass, " << x << ", " << y;
        }
    // The halves really are different views (the right one is not the left one moved over).
    size_t differing = 0;
    for (uint32_t y = 0; y < kSize; ++y)
        for (uint32_t x = 0; x < kSize / 2; ++x)
            differing += leftOnly[(size_t(y) * kSize + x) * 4] !=
                         rightOnly[(size_t(y) * kSize + x + kSize / 2) * 4];
    EXPECT_GT(differing, size_t(kSize) * kSize / 20);
}

} // namespace
