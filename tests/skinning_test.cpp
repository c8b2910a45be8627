// Skinned meshes (docs/rendering.md: skinned animation must not make strokes swim): a bind-pose
// palette draws the rigid image, a palette that moves every joint alike draws what the same
// motion as a model matrix draws (strokes ride on the surface, with UV and triplanar
// mapping, in every tone mode, with outlines and a depth prepass), a joint moves only the
// vertices it weighs on, and bad skins and palettes are errors.
#include "hatch/bake/baker.hpp"
#include "hatch/mesh.hpp"
#include "image_compare.hpp"
#include "renderer_fixture.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

namespace hatch::test {
namespace {

using Matrix = std::array<float, 16>; // column-major

constexpr Matrix kIdentity = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};

// A rotation about +Y by `degrees`, then a translation.
Matrix rotationY(float degrees, std::array<float, 3> translation = {0, 0, 0}) {
    const float a = degrees * 3.14159265f / 180.0f, c = std::cos(a), s = std::sin(a);
    return {c, 0, -s, 0, 0, 1, 0, 0, s, 0, c, 0, translation[0], translation[1], translation[2], 1};
}

// A UV sphere whose cap above y = 0.5 follows joint 1 and whose part below y = 0.1 follows
// joint 0, blended in between.
MeshData skinnedSphere() {
    MeshData mesh = makeSphere(32, 16, 0.8f);
    mesh.jointCount = 2;
    for (const Vertex& v : mesh.vertices) {
        const float t = std::clamp((v.position[1] - 0.1f) / 0.4f, 0.0f, 1.0f);
        VertexSkin s;
        s.joints[1] = 1;
        s.weights[0] = 1 - t;
        s.weights[1] = t;
        mesh.skin.push_back(s);
    }
    return mesh;
}

std::vector<float> palette(std::initializer_list<Matrix> joints) {
    std::vector<float> out;
    for (const Matrix& m : joints)
        out.insert(out.end(), m.begin(), m.end());
    return out;
}

RgbaImage image(std::vector<uint8_t> pixels, uint32_t size) {
    return {size, size, std::move(pixels)};
}

class SkinningTest : public RendererFixture {
protected:
    void SetUp() override {
        RendererFixture::SetUp();
        auto rigid = renderer_->uploadMesh(makeSphere(32, 16, 0.8f));
        auto skinned = renderer_->uploadMesh(skinnedSphere());
        ASSERT_TRUE(rigid.ok()) << rigid.error().message;
        ASSERT_TRUE(skinned.ok()) << skinned.error().message;
        rigid_ = *rigid;
        skinned_ = *skinned;
        light_.direction[0] = -0.4f;
        light_.direction[1] = -0.5f;
        light_.direction[2] = -1;
        light_.intensity = 0.7f;
    }

    /// A material and whether the frame lays down depth first.
    struct Shading {
        Material material;
        bool depthPrepass = false;
        ToneEvaluation tone() const { return material.tone; }
        TextureMapping mapping() const { return material.mapping; }
    };

    std::vector<uint8_t> draw(const Shading& shading, const DrawItem& item) {
        Material m = shading.material;
        m.tam = tamId_;
        FrameParams frame;
        frame.camera = cameraAt({0.3f, 0.6f, 2.6f}, 1.0f);
        frame.lights = std::span(&light_, 1);
        frame.materials = std::span(&m, 1);
        frame.depthPrepass = shading.depthPrepass;
        return renderFrame(frame, std::span(&item, 1));
    }

    // Shadings that between them use every vertex shader and mapping.
    static std::vector<Shading> shadings() {
        std::vector<Shading> out;
        for (ToneEvaluation tone : {ToneEvaluation::PerVertex, ToneEvaluation::PerFragment,
                                    ToneEvaluation::Filtered, ToneEvaluation::InterpolatedLookup}) {
            Shading s;
            s.material.tone = tone;
            s.material.tiling = 3;
            out.push_back(s);
        }
        Shading triplanar;
        triplanar.material.mapping = TextureMapping::Triplanar;
        triplanar.material.tiling = 2;
        out.push_back(triplanar);
        Shading outlined;
        outlined.material.outlineWidth = 2;
        outlined.depthPrepass = true;
        out.push_back(outlined);
        Shading noHatch;
        noHatch.material.hatching = false;
        out.push_back(noHatch);
        return out;
    }

    MeshId rigid_ = 0, skinned_ = 0;
    Light light_;
};

TEST_F(SkinningTest, BindPosePaletteDrawsTheRigidImage) {
    const std::vector<float> bind = palette({kIdentity, kIdentity});
    for (const Shading& shading : shadings()) {
        DrawItem rigid{rigid_};
        DrawItem skinned{skinned_};
        skinned.joints = bind;
        const auto expected = draw(shading, rigid);
        const auto actual = draw(shading, skinned);
        ASSERT_EQ(expected.size(), size_t(kSize) * kSize * 4);
        EXPECT_EQ(actual, expected)
            << "tone " << int(shading.tone()) << ", mapping " << int(shading.mapping());
    }
}

TEST_F(SkinningTest, MovingEveryJointAlikeEqualsTheSameModelMatrix) {
    // Strokes ride on the surface: the skinned sphere moved by its joints looks like the
    // rigid sphere moved by its model matrix, strokes included. With triplanar mapping this
    // holds only because the projection uses the bind pose.
    const Matrix motion = rotationY(35, {0.2f, -0.1f, 0});
    const std::vector<float> moved = palette({motion, motion});
    for (const Shading& shading : shadings()) {
        DrawItem rigid{rigid_};
        std::copy(motion.begin(), motion.end(), rigid.model);
        DrawItem skinned{skinned_};
        skinned.joints = moved;
        const auto expected = image(draw(shading, rigid), kSize);
        const auto actual = image(draw(shading, skinned), kSize);
        // The blended matrix differs from `motion` in the last bits, so a few edge pixels may
        // differ; strokes that swam would change most of the sphere.
        const Comparison c = compareImages(expected, actual, {8, 0.005});
        EXPECT_TRUE(c.passed) << "tone " << int(shading.tone()) << ", mapping "
                              << int(shading.mapping()) << ": " << c.describe();
        const auto unmoved = image(draw(shading, DrawItem{rigid_}), kSize);
        EXPECT_FALSE(compareImages(unmoved, actual, {8, 0.005}).passed)
            << "the motion must show, or the comparison above proves nothing";
    }
}

TEST_F(SkinningTest, AJointMovesOnlyTheVerticesItWeighsOn) {
    // Joint 1 (the upper half) turns; the lowest rows of the image show only the part
    // weighted fully to joint 0 and stay as they were.
    Shading shading;
    shading.material.tiling = 3;
    DrawItem bind{skinned_};
    const std::vector<float> bindPalette = palette({kIdentity, kIdentity});
    bind.joints = bindPalette;
    DrawItem turned{skinned_};
    const std::vector<float> turnedPalette = palette({kIdentity, rotationY(40)});
    turned.joints = turnedPalette;
    const auto before = draw(shading, bind);
    const auto after = draw(shading, turned);
    size_t changedBelow = 0, changedAbove = 0;
    for (uint32_t y = 0; y < kSize; ++y)
        for (uint32_t x = 0; x < kSize; ++x) {
            const size_t i = (size_t(y) * kSize + x) * 4;
            const bool changed = before[i] != after[i];
            (y >= kSize * 3 / 4 ? changedBelow : changedAbove) += changed ? 1 : 0;
        }
    EXPECT_EQ(changedBelow, 0u) << "the lower quarter of the image shows only joint 0's part";
    EXPECT_GT(changedAbove, size_t(kSize) * kSize / 20) << "joint 1's part turned";
}

TEST_F(SkinningTest, TwoSkinnedItemsUseTheirOwnPalettes) {
    // Palettes are packed one after another in the frame: each item must read its own.
    const Matrix left = rotationY(0, {-0.5f, 0, 0}), right = rotationY(50, {0.5f, 0, 0});
    const std::vector<float> leftPalette = palette({left, left});
    const std::vector<float> rightPalette = palette({right, right});
    std::array<DrawItem, 2> skinned{DrawItem{skinned_}, DrawItem{skinned_}};
    skinned[0].joints = leftPalette;
    skinned[1].joints = rightPalette;
    std::array<DrawItem, 2> rigid{DrawItem{rigid_}, DrawItem{rigid_}};
    std::copy(left.begin(), left.end(), rigid[0].model);
    std::copy(right.begin(), right.end(), rigid[1].model);
    const Material shading;
    const auto expected = image(render(shading, std::span(&light_, 1), rigid), kSize);
    const auto actual = image(render(shading, std::span(&light_, 1), skinned), kSize);
    const Comparison c = compareImages(expected, actual, {8, 0.005});
    EXPECT_TRUE(c.passed) << c.describe();
}

TEST(SkinValidation, BadSkinsAreNamed) {
    const MeshData good = skinnedSphere();
    EXPECT_EQ(validateMesh(good), "");
    auto problem = [&](auto change) {
        MeshData mesh = good;
        change(mesh);
        return validateMesh(mesh);
    };
    EXPECT_NE(problem([](MeshData& m) { m.skin.pop_back(); }).find("entries for"),
              std::string::npos);
    EXPECT_NE(problem([](MeshData& m) { m.jointCount = 0; }).find("jointCount"), std::string::npos);
    EXPECT_NE(problem([](MeshData& m) { m.jointCount = kMaxJointsPerMesh + 1; }).find("jointCount"),
              std::string::npos);
    EXPECT_NE(problem([](MeshData& m) { m.skin[3].joints[2] = 2; }).find("names joint 2"),
              std::string::npos);
    EXPECT_NE(problem([](MeshData& m) { m.skin[3].weights[0] += 0.1f; }).find("sum to"),
              std::string::npos);
    EXPECT_NE(problem([](MeshData& m) { m.skin[3].weights[2] = NAN; }).find("non-finite"),
              std::string::npos);
    EXPECT_NE(problem([](MeshData& m) {
                  m.skin[3].weights[0] = 1.5f;
                  m.skin[3].weights[1] = -0.5f;
              }).find("negative"),
              std::string::npos);
    EXPECT_NE(problem([](MeshData& m) { m.skin.clear(); }).find("no skin"), std::string::npos);
}

TEST_F(SkinningTest, BadPalettesAreErrorsNotCrashes) {
    EXPECT_FALSE(renderer_
                     ->uploadMesh([] {
                         MeshData m = skinnedSphere();
                         m.skin[0].joints[0] = 7;
                         return m;
                     }())
                     .ok());
    const Material hatched = material();
    auto drawError = [&](const DrawItem& item) -> std::string {
        FrameParams frame;
        frame.materials = std::span(&hatched, 1);
        frame.frameIndex = nextFrame();
        std::string message;
        auto pixels = offscreen_->render([&](VkCommandBuffer cmd) {
            auto r = renderer_->draw(cmd, offscreen_->target(), frame, std::span(&item, 1));
            if (!r)
                message = r.error().message;
        });
        EXPECT_TRUE(pixels.ok());
        return message;
    };
    const std::vector<float> two = palette({kIdentity, kIdentity});
    const std::vector<float> one = palette({kIdentity});
    std::vector<float> notFinite = two;
    notFinite[5] = INFINITY;
    DrawItem item{skinned_};
    EXPECT_NE(drawError(item).find("needs 2 joint matrices"), std::string::npos);
    item.joints = one;
    EXPECT_NE(drawError(item).find("got 16 floats"), std::string::npos);
    item.joints = notFinite;
    EXPECT_NE(drawError(item).find("not all finite"), std::string::npos);
    DrawItem rigid{rigid_};
    rigid.joints = two;
    EXPECT_NE(drawError(rigid).find("rigid"), std::string::npos);

    RendererDesc small;
    small.maxJointsPerFrame = 3; // one skinned item fits, two do not
    auto renderer = Renderer::create(context().handles(), small);
    ASSERT_TRUE(renderer.ok()) << renderer.error().message;
    auto smallTam =
        renderer->createTam({tam_.finestSize, tam_.toneCount, tam_.mipCount, tam_.texels});
    ASSERT_TRUE(smallTam.ok()) << smallTam.error().message;
    Material smallMaterial;
    smallMaterial.tam = *smallTam;
    auto mesh = renderer->uploadMesh(skinnedSphere());
    ASSERT_TRUE(mesh.ok());
    std::array<DrawItem, 2> items{DrawItem{*mesh}, DrawItem{*mesh}};
    items[0].joints = items[1].joints = two;
    uint64_t smallFrame = 0;
    for (size_t count : {size_t(1), size_t(2)}) {
        FrameParams frame;
        frame.materials = std::span(&smallMaterial, 1);
        frame.frameIndex = smallFrame++;
        auto pixels = offscreen_->render([&](VkCommandBuffer cmd) {
            auto r =
                renderer->draw(cmd, offscreen_->target(), frame, std::span(items.data(), count));
            EXPECT_EQ(r.ok(), count == 1) << (r ? "" : r.error().message);
            if (!r) {
                EXPECT_NE(r.error().message.find("maxJointsPerFrame"), std::string::npos);
            }
        });
        EXPECT_TRUE(pixels.ok());
    }
    RendererDesc huge;
    huge.maxJointsPerFrame = 1u << 21;
    EXPECT_FALSE(Renderer::create(context().handles(), huge).ok());

    // A mesh with more joints than a frame may use could never be drawn: refused at upload.
    for (uint32_t limit : {0u, 1u}) {
        RendererDesc tight;
        tight.maxJointsPerFrame = limit;
        auto limited = Renderer::create(context().handles(), tight);
        ASSERT_TRUE(limited.ok()) << limited.error().message;
        auto refused = limited->uploadMesh(skinnedSphere());
        ASSERT_FALSE(refused.ok()) << "limit " << limit;
        EXPECT_NE(refused.error().message.find("maxJointsPerFrame"), std::string::npos);
        EXPECT_TRUE(limited->uploadMesh(makeSphere(8, 4)).ok()) << "rigid meshes still upload";
    }
}

class SkinningSyncTest : public VulkanTest {};

TEST_F(SkinningSyncTest, CleanUnderSynchronizationValidation) {
    // Palettes are rewritten every frame in a slot that the previous frames in flight do not
    // use; synchronization validation checks the recorded frames.
    HeadlessContext& ctx = syncValidationContext();
    auto renderer = Renderer::create(ctx.handles());
    ASSERT_TRUE(renderer.ok()) << renderer.error().message;
    auto tam = bake::bakeCpu(smallSpec(bake::HatchStyle::Cross45), bake::builtinPenProfile());
    ASSERT_TRUE(tam.ok()) << tam.error().message;
    auto tamId = renderer->createTam(bake::toTamTexture(*tam));
    ASSERT_TRUE(tamId.ok()) << tamId.error().message;
    Material material;
    material.tam = *tamId;
    material.outlineWidth = 1.5f;
    auto mesh = renderer->uploadMesh(skinnedSphere());
    ASSERT_TRUE(mesh.ok()) << mesh.error().message;
    auto target = Offscreen::create(ctx.handles(), 48, 48);
    ASSERT_TRUE(target.ok());
    Light light;
    for (uint32_t frameIndex = 0; frameIndex < 3; ++frameIndex) {
        const std::vector<float> joints =
            palette({kIdentity, rotationY(10.0f * float(frameIndex))});
        DrawItem item{*mesh};
        item.joints = joints;
        FrameParams frame;
        frame.camera = cameraAt({0, 1, 2.5f}, 1.0f);
        frame.materials = std::span(&material, 1);
        frame.depthPrepass = true;
        frame.lights = std::span(&light, 1);
        frame.frameIndex = frameIndex;
        auto pixels = target->render([&](VkCommandBuffer cmd) {
            auto r = renderer->draw(cmd, target->target(), frame, std::span(&item, 1));
            EXPECT_TRUE(r.ok()) << r.error().message;
        });
        ASSERT_TRUE(pixels.ok()) << pixels.error().message;
    }
}

} // namespace
} // namespace hatch::test
