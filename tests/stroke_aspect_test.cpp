// Strokes along and across the UV directions of the built-in sphere and torus come out the
// same width on screen (issue 8): their UVs have about square texels and the TAM is sampled
// with anisotropic filtering (RendererDesc::maxAnisotropy 16). Measured with parallel-hatching
// TAMs whose strokes run along u (horizontal on screen here) or along v (vertical), at one
// tone everywhere (no lights: the ambient term alone selects the middle tone).
#include "hatch/bake/baker.hpp"
#include "hatch/mesh.hpp"
#include "scene_renderer.hpp"
#include "stroke_width.hpp"
#include "test_paths.hpp"
#include "vulkan_fixture.hpp"

#include <cstdio>
#include <string>

namespace {

using namespace hatch;

constexpr uint32_t kImage = 128;

/// Three linear tones of parallel 2 px strokes at `angle` degrees (0: along u, 90: along v).
bake::Tam parallelTam(double angle) {
    bake::TamSpec spec;
    spec.finestSize = 64;
    spec.levelCount = 3;
    spec.toneCount = 3;
    spec.toneCurve = bake::ToneCurve::Linear;
    spec.style = bake::HatchStyle::Parallel;
    spec.baseAngle = angle;
    spec.jitterDegrees = 0;
    spec.strokeWidth = 2.0;
    spec.candidates = spec.candidatesDark = 24;
    auto tam = bake::bakeCpu(spec, bake::builtinPenProfile());
    EXPECT_TRUE(tam.ok()) << (tam ? "" : tam.error().message);
    return tam ? std::move(*tam) : bake::Tam{};
}

class StrokeAspectTest : public test::VulkanTest {
protected:
    struct View {
        Camera camera;
        float tiling;
        test::PixelRect region; ///< where u runs along image rows and v down the columns
    };

    /// The mean stroke width of the u-strokes and the v-strokes of `mesh` seen from `view`.
    std::pair<test::StrokeWidth, test::StrokeWidth> widths(const MeshData& mesh, const View& view,
                                                           const std::string& name) {
        RendererDesc desc;
        desc.maxAnisotropy = 16;
        test::SceneRenderer alongU(context(), alongU_, desc), alongV(context(), alongV_, desc);
        EXPECT_TRUE(alongU.ok() && alongV.ok());
        FrameParams frame;
        frame.camera = view.camera;
        frame.ambientStrength = 0.25f; // u = (1 − 0.25)(3 + 1) − 1 = 2: tone 1 alone
        DrawItem item;
        Material material;
        material.tiling = view.tiling;
        item.mesh = alongU.upload(mesh);
        const test::RgbaImage u = alongU.render(frame, material, item, kImage, kImage);
        item.mesh = alongV.upload(mesh);
        const test::RgbaImage v = alongV.render(frame, material, item, kImage, kImage);
        const std::string dir = test::scratchDir("stroke_aspect_" + name);
        test::writePng(u, dir + "/along_u.png");
        test::writePng(v, dir + "/along_v.png");
        return {test::measureStrokeWidth(u, test::StrokeDirection::Horizontal, view.region),
                test::measureStrokeWidth(v, test::StrokeDirection::Vertical, view.region)};
    }

    void expectSameWidth(const MeshData& mesh, const View& view, const std::string& name) {
        ASSERT_TRUE(context().hasAnisotropy()) << "lavapipe has samplerAnisotropy";
        const auto [u, v] = widths(mesh, view, name);
        std::printf("%s: strokes along u %.2f px (%zu runs), along v %.2f px (%zu runs)\n",
                    name.c_str(), u.meanWidth, u.runs, v.meanWidth, v.runs);
        ASSERT_GT(u.runs, 40u) << name;
        ASSERT_GT(v.runs, 40u) << name;
        EXPECT_NEAR(u.meanWidth / v.meanWidth, 1.0, 0.25) << name;
    }

    static void SetUpTestSuite() {
        alongU_ = parallelTam(0);
        alongV_ = parallelTam(90);
    }

    static bake::Tam alongU_, alongV_;
};

bake::Tam StrokeAspectTest::alongU_;
bake::Tam StrokeAspectTest::alongV_;

// The sphere from the front: around the equator u runs left to right, v upwards.
TEST_F(StrokeAspectTest, SphereStrokesAlongAndAcrossHaveTheSameWidth) {
    View view;
    view.camera = cameraAt({0, 0, 2.6f}, 1.0f);
    view.tiling = 3;
    view.region = {kImage / 2 - 24, kImage / 2 - 16, 48, 32};
    expectSameWidth(makeSphere(64, 32), view, "sphere");
}

// The torus from above: on the top of the tube at the front u runs along the core (left to
// right), v across the tube (down the image).
TEST_F(StrokeAspectTest, TorusStrokesAlongAndAcrossHaveTheSameWidth) {
    View view;
    view.camera = test::cameraLookingAt({0, 2.0f, 0.7f}, {0, 0, 0.7f}, {0, 0, -1});
    view.tiling = 2.5f;
    view.region = {kImage / 2 - 22, kImage / 2 - 9, 44, 18};
    expectSameWidth(makeTorus(96, 48), view, "torus");
}

} // namespace
