// Golden images of the renderer (docs/testing.md): 128×128 renders of a representative set of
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
#include <stdexcept>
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
    std::function<void(Material&, FrameParams&, DrawItem&)> configure;
};

std::vector<GoldenCase> goldenCases() {
    using S = Material;
    using F = FrameParams;
    using D = DrawItem;
    auto both = [](S& s) {
        s.lookup = LookupSource::DiffuseAndSpecular;
        s.specularStrength = 0.6f;
        s.specularIndex = 24;
    };
    return {
        // Without hatching: the lookup (diffuse + specular, max over the lights, ambient) as a
        // continuous grey, in the object's and the lights' colours.
        {"no_hatch_knot_three_lights", Shape::Knot, threeColouredLights(),
         [both](S& s, F& f, D& d) {
             both(s);
             s.hatching = false;
             s.showObjectColor = true;
             s.showLightColors = true;
             f.ambientStrength = 0.1f;
             d.objectColor[0] = 0.9f, d.objectColor[1] = 0.6f, d.objectColor[2] = 0.4f;
         }},
        // The three tone evaluations on a specular highlight on a coarse sphere (16 × 8 quads),
        // where per-vertex interpolation differs most from per-fragment evaluation.
        {"coarse_sphere_per_vertex", Shape::CoarseSphere, keyLight(),
         [both](S& s, F&, D&) {
             both(s);
             s.tone = ToneEvaluation::PerVertex;
         }},
        {"coarse_sphere_per_fragment", Shape::CoarseSphere, keyLight(),
         [both](S& s, F&, D&) {
             both(s);
             s.tone = ToneEvaluation::PerFragment;
         }},
        {"coarse_sphere_filtered", Shape::CoarseSphere, keyLight(),
         [both](S& s, F&, D&) {
             both(s);
             s.tone = ToneEvaluation::Filtered;
         }},
        {"torus_lookup_diffuse", Shape::Torus, keyLight(),
         [](S& s, F&, D&) { s.lookup = LookupSource::Diffuse; }},
        {"torus_lookup_specular", Shape::Torus, keyLight(),
         [both](S& s, F& f, D&) {
             f.ambientStrength = 0.3f;
             both(s);
             s.lookup = LookupSource::Specular;
             s.specularStrength = 1.0f;
         }},
        {"torus_lookup_both", Shape::Torus, keyLight(), [both](S& s, F&, D&) { both(s); }},
        {"knot_max_three_lights", Shape::Knot, threeColouredLights(),
         [](S& s, F&, D&) { s.combine = LightCombine::Max; }},
        {"knot_sum_three_lights", Shape::Knot, threeColouredLights(),
         [](S& s, F&, D&) { s.combine = LightCombine::Sum; }},
        {"knot_show_light_colours", Shape::Knot, threeColouredLights(),
         [](S& s, F&, D&) {
             s.combine = LightCombine::Sum;
             s.showLightColors = true;
         }},
        {"sphere_coloured_ink_paper", Shape::Sphere, keyLight(),
         [](S& s, F&, D&) {
             s.hatchForeground[0] = 0.1f, s.hatchForeground[1] = 0.1f, s.hatchForeground[2] = 0.5f;
             s.hatchBackground[0] = 1.0f, s.hatchBackground[1] = 0.95f, s.hatchBackground[2] = 0.8f;
         }},
        {"torus_show_object_colour", Shape::Torus, keyLight(),
         [](S& s, F&, D& d) {
             s.showObjectColor = true;
             d.objectColor[0] = 0.9f, d.objectColor[1] = 0.5f, d.objectColor[2] = 0.3f;
         }},
        {"sphere_object_colour_in_lookup", Shape::Sphere, keyLight(),
         [](S& s, F&, D& d) {
             s.objectColorInLookup = true;
             d.objectColor[0] = 0.6f, d.objectColor[1] = 0.45f, d.objectColor[2] = 0.3f;
         }},
        {"plane_default", Shape::Plane, keyLight(), [](S& s, F&, D&) { s.tiling = 12; }},
        {"plane_tiling", Shape::Plane, keyLight(), [](S& s, F&, D&) { s.tiling = 32; }},
        {"plane_lod_bias", Shape::Plane, keyLight(),
         [](S& s, F&, D&) {
             s.tiling = 12;
             s.lodBias = 1.5f;
         }},
        {"plane_box_filter_switch", Shape::Plane, keyLight(),
         [](S& s, F&, D&) {
             s.tiling = 32;
             s.boxFilterCellSize = 32; // mip 1 and coarser of the 64-texel TAM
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
        RendererDesc msaa;
        msaa.samples = VK_SAMPLE_COUNT_4_BIT;
        msaa_ = std::make_unique<test::SceneRenderer>(test::lavapipeContext(), *tam, msaa);
        ASSERT_TRUE(scene_->ok() && msaa_->ok());
        for (test::SceneRenderer* scene : {scene_.get(), msaa_.get()})
            meshes_ = {scene->upload(makeSphere(48, 24)), scene->upload(makeTorus(64, 24)),
                       scene->upload(makePlane(1)), scene->upload(makeTrefoilKnot(192, 16)),
                       scene->upload(makeSphere(16, 8))}; // the same ids in both
    }
    static void TearDownTestSuite() { // before the context goes away
        scene_.reset();
        msaa_.reset();
    }

    /// Renders case `c` on `scene` (scene_ by default); with `reverseZ`, with depth reversed:
    /// near 1, far 0, cleared to 0 and compared GREATER.
    static test::RgbaImage render(const GoldenCase& c, test::SceneRenderer* scene = nullptr,
                                  bool reverseZ = false) {
        if (!scene)
            scene = scene_.get();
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
        Material material = scene->material();
        material.tiling = 4;
        c.configure(material, frame, item);
        frame.lights = c.lights;
        frame.materials = std::span(&material, 1);
        std::function<void(RenderTarget&)> adjust;
        if (reverseZ) {
            // perspective(…, 0.1, 50) with the depth range reversed.
            const float n = 0.1f, f = 50.0f;
            frame.camera.projection[10] = n / (f - n);
            frame.camera.projection[14] = n * f / (f - n);
            adjust = [](RenderTarget& t) {
                t.clearDepthValue = 0;
                t.depthCompare = VK_COMPARE_OP_GREATER;
            };
        }
        return scene->render(frame, std::span(&item, 1), kSize, kSize, adjust);
    }

    static const GoldenCase& goldenCase(const std::string& name) {
        static const std::vector<GoldenCase> cases = goldenCases();
        for (const GoldenCase& c : cases)
            if (c.name == name)
                return c;
        throw std::runtime_error("no golden case " + name);
    }

    static test::RgbaImage renderCase(const std::string& name) {
        for (const GoldenCase& c : goldenCases())
            if (c.name == name)
                return render(c);
        ADD_FAILURE() << "no golden case " << name;
        return {};
    }

    static std::unique_ptr<test::SceneRenderer> scene_;
    static std::unique_ptr<test::SceneRenderer> msaa_; ///< 4× MSAA targets, resolved
    static std::vector<MeshId> meshes_;
};

std::unique_ptr<test::SceneRenderer> RenderGoldenTest::scene_;
std::unique_ptr<test::SceneRenderer> RenderGoldenTest::msaa_;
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

// Reverse-Z (depth 1 near, 0 far, cleared to 0, compared GREATER) draws the goldens of the
// ordinary depth range, within the goldens' tolerance: cases where the object hides parts of
// itself (the knot, the torus) and the outline pass.
TEST_F(RenderGoldenTest, ReverseZMatchesTheNormalZGoldens) {
    ASSERT_TRUE(scene_ && scene_->ok());
    for (const char* name : {"knot_max_three_lights", "torus_lookup_diffuse",
                             "coarse_sphere_per_fragment", "no_hatch_knot_three_lights"}) {
        const test::RgbaImage image = render(goldenCase(name), nullptr, /*reverseZ=*/true);
        ASSERT_EQ(image.pixels.size(), size_t(kSize) * kSize * 4) << name;
        const auto failure = test::checkGolden(
            name, image, goldenDir(), failureDir() + "/reverse_z", kTolerance, /*update=*/false);
        EXPECT_FALSE(failure) << "reverse-Z: " << *failure;
    }
}

/// Pixels whose red, green and blue are all within `slack` of 0 or of 255.
size_t binaryPixels(const test::RgbaImage& image, int slack) {
    size_t n = 0;
    for (size_t i = 0; i < image.pixels.size(); i += 4) {
        bool binary = true;
        for (size_t c = 0; c < 3; ++c)
            binary = binary && (image.pixels[i + c] <= slack || image.pixels[i + c] >= 255 - slack);
        n += binary;
    }
    return n;
}

// 4× MSAA (RendererDesc::samples, a resolve in the self-begun pass): the golden of the torus;
// inside the silhouette the same pixels as without MSAA (one shading sample per pixel); on the
// silhouette the coverage of four samples, which a solid black torus shows as greys in steps
// of a quarter while the single-sample image is black or white only.
TEST_F(RenderGoldenTest, Msaa4GoldenAntialiasesTheSilhouetteOnly) {
    ASSERT_TRUE(msaa_ && msaa_->ok());
    const GoldenCase& torus = goldenCase("torus_lookup_diffuse");
    const test::RgbaImage single = render(torus);
    const test::RgbaImage msaa = render(torus, msaa_.get());
    ASSERT_EQ(msaa.pixels.size(), size_t(kSize) * kSize * 4);
    const auto failure =
        test::checkGolden("torus_msaa4", msaa, goldenDir(), failureDir(), kTolerance);
    EXPECT_FALSE(failure) << *failure;

    // A solid black torus: the silhouette mask.
    GoldenCase solid = torus;
    solid.lights = {};
    solid.configure = [](Material& m, FrameParams&, DrawItem&) { m.hatching = false; };
    const test::RgbaImage solidSingle = render(solid);
    const test::RgbaImage solidMsaa = render(solid, msaa_.get());
    const size_t pixels = size_t(kSize) * kSize;
    EXPECT_EQ(binaryPixels(solidSingle, 0), pixels) << "one sample: black or white";
    const size_t edge = pixels - binaryPixels(solidMsaa, 8);
    EXPECT_GT(edge, size_t(kSize) * 2) << "the silhouette has intermediate coverage";
    size_t quarterSteps = 0, darkSingle = 0, darkMsaa = 0;
    for (size_t i = 0; i < solidMsaa.pixels.size(); i += 4) {
        const int v = solidMsaa.pixels[i];
        const int step = int(std::lround(v / 63.75));
        quarterSteps += std::abs(v - int(std::lround(step * 63.75))) <= 2;
        darkSingle += 255 - solidSingle.pixels[i];
        darkMsaa += 255 - v;
    }
    EXPECT_EQ(quarterSteps, pixels) << "4 samples: coverage in quarters";
    EXPECT_NEAR(double(darkMsaa) / double(darkSingle), 1.0, 0.02) << "the same area covered";

    // Interior: pixels whose 3×3 neighbourhood is fully covered in both solid images.
    test::RgbaImage interiorSingle = single, interiorMsaa = msaa;
    size_t interior = 0;
    for (uint32_t y = 0; y < kSize; ++y)
        for (uint32_t x = 0; x < kSize; ++x) {
            bool inside = x > 0 && y > 0 && x + 1 < kSize && y + 1 < kSize;
            for (int dy = -1; inside && dy <= 1; ++dy)
                for (int dx = -1; inside && dx <= 1; ++dx)
                    inside = solidSingle.at(x + dx, y + dy, 0) == 0 &&
                             solidMsaa.at(x + dx, y + dy, 0) == 0;
            interior += inside;
            if (!inside)
                for (size_t c = 0; c < 4; ++c) // compared only inside
                    interiorSingle.pixels[(size_t(y) * kSize + x) * 4 + c] =
                        interiorMsaa.pixels[(size_t(y) * kSize + x) * 4 + c] = 255;
        }
    ASSERT_GT(interior, pixels / 5);
    // Where two triangles share a pixel, each is shaded with its own derivatives (its own TAM
    // level) and the resolve averages them, so stroke edges on internal triangle edges may
    // differ a little (measured: 1.3 % of the pixels by more than 8/255): 2 % allowed.
    const auto inside = test::compareImages(interiorSingle, interiorMsaa, {8, 0.02});
    EXPECT_TRUE(inside.passed) << "interior, 4× vs 1×: " << inside.describe();
    // … while the whole images differ on the silhouette.
    EXPECT_GT(test::compareImages(single, msaa, {8, 0}).failingPixels, size_t(kSize));
}

} // namespace
