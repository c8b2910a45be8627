// Column skipping (thesis §6.5.1) and the filtered tone mode, measured on the scene of the
// figure in docs/rendering.md (tools/figures/column_skipping_scene.hpp: a corrugated sheet
// lit at a grazing angle, where the lookup crosses several TAM columns per pixel).
//
// The measure: the error of each mode against a supersampled reference. The reference is
// the per-fragment rendering at 4× the resolution with the LOD bias raised by 2, so that it
// samples the same TAM levels, box-filtered down 4×: the average over each pixel of 16
// per-fragment samples, each within one column of its neighbours. Per-fragment tone at 1×
// picks one column per pixel where the pixel spans several, which is aliasing of the tone;
// the filtered mode blends the columns the pixel spans and should land much closer. The
// error is the RMS difference of darkness over the pixels where the tone coordinate changes
// by more than one column to the next pixel (from a no-hatch rendering, which shows the lookup).
#include "../tools/figures/column_skipping_scene.hpp"
#include "hatch/bake/baker.hpp"
#include "scene_renderer.hpp"
#include "test_paths.hpp"
#include "vulkan_fixture.hpp"

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace {

using namespace hatch;

constexpr uint32_t kSize = 256;      // as in the figure
constexpr uint32_t kSupersample = 4; // the reference: 4 × 4 samples per pixel
/// Filtered must cut the per-fragment error in the steep region by at least this factor.
/// Measured on lavapipe: 1.56× (0.0613 → 0.0394). Part of every mode's error is the same
/// for all of them (the reference also averages the strokes' texture over 16 samples, which
/// blurs them a little), so the factor understates the tone error that filtering removes.
constexpr double kRequiredImprovement = 1.3;

test::RgbaImage boxDownsample(const test::RgbaImage& big, uint32_t factor) {
    test::RgbaImage out{big.width / factor, big.height / factor, {}};
    out.pixels.resize(size_t(out.width) * out.height * 4);
    const uint32_t n = factor * factor;
    for (uint32_t y = 0; y < out.height; ++y)
        for (uint32_t x = 0; x < out.width; ++x)
            for (uint32_t c = 0; c < 4; ++c) {
                uint32_t sum = 0;
                for (uint32_t j = 0; j < factor; ++j)
                    for (uint32_t i = 0; i < factor; ++i)
                        sum += big.at(x * factor + i, y * factor + j, c);
                out.pixels[(size_t(y) * out.width + x) * 4 + c] = uint8_t((sum + n / 2) / n);
            }
    return out;
}

/// Pixels where the tone coordinate u = (1 − lookup)(T + 1) − 1 changes by more than one
/// column to the right or downwards neighbour (|Δx u| + |Δy u|, like fwidth), and u is in
/// the hatched range. `lookup` is a plain-Phong rendering whose red channel is the lookup.
std::vector<bool> steepRegion(const test::RgbaImage& lookup, uint32_t tones) {
    auto u = [&](uint32_t x, uint32_t y) {
        return (1.0 - lookup.at(x, y, 0) / 255.0) * (tones + 1.0) - 1.0;
    };
    std::vector<bool> mask(size_t(lookup.width) * lookup.height, false);
    for (uint32_t y = 0; y + 1 < lookup.height; ++y)
        for (uint32_t x = 0; x + 1 < lookup.width; ++x) {
            const double span = std::abs(u(x + 1, y) - u(x, y)) + std::abs(u(x, y + 1) - u(x, y));
            mask[size_t(y) * lookup.width + x] = span > 1.0 && u(x, y) > 0.0;
        }
    return mask;
}

double rmsDarknessError(const test::RgbaImage& a, const test::RgbaImage& b,
                        const std::vector<bool>& mask) {
    double sum = 0;
    size_t n = 0;
    for (uint32_t y = 0; y < a.height; ++y)
        for (uint32_t x = 0; x < a.width; ++x)
            if (mask[size_t(y) * a.width + x]) {
                const double d = a.darkness(x, y) - b.darkness(x, y);
                sum += d * d;
                ++n;
            }
    return n ? std::sqrt(sum / double(n)) : 0.0;
}

class ColumnSkippingTest : public test::VulkanTest {};

TEST_F(ColumnSkippingTest, FilteredToneIsCloserToSupersampledThanPerFragment) {
    const bake::TamSpec spec = figures::columnSkippingTamSpec();
    auto tam = bake::bakeCpu(spec, bake::builtinPenProfile());
    ASSERT_TRUE(tam.ok()) << tam.error().message;
    test::SceneRenderer scene(context(), *tam);
    ASSERT_TRUE(scene.ok());
    DrawItem item;
    item.mesh = scene.upload(figures::makeRidgedPlane());
    const std::vector<Light> lights = figures::columnSkippingLights();
    const std::string outDir = test::scratchDir("column_skipping");

    // Without hatching the image is the lookup value (white object, white light, no ambient).
    Material noHatch = figures::columnSkippingMaterial(ToneEvaluation::PerFragment);
    noHatch.hatching = false;
    const FrameParams frame = figures::columnSkippingFrame({}, lights);
    const std::vector<bool> steep =
        steepRegion(scene.render(frame, noHatch, item, kSize, kSize), 16);
    size_t steepPixels = 0;
    for (bool s : steep)
        steepPixels += s;
    std::printf("steep region: %zu of %u pixels\n", steepPixels, kSize * kSize);
    ASSERT_GT(steepPixels, size_t(kSize) * kSize / 5) << "the scene must have steep tone";

    Material reference = figures::columnSkippingMaterial(ToneEvaluation::PerFragment);
    reference.lodBias = std::log2(float(kSupersample)); // same TAM levels at 4×
    const test::RgbaImage truth = boxDownsample(
        scene.render(frame, reference, item, kSize * kSupersample, kSize * kSupersample),
        kSupersample);
    test::writePng(truth, outDir + "/reference.png");

    const std::vector<bool> everywhere(size_t(kSize) * kSize, true);
    double errors[3] = {};
    const char* names[3] = {"per-vertex", "per-fragment", "filtered"};
    for (uint32_t m = 0; m < 3; ++m) {
        const Material material = figures::columnSkippingMaterial(ToneEvaluation(m));
        const test::RgbaImage image = scene.render(frame, material, item, kSize, kSize);
        errors[m] = rmsDarknessError(image, truth, steep);
        std::printf("%-12s RMS darkness error vs supersampled: %.4f in the steep region, %.4f "
                    "overall\n",
                    names[m], errors[m], rmsDarknessError(image, truth, everywhere));
        test::writePng(image, outDir + "/" + names[m] + ".png");
    }
    std::printf("filtered / per-fragment error: %.2f (images in %s)\n", errors[2] / errors[1],
                outDir.c_str());
    EXPECT_LT(errors[2] * kRequiredImprovement, errors[1])
        << "the filtered mode does not reduce column skipping";
}

} // namespace
