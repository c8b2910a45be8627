// Alpha cutouts (Material::alphaCutoff) in the passes beside the shading one: the outline hull
// and the depth prepass cut the same texels away as the surface, for rigid and skinned meshes.
// A plane seen from below (its back face, double-sided) with a texture that is opaque in a
// disc in its middle and transparent elsewhere: a masked leaf. lavapipe, under validation.
#include "hatch/mesh.hpp"
#include "renderer_fixture.hpp"

#include <algorithm>
#include <cmath>

namespace {

using namespace hatch;
using test::RendererFixture;

constexpr uint32_t kTexels = 32;
constexpr float kDiscRadius = 0.25f; ///< in UV units, around (0.5, 0.5)
constexpr float kOutlineWidth = 3.0f;
const std::array<float, 3> kEyeBelow = {0.0f, -2.2f, 1.6f};

/// White texels, opaque inside the disc and transparent outside it.
std::vector<uint8_t> discTexture() {
    std::vector<uint8_t> rgba(size_t(kTexels) * kTexels * 4, 255);
    for (uint32_t y = 0; y < kTexels; ++y)
        for (uint32_t x = 0; x < kTexels; ++x) {
            const float u = (float(x) + 0.5f) / kTexels - 0.5f,
                        v = (float(y) + 0.5f) / kTexels - 0.5f;
            rgba[(size_t(y) * kTexels + x) * 4 + 3] =
                std::sqrt(u * u + v * v) <= kDiscRadius ? 255 : 0;
        }
    return rgba;
}

/// The plane bound to one joint with weight 1 (a palette of the identity poses it as is).
MeshData skinnedPlane() {
    MeshData plane = makePlane(4);
    plane.skin.assign(plane.vertices.size(), VertexSkin{});
    plane.jointCount = 1;
    return plane;
}

const std::vector<float> kIdentityPalette = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};

class RendererCutoutTest : public RendererFixture {
protected:
    void SetUp() override {
        RendererFixture::SetUp();
        if (HasFatalFailure())
            return;
        auto plane = renderer_->uploadMesh(makePlane(4));
        ASSERT_TRUE(plane.ok()) << plane.error().message;
        auto skinned = renderer_->uploadMesh(skinnedPlane());
        ASSERT_TRUE(skinned.ok()) << skinned.error().message;
        const std::vector<uint8_t> rgba = discTexture();
        auto texture = renderer_->uploadTexture({kTexels, kTexels, rgba, true});
        ASSERT_TRUE(texture.ok()) << texture.error().message;
        rigid_.mesh = *plane;
        rigid_.texture = *texture;
        skinned_ = rigid_;
        skinned_.mesh = *skinned;
        skinned_.joints = kIdentityPalette;
        leaf_.doubleSided = true;
        leaf_.alphaCutoff = 0.5f;
        leaf_.outlineColor[0] = 1; // red: hatching is black on light blue paper, on white
        leaf_.outlineColor[1] = leaf_.outlineColor[2] = 0;
        leaf_.hatchBackground[0] = leaf_.hatchBackground[1] = 0.6f;
        light_ = frontLight(0.8f);
        light_.direction[1] = 1; // from below, towards the plane's back face
        light_.direction[2] = -0.5f;
    }

    std::vector<uint8_t> renderLeaf(const Material& material, const DrawItem& item,
                                    bool prepass = false) {
        Material hatched = material;
        hatched.tam = tamId_;
        FrameParams frame;
        frame.camera = cameraAt(kEyeBelow, 1.0f);
        frame.lights = std::span(&light_, 1);
        frame.materials = std::span(&hatched, 1);
        frame.depthPrepass = prepass;
        return renderFrame(frame, std::span(&item, 1));
    }

    static bool isRed(const std::vector<uint8_t>& rgba, size_t i) {
        return rgba[i * 4] > 200 && rgba[i * 4 + 1] < 60 && rgba[i * 4 + 2] < 60;
    }

    static size_t differing(const std::vector<uint8_t>& a, const std::vector<uint8_t>& b) {
        size_t n = 0;
        for (size_t i = 0; i + 3 < std::min(a.size(), b.size()); i += 4)
            n += !std::equal(a.begin() + long(i), a.begin() + long(i) + 4, b.begin() + long(i));
        return n;
    }

    DrawItem rigid_, skinned_;
    Material leaf_;
    Light light_{};
};

// Without the cutout in the hull, every transparent texel of the plane turned outline colour
// (the back face's hull shows wherever the surface is cut away). Now the red pixels are only
// a rim of about the outline width beside the disc that the surface keeps.
TEST_F(RendererCutoutTest, OutlineFollowsOnlyTheKeptTexels) {
    for (const DrawItem* item : {&rigid_, &skinned_}) {
        SCOPED_TRACE(item == &rigid_ ? "rigid" : "skinned");
        Material plain = leaf_;
        plain.outlineWidth = 0;
        const auto surface = renderLeaf(plain, *item);
        Material outlined = leaf_;
        outlined.outlineWidth = kOutlineWidth;
        const auto image = renderLeaf(outlined, *item);
        saveForInspection(item == &rigid_ ? "cutout_outline" : "cutout_outline_skinned", image);
        ASSERT_EQ(image.size(), surface.size());
        // The disc as drawn without an outline: every pixel that differs from the background.
        const std::array<uint8_t, 4> background = {surface[0], surface[1], surface[2], surface[3]};
        std::vector<std::pair<int, int>> disc;
        for (uint32_t y = 0; y < kSize; ++y)
            for (uint32_t x = 0; x < kSize; ++x)
                if (!std::equal(background.begin(), background.end(),
                                surface.begin() + long((size_t(y) * kSize + x) * 4)))
                    disc.emplace_back(int(x), int(y));
        ASSERT_GT(disc.size(), 200u) << "the kept disc is on screen";
        ASSERT_LT(disc.size(), size_t(kSize) * kSize / 2) << "and the rest of the plane is cut";
        size_t red = 0, farFromDisc = 0;
        const float reach = kOutlineWidth + 1.5f;
        for (uint32_t y = 0; y < kSize; ++y)
            for (uint32_t x = 0; x < kSize; ++x) {
                if (!isRed(image, size_t(y) * kSize + x))
                    continue;
                ++red;
                const bool near = std::any_of(disc.begin(), disc.end(), [&](auto p) {
                    const float dx = float(p.first) - float(x), dy = float(p.second) - float(y);
                    return dx * dx + dy * dy <= reach * reach;
                });
                farFromDisc += near ? 0 : 1;
            }
        EXPECT_GE(red, 20u) << "the kept disc is outlined";
        EXPECT_EQ(farFromDisc, 0u) << "of " << red << " outline pixels, none away from the disc";
        // The quad's own area would be several times the disc's.
        EXPECT_LT(red, disc.size());
    }
}

// The depth prepass discards the cut texels too (depth_cutout.frag): the image with it is the
// image without it, outline included; a draw with a prepass and a cutout no longer fails.
TEST_F(RendererCutoutTest, PrepassDrawsACutoutAsWithout) {
    for (const DrawItem* item : {&rigid_, &skinned_}) {
        SCOPED_TRACE(item == &rigid_ ? "rigid" : "skinned");
        for (float width : {0.0f, kOutlineWidth}) {
            Material m = leaf_;
            m.outlineWidth = width;
            const auto without = renderLeaf(m, *item, false);
            const auto with = renderLeaf(m, *item, true);
            ASSERT_EQ(with.size(), without.size());
            EXPECT_EQ(differing(with, without), 0u) << "outline width " << width;
        }
    }
}

// The skinned plane, posed by the identity, draws the rigid one's pixels with a cutout and
// an outline (the skinned hull and prepass cut the same texels).
TEST_F(RendererCutoutTest, SkinnedCutoutMatchesRigid) {
    Material m = leaf_;
    m.outlineWidth = kOutlineWidth;
    for (bool prepass : {false, true})
        EXPECT_LE(differing(renderLeaf(m, rigid_, prepass), renderLeaf(m, skinned_, prepass)),
                  size_t(kSize) * kSize / 200)
            << "prepass " << prepass;
}

} // namespace
