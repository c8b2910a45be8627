// The hatching renderer on lavapipe, under validation: it records into the caller's command
// buffer, and its shading obeys the properties of docs/rendering.md / thesis ch. 5.
#include "hatch/bake/baker.hpp"
#include "hatch/mesh.hpp"
#include "hatch/offscreen.hpp"
#include "hatch/renderer.hpp"
#include "renderer_fixture.hpp"
#include "scene_renderer.hpp"

#include <cmath>
#include <numeric>

namespace {

using namespace hatch;

class RendererTest : public test::RendererFixture {
protected:
    void SetUp() override {
        test::RendererFixture::SetUp();
        if (HasFatalFailure())
            return;
        auto sphere = renderer_->uploadMesh(makeSphere(48, 24));
        ASSERT_TRUE(sphere.ok()) << sphere.error().message;
        sphere_ = *sphere;
    }

    /// Renders the sphere lit by `lights` from a camera on +Z.
    std::vector<uint8_t> renderSphere(const Material& material, std::vector<Light> lights,
                                      float objectGrey = 1.0f) {
        DrawItem item;
        item.mesh = sphere_;
        item.objectColor[0] = item.objectColor[1] = item.objectColor[2] = objectGrey;
        return render(material, lights, std::span(&item, 1));
    }

    /// Mean darkness (1 - red/255) over the disc of the sphere.
    static double sphereDarkness(const std::vector<uint8_t>& rgba) {
        double sum = 0;
        int n = 0;
        for (uint32_t y = 0; y < kSize; ++y)
            for (uint32_t x = 0; x < kSize; ++x) {
                const double dx = (x + 0.5) / kSize - 0.5, dy = (y + 0.5) / kSize - 0.5;
                if (dx * dx + dy * dy > 0.3 * 0.3) // well inside the silhouette
                    continue;
                sum += 1.0 - rgba[(size_t(y) * kSize + x) * 4] / 255.0;
                ++n;
            }
        return sum / n;
    }

    MeshId sphere_ = 0;
};

TEST_F(RendererTest, DarkerWithLessLightWithoutJumps) {
    std::vector<double> darkness;
    for (int i = 0; i <= 12; ++i)
        darkness.push_back(sphereDarkness(renderSphere({}, {frontLight(float(i) / 10.0f)})));
    for (size_t i = 1; i < darkness.size(); ++i) {
        EXPECT_LE(darkness[i], darkness[i - 1] + 1e-3) << "more light made it darker at " << i;
        EXPECT_LT(darkness[i - 1] - darkness[i], 0.2) << "jump at step " << i;
    }
    EXPECT_GT(darkness.front(), 0.5); // no light: the darkest tones
    EXPECT_LT(darkness.back(), 0.05); // beyond full light: white paper
}

TEST_F(RendererTest, PureWhiteAtFullLight) {
    const auto rgba = renderSphere({}, {frontLight(4.0f)});
    // The centre of the sphere faces the light: lookup >= 1, the brightest interval, white.
    for (uint32_t y = kSize / 2 - 4; y < kSize / 2 + 4; ++y)
        for (uint32_t x = kSize / 2 - 4; x < kSize / 2 + 4; ++x)
            ASSERT_EQ(rgba[(size_t(y) * kSize + x) * 4], 255) << x << ", " << y;
}

TEST_F(RendererTest, MaxAndSumAcrossLights) {
    Material maxShading, sumShading;
    sumShading.combine = LightCombine::Sum;
    const std::vector<Light> two = {frontLight(0.3f), frontLight(0.3f)};
    const double maxDark = sphereDarkness(renderSphere(maxShading, two));
    const double sumDark = sphereDarkness(renderSphere(sumShading, two));
    const double oneDark = sphereDarkness(renderSphere(maxShading, {frontLight(0.3f)}));
    const double doubleDark = sphereDarkness(renderSphere(maxShading, {frontLight(0.6f)}));
    EXPECT_NEAR(maxDark, oneDark, 1e-3);    // max of two equal lights = one of them
    EXPECT_NEAR(sumDark, doubleDark, 1e-3); // sum of two = one of twice the intensity
    EXPECT_GT(maxDark, sumDark + 0.05);
}

TEST_F(RendererTest, ObjectColourDarkensTheLookup) {
    Material shading;
    shading.objectColorInLookup = true;
    const double white = sphereDarkness(renderSphere(shading, {frontLight(0.8f)}, 1.0f));
    const double grey = sphereDarkness(renderSphere(shading, {frontLight(0.8f)}, 0.5f));
    EXPECT_GT(grey, white + 0.05);
}

TEST_F(RendererTest, ColouredHatchFormula) {
    Material shading;
    shading.hatchForeground[0] = 1; // red ink
    shading.hatchForeground[1] = 0;
    shading.hatchForeground[2] = 0;
    shading.hatchBackground[0] = 0; // blue paper
    shading.hatchBackground[1] = 0;
    shading.hatchBackground[2] = 1;
    const auto rgba = renderSphere(shading, {frontLight(0.5f)});
    // hatch = h·bg + (1 − h)·fg: red + blue = 255 wherever the sphere is drawn, green 0.
    const size_t centre = (size_t(kSize / 2) * kSize + kSize / 2) * 4;
    for (size_t i = centre - 40; i < centre + 40; i += 4) {
        EXPECT_NEAR(int(rgba[i]) + int(rgba[i + 2]), 255, 2);
        EXPECT_EQ(rgba[i + 1], 0);
    }
}

TEST_F(RendererTest, NoHatchIsSmoothAndHatchingIsNot) {
    Material hatching;
    hatching.tiling = 4; // strokes at about their baked size on screen
    Material phong = hatching;
    phong.hatching = false;
    const auto smooth = renderSphere(phong, {frontLight(0.5f)});
    const auto hatched = renderSphere(hatching, {frontLight(0.5f)});
    auto roughness = [](const std::vector<uint8_t>& rgba) {
        double sum = 0;
        for (uint32_t y = kSize / 2 - 10; y < kSize / 2 + 10; ++y)
            for (uint32_t x = kSize / 2 - 10; x < kSize / 2 + 10; ++x) {
                const int here = rgba[(size_t(y) * kSize + x) * 4];
                sum += std::abs(here - int(rgba[(size_t(y) * kSize + x + 1) * 4])) +
                       std::abs(here - int(rgba[(size_t(y + 1) * kSize + x) * 4]));
            }
        return sum / 400.0;
    };
    EXPECT_LT(roughness(smooth), 3.0);
    EXPECT_GT(roughness(hatched), 10.0);
}

TEST_F(RendererTest, SwitchLevelSelectsBoxFilteredMips) {
    Material tamOnly;
    tamOnly.tiling = 8; // minified: the sampler picks coarse mips
    Material boxed = tamOnly;
    boxed.boxFilterCellSize = tam_.finestSize; // box-filtered levels everywhere
    const auto a = renderSphere(tamOnly, {frontLight(0.5f)});
    const auto b = renderSphere(boxed, {frontLight(0.5f)});
    size_t differing = 0;
    for (size_t i = 0; i < a.size(); i += 4)
        differing += a[i] != b[i];
    EXPECT_GT(differing, a.size() / 4 / 20) << "switch level had no visible effect";
    // The same tone either way: box filtering keeps the mean.
    EXPECT_NEAR(sphereDarkness(a), sphereDarkness(b), 0.05);
}

// boxFilterCellSize with a hard switch vs a crossfade (thesis §6.2.5), on a floor seen at a
// grazing angle, where the mip level grows steadily up the image. With cells of 16 and smaller
// replaced (mip 2 of this 64-texel TAM), a hard switch shows at every pixel either the TAM
// (as with no replacement) or the box-filtered mips (as with every level replaced), never a
// mix; the crossfade mixes the two over the level above (mip 1 to 2), so a band of pixels
// lies strictly between them.
TEST_F(RendererTest, BoxFilterHardSwitchAndCrossfadeDiffer) {
    auto plane = renderer_->uploadMesh(makePlane(1));
    ASSERT_TRUE(plane.ok()) << plane.error().message;
    DrawItem item;
    item.mesh = *plane;
    item.model[0] = item.model[10] = 4; // 8 × 8 units
    const Light fromAbove = [] {
        Light l;
        l.direction[0] = 0;
        l.direction[1] = -1;
        l.direction[2] = 0;
        l.intensity = 0.45f; // a mid tone on the whole floor
        return l;
    }();
    auto renderWith = [&](uint32_t cellSize, BoxFilterTransition transition) {
        Material m = material();
        m.tiling = 24;
        m.boxFilterCellSize = cellSize;
        m.boxFilterTransition = transition;
        FrameParams frame;
        frame.camera = test::cameraLookingAt({0, 0.5f, 1.4f}, {0, 0, -0.4f}, {0, 1, 0});
        frame.lights = std::span(&fromAbove, 1);
        frame.materials = std::span(&m, 1);
        return renderFrame(frame, std::span(&item, 1));
    };
    const auto tamOnly = renderWith(0, BoxFilterTransition::Crossfade);
    const auto allBoxed = renderWith(tam_.finestSize, BoxFilterTransition::Hard);
    const auto hard = renderWith(16, BoxFilterTransition::Hard);
    const auto crossfade = renderWith(16, BoxFilterTransition::Crossfade);
    saveForInspection("box_hard", hard);
    saveForInspection("box_crossfade", crossfade);
    constexpr int kSlack = 2;
    auto between = [&](const std::vector<uint8_t>& img, size_t i) { // strictly between
        const int a = tamOnly[i], b = allBoxed[i], v = img[i];
        return std::abs(v - a) > kSlack && std::abs(v - b) > kSlack;
    };
    size_t hardMixed = 0, crossMixed = 0, hardIsTam = 0, hardIsBox = 0, hardVsCross = 0,
           tamVsBox = 0;
    for (size_t i = 0; i < hard.size(); i += 4) {
        hardMixed += between(hard, i);
        crossMixed += between(crossfade, i);
        const bool differs = std::abs(int(tamOnly[i]) - int(allBoxed[i])) > kSlack;
        tamVsBox += differs;
        if (differs) {
            hardIsTam += std::abs(int(hard[i]) - int(tamOnly[i])) <= kSlack;
            hardIsBox += std::abs(int(hard[i]) - int(allBoxed[i])) <= kSlack;
        }
        hardVsCross += std::abs(int(hard[i]) - int(crossfade[i])) > kSlack;
    }
    const size_t pixels = hard.size() / 4;
    ASSERT_GT(tamVsBox, pixels / 10) << "the TAM and its box-filtered mips must differ here";
    EXPECT_LE(hardMixed, pixels / 500) << "a hard switch never mixes the two";
    EXPECT_GT(crossMixed, pixels / 50) << "the crossfade mixes them over one mip level";
    EXPECT_GT(hardIsTam, tamVsBox / 10) << "near the camera the hard switch keeps the TAM";
    EXPECT_GT(hardIsBox, tamVsBox / 10) << "far away it shows the box-filtered mips";
    EXPECT_GT(hardVsCross, pixels / 50);
}

TEST_F(RendererTest, ToneEvaluationModesAllRender) {
    Material shading;
    shading.tiling = 4;
    shading.specularStrength = 0.8f;
    shading.lookup = LookupSource::DiffuseAndSpecular;
    std::vector<double> darkness;
    std::vector<std::vector<uint8_t>> images;
    for (ToneEvaluation mode : {ToneEvaluation::PerVertex, ToneEvaluation::PerFragment,
                                ToneEvaluation::Filtered, ToneEvaluation::InterpolatedLookup}) {
        shading.tone = mode;
        images.push_back(renderSphere(shading, {frontLight(0.6f)}));
        darkness.push_back(sphereDarkness(images.back()));
    }
    EXPECT_NE(images[0], images[1]); // per-vertex blends the vertices' tones
    EXPECT_NE(images[3], images[1]); // interpolated lookup: per-vertex lighting
    EXPECT_NE(images[3], images[0]); // … which is not Praun's blend
    for (double d : darkness)        // but all modes render the same overall tone
        EXPECT_NEAR(d, darkness[1], 0.05);
}

TEST_F(RendererTest, BadInputIsAnErrorNotACrash) {
    MeshData broken = makeSphere(8, 4);
    broken.indices.push_back(999999);
    EXPECT_FALSE(renderer_->uploadMesh(broken).ok());
    EXPECT_FALSE(renderer_->createTam({64, 6, 3, tam_.texels}).ok()); // not a full mip chain
    EXPECT_FALSE(renderer_->updateTam(tamId_, {64, 6, 3, tam_.texels}).ok());
    EXPECT_EQ(renderer_->stats().retiredPending, 0u) << "a failed update retires nothing";
    std::vector<Light> tooMany(kMaxLights + 1, frontLight(1));
    FrameParams frame;
    frame.lights = tooMany;
    frame.frameIndex = nextFrame();
    auto pixels = offscreen_->render([&](VkCommandBuffer cmd) {
        EXPECT_FALSE(renderer_->draw(cmd, offscreen_->target(), frame, {}).ok());
    });
    EXPECT_TRUE(pixels.ok());
}

} // namespace
