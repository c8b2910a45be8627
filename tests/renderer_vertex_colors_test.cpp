// Per-vertex colours (MeshData::colors): a plane whose left vertices are red and right ones
// blue, drawn with Material::showObjectColor, shows red on its left and blue on its right in
// the per-fragment and per-vertex tone paths, rigid and skinned; without colours, the same
// plane stays grey. lavapipe, under validation.
#include "hatch/mesh.hpp"
#include "renderer_fixture.hpp"

#include <algorithm>

namespace {

using namespace hatch;
using test::RendererFixture;

/// makePlane(8) facing the camera on +Z, red for x < 0 and blue for x > 0 (white on x = 0).
MeshData colouredPlane(bool skinned) {
    MeshData plane = makePlane(8);
    for (Vertex& v : plane.vertices) { // +Y → +Z: rotate the plane about X
        const float y = v.position[1], z = v.position[2];
        v.position[1] = -z;
        v.position[2] = y;
        const float ny = v.normal[1], nz = v.normal[2];
        v.normal[1] = -nz;
        v.normal[2] = ny;
        const float ty = v.tangent[1], tz = v.tangent[2];
        v.tangent[1] = -tz;
        v.tangent[2] = ty;
    }
    for (const Vertex& v : plane.vertices) {
        const float x = v.position[0];
        plane.colors.push_back(x < -1e-4f  ? VertexColor{{255, 0, 0, 255}}
                               : x > 1e-4f ? VertexColor{{0, 0, 255, 255}}
                                           : VertexColor{});
    }
    if (skinned) {
        plane.skin.assign(plane.vertices.size(), VertexSkin{});
        plane.jointCount = 1;
    }
    return plane;
}

const std::vector<float> kIdentity = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};

class RendererVertexColorsTest : public RendererFixture {
protected:
    /// Mean red minus blue over the coloured pixels of columns [x0, x1), and their count.
    static double redOverBlue(const std::vector<uint8_t>& rgba, uint32_t x0, uint32_t x1,
                              size_t& coloured) {
        double sum = 0;
        coloured = 0;
        for (uint32_t y = 0; y < kSize; ++y)
            for (uint32_t x = x0; x < x1; ++x) {
                const uint8_t* p = &rgba[(size_t(y) * kSize + x) * 4];
                if (std::max({p[0], p[1], p[2]}) - std::min({p[0], p[1], p[2]}) < 40)
                    continue;
                sum += int(p[0]) - int(p[2]);
                ++coloured;
            }
        return coloured ? sum / double(coloured) : 0.0;
    }
};

TEST_F(RendererVertexColorsTest, ColoursShowPerVertexInEveryTonePath) {
    const Light light = frontLight(0.8f);
    for (bool skinned : {false, true}) {
        auto mesh = renderer_->uploadMesh(colouredPlane(skinned));
        ASSERT_TRUE(mesh.ok()) << mesh.error().message;
        MeshData bare = colouredPlane(skinned);
        bare.colors.clear();
        auto plain = renderer_->uploadMesh(bare);
        ASSERT_TRUE(plain.ok()) << plain.error().message;
        for (ToneEvaluation tone : {ToneEvaluation::PerFragment, ToneEvaluation::PerVertex}) {
            SCOPED_TRACE(std::string(skinned ? "skinned" : "rigid") +
                         (tone == ToneEvaluation::PerVertex ? ", per-vertex" : ", per-fragment"));
            Material m;
            m.showObjectColor = true;
            m.tone = tone;
            DrawItem item;
            item.mesh = *mesh;
            if (skinned)
                item.joints = kIdentity;
            const auto image = render(m, std::span(&light, 1), std::span(&item, 1), {0, 0, 2.5f});
            saveForInspection(std::string("vertex_colors_") + (skinned ? "skinned_" : "") +
                                  (tone == ToneEvaluation::PerVertex ? "vertex" : "fragment"),
                              image);
            size_t left = 0, right = 0;
            const double leftBias = redOverBlue(image, 0, kSize / 3, left);
            const double rightBias = redOverBlue(image, kSize * 2 / 3, kSize, right);
            EXPECT_GT(left, 200u);
            EXPECT_GT(right, 200u);
            EXPECT_GT(leftBias, 80.0) << "the left is red";
            EXPECT_LT(rightBias, -80.0) << "the right is blue";
            // The same plane without colours: white object colour, grey hatching only.
            item.mesh = *plain;
            const auto grey = render(m, std::span(&light, 1), std::span(&item, 1), {0, 0, 2.5f});
            size_t colouredGrey = 0;
            redOverBlue(grey, 0, kSize, colouredGrey);
            EXPECT_EQ(colouredGrey, 0u);
        }
    }
}

// Darker vertex colours select darker tones with objectColorInLookup: the red half (luminance
// 0.21) draws more ink than the white-lit plane without colours.
TEST_F(RendererVertexColorsTest, ColoursDarkenTheLookup) {
    const Light light = frontLight(0.8f);
    auto mesh = renderer_->uploadMesh(colouredPlane(false));
    ASSERT_TRUE(mesh.ok()) << mesh.error().message;
    MeshData bare = colouredPlane(false);
    bare.colors.clear();
    auto plain = renderer_->uploadMesh(bare);
    ASSERT_TRUE(plain.ok()) << plain.error().message;
    Material m;
    m.objectColorInLookup = true;
    auto ink = [&](MeshId id) {
        DrawItem item;
        item.mesh = id;
        const auto image = render(m, std::span(&light, 1), std::span(&item, 1), {0, 0, 2.5f});
        double dark = 0;
        for (uint32_t y = kSize / 4; y < kSize * 3 / 4; ++y)
            for (uint32_t x = kSize / 8; x < kSize / 3; ++x)
                dark += 255 - red(image, x, y);
        return dark;
    };
    EXPECT_GT(ink(*mesh), 1.5 * ink(*plain));
}

// A colour array whose size is not the vertex count is refused by uploadMesh.
TEST_F(RendererVertexColorsTest, MismatchedColoursAreRefused) {
    MeshData plane = colouredPlane(false);
    plane.colors.pop_back();
    EXPECT_NE(validateMesh(plane).find("colors has"), std::string::npos) << validateMesh(plane);
    EXPECT_FALSE(renderer_->uploadMesh(plane).ok());
}

} // namespace
