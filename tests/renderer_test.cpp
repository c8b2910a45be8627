// The hatching renderer on lavapipe, under validation: it records into the caller's command
// buffer, and its shading obeys the properties of GUIDE §5 / thesis ch. 5.
#include "hatch/bake/baker.hpp"
#include "hatch/mesh.hpp"
#include "hatch/offscreen.hpp"
#include "hatch/renderer.hpp"
#include "renderer_fixture.hpp"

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
    std::vector<uint8_t> renderSphere(const Shading& shading, std::vector<Light> lights,
                                      float objectGrey = 1.0f) {
        DrawItem item;
        item.mesh = sphere_;
        item.objectColor[0] = item.objectColor[1] = item.objectColor[2] = objectGrey;
        return render(shading, lights, std::span(&item, 1));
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
    Shading maxShading, sumShading;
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
    Shading shading;
    shading.objectColorInLookup = true;
    const double white = sphereDarkness(renderSphere(shading, {frontLight(0.8f)}, 1.0f));
    const double grey = sphereDarkness(renderSphere(shading, {frontLight(0.8f)}, 0.5f));
    EXPECT_GT(grey, white + 0.05);
}

TEST_F(RendererTest, ColouredHatchFormula) {
    Shading shading;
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

TEST_F(RendererTest, PlainPhongIsSmoothAndHatchingIsNot) {
    Shading hatching;
    hatching.tiling = 4; // strokes at about their baked size on screen
    Shading phong = hatching;
    phong.plainPhong = true;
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
    Shading tamOnly;
    tamOnly.tiling = 8; // minified: the sampler picks coarse mips
    Shading boxed = tamOnly;
    boxed.boxFilterLevel = 0; // box-filtered levels everywhere
    const auto a = renderSphere(tamOnly, {frontLight(0.5f)});
    const auto b = renderSphere(boxed, {frontLight(0.5f)});
    size_t differing = 0;
    for (size_t i = 0; i < a.size(); i += 4)
        differing += a[i] != b[i];
    EXPECT_GT(differing, a.size() / 4 / 20) << "switch level had no visible effect";
    // The same tone either way: box filtering keeps the mean.
    EXPECT_NEAR(sphereDarkness(a), sphereDarkness(b), 0.05);
}

TEST_F(RendererTest, ToneEvaluationModesAllRender) {
    Shading shading;
    shading.tiling = 4;
    shading.specularStrength = 0.8f;
    shading.lookup = LookupSource::DiffuseAndSpecular;
    std::vector<double> darkness;
    std::vector<std::vector<uint8_t>> images;
    for (ToneEvaluation mode :
         {ToneEvaluation::PerVertex, ToneEvaluation::PerFragment, ToneEvaluation::Filtered}) {
        shading.tone = mode;
        images.push_back(renderSphere(shading, {frontLight(0.6f)}));
        darkness.push_back(sphereDarkness(images.back()));
    }
    EXPECT_NE(images[0], images[1]); // per-vertex interpolates the lookup
    for (double d : darkness)        // but all modes render the same overall tone
        EXPECT_NEAR(d, darkness[1], 0.05);
}

TEST_F(RendererTest, BadInputIsAnErrorNotACrash) {
    MeshData broken = makeSphere(8, 4);
    broken.indices.push_back(999999);
    EXPECT_FALSE(renderer_->uploadMesh(broken).ok());
    EXPECT_FALSE(renderer_->setTam({64, 6, 3, tam_.texels}).ok()); // not a full mip chain
    std::vector<Light> tooMany(kMaxLights + 1, frontLight(1));
    FrameParams frame;
    frame.lights = tooMany;
    auto pixels = offscreen_->render([&](VkCommandBuffer cmd) {
        EXPECT_FALSE(renderer_->draw(cmd, offscreen_->target(), frame, {}).ok());
    });
    EXPECT_TRUE(pixels.ok());
}

} // namespace
