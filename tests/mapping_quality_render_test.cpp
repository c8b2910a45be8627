// The mapping-quality measures on real renderings (lavapipe, validation on): a UV-mapped plane
// seen from above gives stable measures that match its layout, and a plane whose UVs are
// stretched unevenly scores clearly worse on the spread of the stroke width.
#include "hatch/mapping_quality/field_directions.hpp"
#include "hatch/mapping_quality/measure_rendering.hpp"
#include "hatch/mapping_quality/measure_scene.hpp"

#include "hatch/bake/baker.hpp"
#include "scene_renderer.hpp"
#include "vulkan_fixture.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <optional>

namespace hatch::mapping_quality {
namespace {

constexpr uint32_t kSize = 384;

class MappingQualityRender : public test::VulkanTest {
protected:
    static void SetUpTestSuite() {
        const bake::TamSpec spec = measureTamSpec();
        auto profile = bake::resolveProfile(spec);
        ASSERT_TRUE(profile.ok());
        auto baked = bake::bakeCpu(spec, *profile);
        ASSERT_TRUE(baked.ok()) << baked.error().message;
        tam_ = std::move(*baked);
    }
    static void TearDownTestSuite() { tam_.reset(); }

    void SetUp() override {
        VulkanTest::SetUp();
        ASSERT_TRUE(tam_.has_value());
        auto created = ToneRenderer::create(context(), *tam_);
        ASSERT_TRUE(created.ok()) << created.error().message;
        renderer_.emplace(std::move(*created));
    }
    void TearDown() override {
        renderer_.reset();
        VulkanTest::TearDown();
    }

    /// The plane seen from straight above (screen x = +X, screen up = -Z), with the field
    /// along +X everywhere (the direction of u, along which the TAM's strokes run).
    ImageQuality measurePlane(const MeshData& plane, float distance = 3.0f, float shiftX = 0.0f) {
        std::vector<SceneMesh> scene{SceneMesh{plane}};
        const std::vector<std::vector<std::array<float, 3>>> fields{
            std::vector<std::array<float, 3>>(plane.vertices.size(), {1, 0, 0})};
        EXPECT_TRUE(renderer_->setScene(scene).ok());
        ToneRequest request;
        request.mapping = TextureMapping::Uv;
        request.tiling = 2.0f;
        request.width = request.height = kSize;
        request.camera = test::cameraLookingAt({shiftX, distance, 0}, {shiftX, 0, 0}, {0, 0, -1});
        CellOptions cells;
        cells.cellSize = 32;
        auto measured = measureRendering(*renderer_, scene, fields, request, cells);
        EXPECT_TRUE(measured.ok()) << measured.error().message;
        return measured.ok() ? measured->quality : ImageQuality{};
    }

    static std::optional<bake::Tam> tam_;
    std::optional<ToneRenderer> renderer_;
};

std::optional<bake::Tam> MappingQualityRender::tam_;

TEST_F(MappingQualityRender, UvPlaneMeasuresMatchItsLayoutAndAreStable) {
    const MeshData plane = makePlane(16, 2.0f);
    const ImageQuality a = measurePlane(plane);
    ASSERT_GE(a.summary.cells, 20u);
    // Strokes along u = screen x: the field (along +X) and the strokes agree.
    EXPECT_LT(a.summary.angleToField.median, 3.0);
    EXPECT_LT(a.summary.angleToField.p90, 6.0);
    EXPECT_EQ(a.summary.fieldCells, a.summary.cells);
    // The TAM's 1.5 px strokes come out one to three pixels wide, evenly across the plane.
    EXPECT_GT(a.summary.width.median, 1.0);
    EXPECT_LT(a.summary.width.median, 3.5);
    EXPECT_LT(a.summary.width.ratio, 1.35);
    EXPECT_GT(a.summary.spacing.median, a.summary.width.median);
    // The mean darkness is near the measuring tone's target.
    EXPECT_NEAR(a.summary.meanDarkness, measureTone(measureTamSpec()).targetDarkness, 0.12);

    // A slightly different view: the same measures within a few per cent.
    const ImageQuality b = measurePlane(plane, 3.1f, 0.05f);
    ASSERT_GE(b.summary.cells, 20u);
    EXPECT_NEAR(b.summary.width.median, a.summary.width.median, 0.15 * a.summary.width.median);
    EXPECT_NEAR(b.summary.spacing.median, a.summary.spacing.median,
                0.15 * a.summary.spacing.median);
    EXPECT_LT(b.summary.angleToField.median, 3.0);
}

/// The plane with v scaled by a factor that falls from 1 to 1/4 across x: the texture is
/// stretched along v, more and more to the right, and the hardware's isotropic mip selection
/// widens the strokes there.
MeshData stretchedPlane() {
    MeshData plane = makePlane(16, 2.0f);
    for (Vertex& v : plane.vertices) {
        const float across = (v.position[0] + 1.0f) * 0.5f; // 0 … 1 along +X
        v.uv[1] *= 1.0f - 0.75f * across;
    }
    computeTangents(plane);
    return plane;
}

TEST_F(MappingQualityRender, StretchedUvsScoreWorseOnWidthSpread) {
    const ImageQuality even = measurePlane(makePlane(16, 2.0f));
    const ImageQuality stretched = measurePlane(stretchedPlane());
    ASSERT_GE(even.summary.cells, 20u);
    ASSERT_GE(stretched.summary.cells, 20u);
    std::printf("width median / p90 / ratio: even %.2f / %.2f / %.2f, stretched %.2f / %.2f / "
                "%.2f\n",
                even.summary.width.median, even.summary.width.p90, even.summary.width.ratio,
                stretched.summary.width.median, stretched.summary.width.p90,
                stretched.summary.width.ratio);
    EXPECT_GT(stretched.summary.width.ratio, even.summary.width.ratio + 0.25)
        << "even " << even.summary.width.ratio << ", stretched " << stretched.summary.width.ratio;
    EXPECT_GT(stretched.summary.spacing.ratio, even.summary.spacing.ratio + 0.25);
}

/// The trefoil knot's u runs along the tube, one of its principal directions: with its own UVs
/// the strokes follow the form, with triplanar projection they do not, and the angle to the
/// direction field (hatch::form's, computed from the mesh alone) tells the two apart.
TEST_F(MappingQualityRender, AngleToTheFieldTellsFormFollowingStrokesApart) {
    auto scene = loadMeasureScene("builtin:knot");
    ASSERT_TRUE(scene.ok()) << scene.error().message;
    std::vector<std::vector<std::array<float, 3>>> fields;
    for (const SceneMesh& mesh : scene->meshes) {
        auto field = fieldDirections(mesh.mesh);
        ASSERT_TRUE(field.ok()) << field.error().message;
        fields.push_back(std::move(*field));
    }
    ASSERT_TRUE(renderer_->setScene(scene->meshes).ok());
    auto measure = [&](TextureMapping mapping) {
        ToneRequest request;
        request.mapping = mapping;
        request.width = request.height = 512;
        request.camera = orbitCamera({}, 512, 512);
        auto measured = measureRendering(*renderer_, scene->meshes, fields, request, {});
        EXPECT_TRUE(measured.ok()) << measured.error().message;
        return measured.ok() ? measured->quality.summary : QualitySummary{};
    };
    const QualitySummary uv = measure(TextureMapping::Uv);
    const QualitySummary triplanar = measure(TextureMapping::Triplanar);
    ASSERT_GE(uv.fieldCells, 15u);
    ASSERT_GE(triplanar.fieldCells, 15u);
    EXPECT_LT(uv.angleToField.median, 8.0);
    EXPECT_GT(triplanar.angleToField.median, uv.angleToField.median + 6.0)
        << "uv " << uv.angleToField.median << "°, triplanar " << triplanar.angleToField.median
        << "°";
}

/// The field mapping measured end to end: its strokes follow the field they are built from,
/// at an even width.
TEST_F(MappingQualityRender, FieldMappingFollowsItsField) {
    auto scene = loadMeasureScene("builtin:knot");
    ASSERT_TRUE(scene.ok()) << scene.error().message;
    auto field = prepareField(scene->meshes, true);
    ASSERT_TRUE(field.ok()) << field.error().message;
    ASSERT_EQ(field->fields.size(), scene->meshes.size());
    EXPECT_EQ(field->fields[0].size(), scene->meshes[0].mesh.vertices.size());
    ASSERT_TRUE(renderer_->setScene(scene->meshes).ok());
    ToneRequest request;
    request.mapping = TextureMapping::Field;
    request.tiling = 8.0f;
    request.width = request.height = 512;
    request.camera = orbitCamera({}, 512, 512);
    auto measured = measureRendering(*renderer_, scene->meshes, field->fields, request, {});
    ASSERT_TRUE(measured.ok()) << measured.error().message;
    const QualitySummary& s = measured->quality.summary;
    ASSERT_GE(s.fieldCells, 15u);
    EXPECT_EQ(s.cells, s.coveredCells);
    EXPECT_LT(s.angleToField.median, 8.0);
    EXPECT_LT(s.width.ratio, 1.5);
}

} // namespace
} // namespace hatch::mapping_quality
