// Golden images of the renderer (GUIDE §7): 128×128 renders of a representative set of
// shading options on procedural meshes, hatched with a small TAM that the CPU reference baker
// bakes here (exact and deterministic), compared with tests/golden/render/NAME.png.
//
// Tolerance: a pixel fails when a colour channel differs by more than 8/255; an image fails
// when more than 0.5 % of its pixels (82 of 16384) fail. That absorbs last-bit shader
// arithmetic and the odd silhouette pixel, not a changed option or a moved stroke.
// On a failure NAME-actual.png and NAME-diff.png (differences × 8, failing pixels red) are
// written to <build>/test-output/render_golden/ and their paths printed.
// To regenerate after an intended change of the output:
//   HATCH_UPDATE_GOLDEN=1 ./tests/render_golden_test
#include "hatch/bake/baker.hpp"
#include "hatch/mesh.hpp"
#include "scene_renderer.hpp"
#include "test_paths.hpp"
#include "vulkan_fixture.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace {

using namespace hatch;

constexpr uint32_t kSize = 128;
const test::Tolerance kTolerance{8, 0.005};

enum class Shape { Sphere, Torus, Plane, Knot, CoarseSphere };

std::string goldenDir() {
    return test::dataDir() + "/golden/render";
}
std::string failureDir() {
    return test::binaryDir() + "/test-output/render_golden";
}

/// The key light: white, from the upper left in front.
std::vector<Light> keyLight() {
    return {test::directionalLight({0.5f, -0.6f, -1.0f}, 0.7f)};
}

/// Thesis Fig. 6.10–6.13: a light yellow directional light, a green point light on the left
/// and a pink spot light on the right.
std::vector<Light> threeColouredLights() {
    Light sun = test::directionalLight({0.2f, -0.8f, -0.6f}, 0.35f, {1.0f, 1.0f, 0.7f});
    Light point;
    point.type = LightType::Point;
    point.position[0] = -1.3f, point.position[1] = 0.4f, point.position[2] = 1.2f;
    point.color[0] = 0.5f, point.color[1] = 1.0f, point.color[2] = 0.5f;
    point.intensity = 0.6f;
    point.attenuationStart = 0.8f;
    point.range = 3.0f;
    Light spot;
    spot.type = LightType::Spot;
    spot.position[0] = 1.5f, spot.position[1] = 1.0f, spot.position[2] = 1.5f;
    const float length = std::sqrt(1.5f * 1.5f * 2 + 1.0f);
    spot.direction[0] = -1.5f / length, spot.direction[1] = -1.0f / length;
    spot.direction[2] = -1.5f / length;
    spot.color[0] = 1.0f, spot.color[1] = 0.6f, spot.color[2] = 0.8f;
    spot.intensity = 0.7f;
    spot.range = 6.0f;
    spot.spotInnerCos = 0.97f;
    spot.spotOuterCos = 0.9f;
    return {sun, point, spot};
}

struct GoldenCase {
    const char* name;
    Shape shape;
    std::vector<Light> lights;
    std::function<void(Shading&, DrawItem&)> configure;
};

std::vector<GoldenCase> goldenCases() {
    using S = Shading;
    using D = DrawItem;
    auto both = [](S& s) {
        s.lookup = LookupSource::DiffuseAndSpecular;
        s.specularStrength = 0.6f;
        s.specularIndex = 24;
    };
    return {
        {"phong_knot_three_lights", Shape::Knot, threeColouredLights(),
         [both](S& s, D& d) {
             both(s);
             s.plainPhong = true;
             s.ambientStrength = 0.1f;
             d.objectColor[0] = 0.9f, d.objectColor[1] = 0.6f, d.objectColor[2] = 0.4f;
         }},
        // The three tone evaluations on a specular highlight on a coarse sphere (16 × 8 quads),
        // where per-vertex interpolation differs most from per-fragment evaluation.
        {"coarse_sphere_per_vertex", Shape::CoarseSphere, keyLight(),
         [both](S& s, D&) {
             both(s);
             s.tone = ToneEvaluation::PerVertex;
         }},
        {"coarse_sphere_per_fragment", Shape::CoarseSphere, keyLight(),
         [both](S& s, D&) {
             both(s);
             s.tone = ToneEvaluation::PerFragment;
         }},
        {"coarse_sphere_filtered", Shape::CoarseSphere, keyLight(),
         [both](S& s, D&) {
             both(s);
             s.tone = ToneEvaluation::Filtered;
         }},
        {"torus_lookup_diffuse", Shape::Torus, keyLight(),
         [](S& s, D&) { s.lookup = LookupSource::Diffuse; }},
        {"torus_lookup_specular", Shape::Torus, keyLight(),
         [both](S& s, D&) {
             both(s);
             s.lookup = LookupSource::Specular;
             s.specularStrength = 1.0f;
             s.ambientStrength = 0.3f;
         }},
        {"torus_lookup_both", Shape::Torus, keyLight(), [both](S& s, D&) { both(s); }},
        {"knot_max_three_lights", Shape::Knot, threeColouredLights(),
         [](S& s, D&) { s.combine = LightCombine::Max; }},
        {"knot_sum_three_lights", Shape::Knot, threeColouredLights(),
         [](S& s, D&) { s.combine = LightCombine::Sum; }},
        {"knot_show_light_colours", Shape::Knot, threeColouredLights(),
         [](S& s, D&) {
             s.combine = LightCombine::Sum;
             s.showLightColors = true;
         }},
        {"sphere_coloured_ink_paper", Shape::Sphere, keyLight(),
         [](S& s, D&) {
             s.hatchForeground[0] = 0.1f, s.hatchForeground[1] = 0.1f, s.hatchForeground[2] = 0.5f;
             s.hatchBackground[0] = 1.0f, s.hatchBackground[1] = 0.95f, s.hatchBackground[2] = 0.8f;
         }},
        {"torus_show_object_colour", Shape::Torus, keyLight(),
         [](S& s, D& d) {
             s.showObjectColor = true;
             d.objectColor[0] = 0.9f, d.objectColor[1] = 0.5f, d.objectColor[2] = 0.3f;
         }},
        {"sphere_object_colour_in_lookup", Shape::Sphere, keyLight(),
         [](S& s, D& d) {
             s.objectColorInLookup = true;
             d.objectColor[0] = 0.6f, d.objectColor[1] = 0.45f, d.objectColor[2] = 0.3f;
         }},
        {"plane_default", Shape::Plane, keyLight(), [](S& s, D&) { s.tiling = 12; }},
        {"plane_tiling", Shape::Plane, keyLight(), [](S& s, D&) { s.tiling = 32; }},
        {"plane_lod_bias", Shape::Plane, keyLight(),
         [](S& s, D&) {
             s.tiling = 12;
             s.lodBias = 1.5f;
         }},
        {"plane_box_filter_switch", Shape::Plane, keyLight(),
         [](S& s, D&) {
             s.tiling = 32;
             s.boxFilterLevel = 1;
         }},
    };
}

class RenderGoldenTest : public test::VulkanTest {
protected:
    static void SetUpTestSuite() {
        bake::TamSpec spec = test::smallSpec(bake::HatchStyle::Cross90);
        spec.candidates = spec.candidatesDark = 32;
        auto tam = bake::bakeCpu(spec, bake::builtinPenProfile());
        ASSERT_TRUE(tam.ok()) << tam.error().message;
        scene_ = std::make_unique<test::SceneRenderer>(test::lavapipeContext(), *tam);
        ASSERT_TRUE(scene_->ok());
        meshes_ = {scene_->upload(makeSphere(48, 24)), scene_->upload(makeTorus(64, 24)),
                   scene_->upload(makePlane(1)), scene_->upload(makeTrefoilKnot(192, 16)),
                   scene_->upload(makeSphere(16, 8))};
    }
    static void TearDownTestSuite() { scene_.reset(); } // before the context goes away

    static test::RgbaImage render(const GoldenCase& c) {
        FrameParams frame;
        DrawItem item;
        item.mesh = meshes_[size_t(c.shape)];
        switch (c.shape) {
        case Shape::Sphere:
        case Shape::CoarseSphere:
            frame.camera = cameraAt({0, 0, 3}, 1.0f);
            break;
        case Shape::Torus:
            frame.camera = cameraAt({0, 1.6f, 2.2f}, 1.0f);
            break;
        case Shape::Knot:
            frame.camera = cameraAt({0, 0.3f, 2.6f}, 1.0f);
            break;
        case Shape::Plane: // a floor seen at a grazing angle: many mip levels on screen
            frame.camera = test::cameraLookingAt({0, 0.5f, 1.4f}, {0, 0, -0.4f}, {0, 1, 0});
            item.model[0] = item.model[10] = 4; // 8 × 8 units: it fills the view
            break;
        }
        frame.shading.tiling = 4;
        c.configure(frame.shading, item);
        frame.lights = c.lights;
        return scene_->render(frame, item, kSize, kSize);
    }

    static test::RgbaImage renderCase(const std::string& name) {
        for (const GoldenCase& c : goldenCases())
            if (c.name == name)
                return render(c);
        ADD_FAILURE() << "no golden case " << name;
        return {};
    }

    static std::unique_ptr<test::SceneRenderer> scene_;
    static std::vector<MeshId> meshes_;
};

std::unique_ptr<test::SceneRenderer> RenderGoldenTest::scene_;
std::vector<MeshId> RenderGoldenTest::meshes_;

TEST_F(RenderGoldenTest, MatchesGoldenImages) {
    ASSERT_TRUE(scene_ && scene_->ok());
    for (const GoldenCase& c : goldenCases()) {
        const test::RgbaImage image = render(c);
        ASSERT_EQ(image.pixels.size(), size_t(kSize) * kSize * 4) << c.name;
        const auto failure =
            test::checkGolden(c.name, image, goldenDir(), failureDir(), kTolerance);
        EXPECT_FALSE(failure) << *failure;
    }
}

// The comparison must be able to fail: perturbations a real regression would cause are
// rejected, and last-bit noise is not.
TEST_F(RenderGoldenTest, ComparatorRejectsPerturbedImages) {
    ASSERT_TRUE(scene_ && scene_->ok());
    const test::RgbaImage image = renderCase("coarse_sphere_per_fragment");

    test::RgbaImage noisy = image; // ±3 on every channel: accepted
    for (size_t i = 0; i < noisy.pixels.size(); ++i)
        if (i % 4 != 3)
            noisy.pixels[i] = uint8_t(std::clamp(int(noisy.pixels[i]) + (i % 2 ? 3 : -3), 0, 255));
    EXPECT_TRUE(test::compareImages(image, noisy, kTolerance).passed);

    test::RgbaImage blotched = image; // a 12×12 block (0.9 % of the pixels) flipped
    for (uint32_t y = 58; y < 70; ++y)
        for (uint32_t x = 58; x < 70; ++x)
            for (uint32_t ch = 0; ch < 3; ++ch) {
                uint8_t& v = blotched.pixels[(size_t(y) * kSize + x) * 4 + ch];
                v = v < 128 ? 255 : 0; // ink to paper, paper to ink
            }
    const auto blotchedResult = test::compareImages(image, blotched, kTolerance);
    EXPECT_FALSE(blotchedResult.passed) << blotchedResult.describe();

    // Another option, same scene: per-vertex instead of per-fragment tone.
    const auto perVertex =
        test::compareImages(image, renderCase("coarse_sphere_per_vertex"), kTolerance);
    EXPECT_FALSE(perVertex.passed) << perVertex.describe();

    test::RgbaImage cropped{kSize, kSize - 1, {}};
    cropped.pixels.assign(image.pixels.begin(), image.pixels.end() - kSize * 4);
    EXPECT_FALSE(test::compareImages(image, cropped, kTolerance).passed);

    // And checkGolden reports the failure with -actual and -diff files.
    const std::string dir = test::scratchDir("render_golden_self_test");
    ASSERT_FALSE(test::checkGolden("probe", image, dir, dir, kTolerance, /*update=*/true));
    const auto failure = test::checkGolden("probe", blotched, dir, dir, kTolerance, false);
    ASSERT_TRUE(failure);
    EXPECT_NE(failure->find(dir + "/probe-actual.png"), std::string::npos) << *failure;
    EXPECT_NE(failure->find(dir + "/probe-diff.png"), std::string::npos) << *failure;
    const auto diff = test::readPng(dir + "/probe-diff.png");
    ASSERT_TRUE(diff);
    EXPECT_EQ(diff->at(60, 60, 0), 255); // failing pixels are red
    EXPECT_EQ(diff->at(60, 60, 1), 0);
    EXPECT_FALSE(test::checkGolden("probe", noisy, dir, dir, kTolerance, false));
}

} // namespace
