// TextureMapping::Field in the renderer (docs/form_mapping.md): the lapped patches of
// hatch::form draw strokes in every tone mode and with every shading option, for rigid and
// skinned meshes, under validation; a mesh without patch coordinates is refused; and the
// stroke density of field and triplanar mapping does not depend on the mesh's units unless
// the material asks for per-unit tiling.
#include "hatch/form/stroke_mapping.hpp"
#include "hatch/mesh.hpp"
#include "renderer_fixture.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace {

using namespace hatch;
using test::RendererFixture;

/// Mean absolute difference of neighbouring pixels' red values over the whole image: near 0
/// for smooth shading, large for strokes.
double roughness(const std::vector<uint8_t>& rgba, uint32_t size) {
    double sum = 0;
    for (uint32_t y = 0; y + 1 < size; ++y)
        for (uint32_t x = 0; x + 1 < size; ++x) {
            const size_t i = (size_t(y) * size + x) * 4;
            sum += std::abs(rgba[i] - rgba[i + 4]) + std::abs(rgba[i] - rgba[i + size * 4]);
        }
    return sum / double(size * size);
}

double meanRed(const std::vector<uint8_t>& rgba) {
    double sum = 0;
    for (size_t i = 0; i < rgba.size(); i += 4)
        sum += rgba[i];
    return sum / double(rgba.size() / 4);
}

MeshData scaled(MeshData mesh, float factor) {
    for (Vertex& v : mesh.vertices)
        for (float& p : v.position)
            p *= factor;
    return mesh;
}

class FieldMappingTest : public RendererFixture {
protected:
    void SetUp() override {
        RendererFixture::SetUp();
        if (HasFatalFailure())
            return;
        knot_ = uploadMapped(makeTrefoilKnot(192, 16));
        plainKnot_ = upload(makeTrefoilKnot(192, 16));
        light_.direction[0] = 0.3f;
        light_.direction[1] = -0.4f;
        light_.direction[2] = -0.8f;
        light_.intensity = 0.6f;
    }
    MeshId upload(const MeshData& mesh) {
        auto id = renderer_->uploadMesh(mesh);
        EXPECT_TRUE(id.ok()) << id.error().message;
        return id.ok() ? *id : 0;
    }
    MeshId uploadMapped(const MeshData& mesh) {
        auto mapping = form::buildStrokeMapping(mesh);
        EXPECT_TRUE(mapping.ok()) << mapping.error().message;
        return mapping.ok() ? upload(mapping->mesh) : 0;
    }
    std::vector<uint8_t> draw(const Material& m, DrawItem item) {
        return render(m, std::span(&light_, 1), std::span(&item, 1));
    }
    Result<void> tryDraw(const Material& shading, MeshId mesh) {
        Material m = shading;
        m.tam = tamId_;
        FrameParams frame;
        frame.materials = std::span(&m, 1);
        frame.frameIndex = nextFrame();
        DrawItem item;
        item.mesh = mesh;
        Result<void> drawn;
        auto pixels = offscreen_->render([&](VkCommandBuffer cmd) {
            drawn = renderer_->draw(cmd, offscreen_->target(), frame, std::span(&item, 1));
        });
        EXPECT_TRUE(pixels.ok());
        return drawn;
    }

    MeshId knot_ = 0, plainKnot_ = 0;
    Light light_;
};

TEST_F(FieldMappingTest, DrawsStrokesInEveryToneModeAndOption) {
    Material uv;
    uv.tiling = 2;
    const double uvRoughness = roughness(draw(uv, DrawItem{knot_}), kSize);
    struct Case {
        std::string name;
        void (*apply)(Material&);
    };
    const Case cases[] = {
        {"per-vertex", [](Material& m) { m.tone = ToneEvaluation::PerVertex; }},
        {"per-fragment", [](Material& m) { m.tone = ToneEvaluation::PerFragment; }},
        {"filtered", [](Material& m) { m.tone = ToneEvaluation::Filtered; }},
        {"interpolated", [](Material& m) { m.tone = ToneEvaluation::InterpolatedLookup; }},
        {"outline", [](Material& m) { m.outlineWidth = 2; }},
        {"lod bias", [](Material& m) { m.lodBias = 0.5f; }},
        {"box filter", [](Material& m) { m.boxFilterCellSize = 16; }},
        {"double-sided", [](Material& m) { m.doubleSided = true; }},
        {"per unit", [](Material& m) { m.tilingUnit = TilingUnit::ObjectUnit; }},
    };
    for (const Case& c : cases) {
        Material m;
        m.mapping = TextureMapping::Field;
        m.tiling = 8; // across the knot's size, about 4 per unit as the UV case
        c.apply(m);
        const auto rgba = draw(m, DrawItem{knot_});
        RendererFixture::saveForInspection("field_" + c.name, rgba);
        EXPECT_GT(roughness(rgba, kSize), 0.4 * uvRoughness) << c.name << ": strokes expected";
    }
    // Not hatched: the same tone as UV mapping draws (the mapping only moves strokes).
    Material flat;
    flat.hatching = false;
    const auto flatUv = draw(flat, DrawItem{knot_});
    flat.mapping = TextureMapping::Field;
    EXPECT_EQ(draw(flat, DrawItem{knot_}), flatUv);
}

TEST_F(FieldMappingTest, MeshWithoutPatchCoordinatesIsRefused) {
    Material m;
    m.mapping = TextureMapping::Field;
    auto drawn = tryDraw(m, plainKnot_);
    ASSERT_FALSE(drawn.ok());
    EXPECT_EQ(drawn.error().code, ErrorCode::InvalidArgument);
    EXPECT_NE(drawn.error().message.find("patch coordinates"), std::string::npos)
        << drawn.error().message;
    EXPECT_TRUE(tryDraw(m, knot_).ok());
}

TEST_F(FieldMappingTest, StrokeDensityIgnoresTheMeshUnitsByDefault) {
    // The same knot in a file ten times larger, drawn ten times smaller: with the default
    // TilingUnit::ObjectSize the image statistics match; per object-space unit they do not.
    const MeshData knot = makeTrefoilKnot(192, 16);
    const MeshId small = uploadMapped(knot), large = uploadMapped(scaled(knot, 10));
    DrawItem a{small}, b{large};
    for (int i : {0, 5, 10})
        b.model[i] = 0.1f;
    for (TextureMapping mapping : {TextureMapping::Triplanar, TextureMapping::Field}) {
        Material m;
        m.mapping = mapping;
        m.tiling = 8;
        const auto ia = draw(m, a), ib = draw(m, b);
        const double ra = roughness(ia, kSize), rb = roughness(ib, kSize);
        EXPECT_NEAR(rb / ra, 1.0, 0.1) << "mapping " << int(mapping);
        EXPECT_NEAR(meanRed(ib), meanRed(ia), 0.05 * meanRed(ia)) << "mapping " << int(mapping);
        m.tilingUnit = TilingUnit::ObjectUnit;
        m.tiling = 4;
        const double perUnitSmall = roughness(draw(m, a), kSize);
        const double perUnitLarge = roughness(draw(m, b), kSize);
        // Ten times the repetitions: far finer than a pixel, the strokes average to grey.
        EXPECT_LT(perUnitLarge, 0.5 * perUnitSmall) << "mapping " << int(mapping);
    }
}

TEST_F(FieldMappingTest, SingleSlotTrianglesDrawTheTwoSlotImage) {
    // The same knot mapped with two slots on every triangle (two TAM lookups per fragment) and
    // with the invisible single-slot bound (one lookup where the second slot's blend share stays
    // below 1/512). That share bounds the change of the hatching value h in [0, 1], and so of
    // each colour channel (h bg + (1 - h) fg, both in [0, 1]) to under half an 8-bit level:
    // after rounding, at most 1.
    const MeshData knot = makeTrefoilKnot(192, 16);
    form::StrokeMappingOptions both;
    both.singleSlotShare = 0;
    auto twoSlot = form::buildStrokeMapping(knot, both);
    form::StrokeMappingOptions one;
    one.singleSlotShare = form::kSingleSlotShareInvisible;
    auto oneSlot = form::buildStrokeMapping(knot, one);
    ASSERT_TRUE(twoSlot && oneSlot);
    // Measured: 1,025 of its 6,144 triangles take one lookup.
    ASSERT_GT(oneSlot->singleSlotTriangles, twoSlot->singleSlotTriangles + knot.indices.size() / 30)
        << "a tenth of the triangles or more should take one lookup";
    const MeshId reference = upload(twoSlot->mesh), optimised = upload(oneSlot->mesh);
    struct Case {
        const char* name;
        ToneEvaluation tone;
        uint32_t boxFilterCellSize;
    };
    for (const Case& c : {Case{"per-vertex", ToneEvaluation::PerVertex, 0},
                          Case{"per-fragment", ToneEvaluation::PerFragment, 0},
                          Case{"filtered", ToneEvaluation::Filtered, 0},
                          Case{"box filter", ToneEvaluation::Filtered, 16}}) {
        Material m;
        m.mapping = TextureMapping::Field;
        m.tiling = 8;
        m.tone = c.tone;
        m.boxFilterCellSize = c.boxFilterCellSize;
        const auto expected = draw(m, DrawItem{reference}), actual = draw(m, DrawItem{optimised});
        ASSERT_EQ(actual.size(), expected.size());
        int worst = 0;
        size_t differing = 0;
        for (size_t i = 0; i < actual.size(); ++i) {
            const int d = std::abs(int(actual[i]) - int(expected[i]));
            worst = std::max(worst, d);
            differing += d != 0 ? 1 : 0;
        }
        std::printf("%s: %zu of %zu channel values differ, by at most %d\n", c.name, differing,
                    actual.size(), worst);
        EXPECT_LE(worst, 1) << c.name;
        EXPECT_GT(roughness(actual, kSize), 5.0) << c.name << ": strokes expected";
    }
}

TEST_F(FieldMappingTest, SkinnedMeshDrawsTheRigidImageInTheBindPose) {
    MeshData mesh = makeSphere(32, 16, 0.8f);
    const MeshId rigid = uploadMapped(mesh);
    mesh.jointCount = 2;
    for (const Vertex& v : mesh.vertices) {
        VertexSkin s;
        s.joints[1] = 1;
        s.weights[0] = v.position[1] > 0 ? 0.25f : 1.0f;
        s.weights[1] = 1.0f - s.weights[0];
        mesh.skin.push_back(s);
    }
    const MeshId skinned = uploadMapped(mesh);
    const std::vector<float> identity = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1,
                                         1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
    for (ToneEvaluation tone : {ToneEvaluation::PerVertex, ToneEvaluation::Filtered}) {
        Material m;
        m.mapping = TextureMapping::Field;
        m.tiling = 8;
        m.tone = tone;
        DrawItem skinnedItem{skinned};
        skinnedItem.joints = identity;
        const auto expected = draw(m, DrawItem{rigid});
        EXPECT_EQ(draw(m, skinnedItem), expected) << "tone " << int(tone);
        EXPECT_GT(roughness(expected, kSize), 5.0);
    }
}

} // namespace
