// Spatial coherence (docs/quality.md, thesis §6.2.1): over an 8× zoom of a hatched plane the
// on-screen stroke width stays nearly constant with the TAM, and does not with a plain
// mipmapped texture of the same strokes (Material::boxFilterCellSize = the finest size:
// ordinary box-filtered mips of the finest TAM level replace every level, thesis §6.2.5).
#include "hatch/bake/baker.hpp"
#include "hatch/form/stroke_mapping.hpp"
#include "hatch/mesh.hpp"
#include "scene_renderer.hpp"
#include "stroke_width.hpp"
#include "test_paths.hpp"
#include "vulkan_fixture.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace {

using namespace hatch;

constexpr uint32_t kImage = 128;      // pixels, square
constexpr uint32_t kFinest = 128;     // finest TAM level, pixels
constexpr uint32_t kLevels = 4;       // TAM levels 128, 64, 32, 16: an 8× range
constexpr float kCameraHeight = 2.0f; // camera above the plane, looking down
constexpr float kPlaneSize = 2.0f;    // makePlane's side before scaling
constexpr float kLargestScale = 8.0f; // zooming out by z scales the plane by 8 / z
constexpr double kTolerance = 0.25;   // ±25 % of the width at zoom 1×

/// A parallel-hatching TAM, strokes along +u, with three linear tones (darkness 1/4, 1/2,
/// 3/4). Strokes are 3 px wide at every level so that a plain mipmap's narrowing is visible
/// (they measure 4 px: the mean threshold cuts their soft edges low, and some overlap).
bake::Tam bakeParallelTam() {
    bake::TamSpec spec;
    spec.finestSize = kFinest;
    spec.levelCount = kLevels;
    spec.toneCount = 3;
    spec.toneCurve = bake::ToneCurve::Linear;
    spec.style = bake::HatchStyle::Parallel;
    spec.baseAngle = 0;
    spec.jitterDegrees = 0;
    spec.strokeWidth = 3.0;
    spec.candidates = spec.candidatesDark = 32;
    auto tam = bake::bakeCpu(spec, bake::builtinPenProfile());
    EXPECT_TRUE(tam.ok()) << (tam ? "" : tam.error().message);
    return tam ? std::move(*tam) : bake::Tam{};
}

class ZoomCoherenceTest : public test::VulkanTest {};

/// How the plane is drawn: UV-mapped with the TAM or with plain mipmaps; field-mapped (lapped
/// patches), rigid or skinned (zoomed by its joint matrices instead of the model matrix).
enum class PlaneDraw { Tam, PlainMipmaps, Field, FieldSkinned };

const char* nameOf(PlaneDraw d) {
    switch (d) {
    case PlaneDraw::Tam:
        return "tam";
    case PlaneDraw::PlainMipmaps:
        return "plain";
    case PlaneDraw::Field:
        return "field";
    case PlaneDraw::FieldSkinned:
        return "field_skinned";
    }
    return "?";
}

/// Renders the plane scaled by `scale` under the light that selects exactly the middle tone.
test::RgbaImage renderPlane(test::SceneRenderer& scene, MeshId plane, float scale, PlaneDraw how) {
    const bool plainMipmaps = how == PlaneDraw::PlainMipmaps;
    FrameParams frame;
    frame.camera = test::cameraLookingAt({0, kCameraHeight, 0}, {0, 0, 0}, {0, 0, -1});
    // Appendix B with T = 3: u = (1 − lookup)(T + 1) − 1 = 2 at lookup 1/4, which shows tone
    // 1 (darkness 1/2) alone, unblended, everywhere on the plane (it faces the light).
    const Light light = test::directionalLight({0, -1, 0}, 0.25f);
    frame.lights = std::span(&light, 1);
    // Tiling such that at the largest scale one finest texel covers one pixel.
    const float visible = 2.0f * kCameraHeight * std::tan(0.4f);
    Material material = scene.material();
    material.tiling = kLargestScale * kPlaneSize * kImage / (visible * kFinest);
    if (plainMipmaps)
        material.boxFilterCellSize = kFinest;
    // Field coordinates are lengths; counted across the plane's size (the default tiling unit)
    // they repeat as often as its UVs, which run 0 … 1 across it.
    if (how == PlaneDraw::Field || how == PlaneDraw::FieldSkinned)
        material.mapping = TextureMapping::Field;
    DrawItem item;
    item.mesh = plane;
    std::vector<float> palette;
    if (how == PlaneDraw::FieldSkinned) {
        palette = {scale, 0, 0, 0, 0, 1, 0, 0, 0, 0, scale, 0, 0, 0, 0, 1};
        item.joints = palette;
    } else {
        item.model[0] = item.model[10] = scale;
    }
    return scene.render(frame, material, item, kImage, kImage);
}

/// Stroke widths measured at zoom 1, √2, 2, …, 8 (every second one an octave step).
std::vector<test::StrokeWidth> widthsOverZoom(test::SceneRenderer& scene, MeshId plane,
                                              PlaneDraw how, const std::string& outDir) {
    std::vector<test::StrokeWidth> widths;
    for (int step = 0; step <= 6; ++step) {
        const float zoom = std::exp2(float(step) / 2.0f);
        const auto image = renderPlane(scene, plane, kLargestScale / zoom, how);
        widths.push_back(test::measureStrokeWidth(image, test::StrokeDirection::Horizontal,
                                                  {0, 0, kImage, kImage}));
        std::printf("%-13s zoom %.2fx: stroke width %.3f px (%zu runs), mean darkness %.3f\n",
                    nameOf(how), zoom, widths.back().meanWidth, widths.back().runs,
                    widths.back().threshold);
        char name[48];
        std::snprintf(name, sizeof name, "/%s_zoom%.2f.png", nameOf(how), zoom);
        test::writePng(image, outDir + name);
    }
    return widths;
}

TEST_F(ZoomCoherenceTest, TamKeepsStrokeWidthPlainMipmapsDoNot) {
    const bake::Tam tam = bakeParallelTam();
    test::SceneRenderer scene(context(), tam);
    ASSERT_TRUE(scene.ok());
    const MeshId plane = scene.upload(makePlane(1, kPlaneSize));
    const std::string outDir = test::scratchDir("zoom_coherence");
    std::printf("images in %s\n", outDir.c_str());
    const auto tamWidths = widthsOverZoom(scene, plane, PlaneDraw::Tam, outDir);
    const auto plainWidths = widthsOverZoom(scene, plane, PlaneDraw::PlainMipmaps, outDir);

    // Same tone throughout, so that a width change cannot be a tone change.
    for (const auto& w : tamWidths)
        EXPECT_NEAR(w.threshold, 0.5, 0.03);
    for (const auto& w : plainWidths)
        EXPECT_NEAR(w.threshold, 0.5, 0.03);

    // TAM: at every octave (1×, 2×, 4×, 8×; a TAM level at one texel per pixel) within ±25 %
    // of the width at 1× (measured: within 5 %). Half-way between octaves trilinear filtering
    // blends one level shown minified with the next one shown magnified, which thins the
    // strokes a little (measured: at most 23 % thinner); those steps get ±30 %.
    const double reference = tamWidths[0].meanWidth;
    ASSERT_GT(tamWidths[0].runs, 500u);
    for (size_t step = 0; step < tamWidths.size(); ++step) {
        const double limit = step % 2 == 0 ? kTolerance : 0.30;
        EXPECT_NEAR(tamWidths[step].meanWidth / reference, 1.0, limit)
            << "TAM, zoom step " << step << " of 6 (half octaves)";
    }
    // Plain mipmaps: same strokes, same width at 1×, then they thin out with the object
    // (measured: 30 % thinner at 2×, 45 % at 8×, where they saturate near two pixels).
    EXPECT_NEAR(plainWidths[0].meanWidth, reference, 1e-9);
    double thinnest = reference;
    for (const auto& w : plainWidths)
        thinnest = std::min(thinnest, w.meanWidth);
    EXPECT_LT(thinnest / reference, 1.0 - kTolerance)
        << "plain mipmaps kept the stroke width: the test cannot tell them from a TAM";
}

// The same zoom with field mapping (lapped patches, their strokes along the plane's field,
// which on a flat plane follows +X): rigid, and skinned with the zoom in the joint matrices.
TEST_F(ZoomCoherenceTest, FieldMappingKeepsStrokeWidthRigidAndSkinned) {
    const bake::Tam tam = bakeParallelTam();
    test::SceneRenderer scene(context(), tam);
    ASSERT_TRUE(scene.ok());
    MeshData plane = makePlane(32, kPlaneSize);
    auto rigid = form::buildStrokeMapping(plane);
    ASSERT_TRUE(rigid.ok()) << rigid.error().message;
    plane.jointCount = 1;
    plane.skin.resize(plane.vertices.size());
    auto skinned = form::buildStrokeMapping(plane);
    ASSERT_TRUE(skinned.ok()) << skinned.error().message;
    const MeshId rigidPlane = scene.upload(rigid->mesh), skinnedPlane = scene.upload(skinned->mesh);
    const std::string outDir = test::scratchDir("zoom_coherence");
    for (auto [how, mesh] : {std::pair{PlaneDraw::Field, rigidPlane},
                             std::pair{PlaneDraw::FieldSkinned, skinnedPlane}}) {
        const auto widths = widthsOverZoom(scene, mesh, how, outDir);
        const double reference = widths[0].meanWidth;
        ASSERT_GT(widths[0].runs, 300u) << nameOf(how);
        for (size_t step = 0; step < widths.size(); ++step) {
            EXPECT_NEAR(widths[step].threshold, 0.5, 0.05) << nameOf(how) << " step " << step;
            const double limit = step % 2 == 0 ? kTolerance : 0.30;
            EXPECT_NEAR(widths[step].meanWidth / reference, 1.0, limit)
                << nameOf(how) << ", zoom step " << step << " of 6 (half octaves)";
        }
    }
}

} // namespace
