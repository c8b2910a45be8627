// Stroke profiles: the built-in pen, a user's stroke image (a binary PGM, read through
// OpenImageIO like any other format) and what a profile changes in a bake.
#include "hatch/bake/stroke_profile.hpp"

#include "test_paths.hpp"
#include "vulkan_fixture.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <optional>
#include <string>
#include <vector>

using namespace hatch::bake;

namespace {

uint8_t at(const StrokeProfile& p, uint32_t x, uint32_t y) {
    return p.darkness[size_t(y) * p.width + x];
}

/// Writes a binary PGM (P5, maxval 255) of `width`×`height` intensities (255 = white).
void writePgm(const std::string& path, uint32_t width, uint32_t height,
              const std::vector<uint8_t>& intensity) {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out << "P5\n" << width << " " << height << "\n255\n";
    out.write(reinterpret_cast<const char*>(intensity.data()),
              static_cast<std::streamsize>(intensity.size()));
    ASSERT_TRUE(out.good()) << "cannot write " << path;
}

/// A dashed nib, 32×8: four dashes of full ink separated by white gaps, lighter at the rim —
/// nothing like the built-in pen's continuous stroke.
constexpr uint32_t kDashW = 32;
constexpr uint32_t kDashH = 8;

std::vector<uint8_t> dashedIntensity() {
    std::vector<uint8_t> img(size_t(kDashW) * kDashH);
    for (uint32_t y = 0; y < kDashH; ++y)
        for (uint32_t x = 0; x < kDashW; ++x) {
            const bool gap = (x / 4) % 2 == 1;
            const bool rim = y == 0 || y + 1 == kDashH;
            img[size_t(y) * kDashW + x] = gap ? 255 : (rim ? 128 : 0);
        }
    return img;
}

std::string writeDashedStroke(const std::string& dirName) {
    const std::string path = hatch::test::scratchDir(dirName) + "/dashed.pgm";
    writePgm(path, kDashW, kDashH, dashedIntensity());
    return path;
}

} // namespace

TEST(Profile, BuiltinPenIsDarkerInTheMiddleThanAtTheTips) {
    const StrokeProfile pen = builtinPenProfile();
    ASSERT_GT(pen.width, 2u);
    ASSERT_GT(pen.height, 0u);
    ASSERT_EQ(pen.darkness.size(), size_t(pen.width) * pen.height);
    const uint32_t row = pen.height / 2;
    const uint8_t middle = at(pen, pen.width / 2, row);
    EXPECT_GT(middle, at(pen, 0, row));
    EXPECT_GT(middle, at(pen, pen.width - 1, row));
    // Inked all over: the taper only lightens the tips.
    for (uint8_t d : pen.darkness)
        EXPECT_GT(d, 0);
    // Slightly lighter at the rim of the nib than along its centre line.
    EXPECT_GT(middle, at(pen, pen.width / 2, 0));
}

TEST(Profile, LoadsABinaryPgm) {
    const std::string path = writeDashedStroke("profile_load");
    const auto loaded = loadStrokeProfile(path);
    ASSERT_TRUE(loaded.ok()) << loaded.error().message;
    ASSERT_EQ(loaded->width, kDashW);
    ASSERT_EQ(loaded->height, kDashH);
    const std::vector<uint8_t> intensity = dashedIntensity();
    for (size_t i = 0; i < intensity.size(); ++i)
        ASSERT_EQ(int(loaded->darkness[i]), 255 - int(intensity[i])) << "sample " << i;
}

TEST(Profile, RejectsMissingAndInklessImages) {
    const std::string dir = hatch::test::scratchDir("profile_reject");
    const auto missing = loadStrokeProfile(dir + "/missing.pgm");
    ASSERT_FALSE(missing.ok());
    EXPECT_NE(missing.error().message.find("missing.pgm"), std::string::npos)
        << missing.error().message;

    const std::string white = dir + "/white.pgm";
    writePgm(white, 8, 4, std::vector<uint8_t>(32, 255));
    const auto inkless = loadStrokeProfile(white);
    ASSERT_FALSE(inkless.ok());
    EXPECT_NE(inkless.error().message.find("no ink"), std::string::npos) << inkless.error().message;
}

class ProfileBake : public hatch::test::VulkanTest {};

TEST_F(ProfileBake, UserStrokeImageBakesTheSameOnGpuAndCpu) {
    TamSpec spec = hatch::test::smallSpec(HatchStyle::Cross90);
    spec.toneCount = 4;
    const std::optional<Tam> pen = hatch::test::bakeOnCpu(spec);
    spec.strokeImage = writeDashedStroke("profile_bake");
    const auto resolved = resolveProfile(spec);
    ASSERT_TRUE(resolved.ok()) << resolved.error().message;
    EXPECT_EQ(resolved->width, kDashW);
    const std::optional<Tam> cpu = hatch::test::bakeOnCpu(spec);
    const std::optional<Tam> gpu = hatch::test::bakeOnGpu(spec);
    ASSERT_TRUE(pen && cpu && gpu);
    EXPECT_TRUE(gpu->texels == cpu->texels) << "texels differ";
    EXPECT_TRUE(gpu->strokes == cpu->strokes) << "stroke records differ";
    EXPECT_FALSE(cpu->texels == pen->texels) << "the stroke image changes nothing";
}
