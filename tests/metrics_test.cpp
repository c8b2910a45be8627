// Quality metrics (docs/quality.md) on synthetic images with known answers.
#include "hatch/bake/metrics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

namespace hb = hatch::bake;

namespace {

using Image = std::vector<uint8_t>;

Image constantImage(uint32_t size, uint8_t value) {
    return Image(size_t(size) * size, value);
}

Image randomImage(uint32_t size, uint32_t seed) {
    std::mt19937 rng(seed);
    Image img(size_t(size) * size);
    for (uint8_t& v : img)
        v = static_cast<uint8_t>(rng() & 0xFFu);
    return img;
}

/// Black horizontal lines (full rows) at the given rows, white elsewhere.
Image horizontalLines(uint32_t size, const std::vector<uint32_t>& rows) {
    Image img = constantImage(size, 255);
    for (uint32_t row : rows)
        for (uint32_t x = 0; x < size; ++x)
            img[size_t(row) * size + x] = 0;
    return img;
}

Image cyclicShift(const Image& img, uint32_t size, uint32_t dx, uint32_t dy) {
    Image out(img.size());
    for (uint32_t y = 0; y < size; ++y)
        for (uint32_t x = 0; x < size; ++x)
            out[size_t((y + dy) % size) * size + (x + dx) % size] = img[size_t(y) * size + x];
    return out;
}

/// Each pixel repeated factor×factor (nearest-neighbour upsampling).
Image boxUpsample(const Image& img, uint32_t size, uint32_t factor) {
    const uint32_t big = size * factor;
    Image out(size_t(big) * big);
    for (uint32_t y = 0; y < big; ++y)
        for (uint32_t x = 0; x < big; ++x)
            out[size_t(y) * big + x] = img[size_t(y / factor) * size + x / factor];
    return out;
}

} // namespace

TEST(Metrics, MeanDarknessOfKnownPatterns) {
    EXPECT_EQ(hb::meanDarkness(constantImage(8, 255)), 0.0);
    EXPECT_EQ(hb::meanDarkness(constantImage(8, 0)), 1.0);
    const Image quarters = {255, 0, 51, 204}; // darkness 0, 1, 0.8, 0.2
    EXPECT_DOUBLE_EQ(hb::meanDarkness(quarters), 0.5);
    EXPECT_DOUBLE_EQ(hb::meanDarkness(horizontalLines(16, {0, 4, 8, 12})), 0.25);
    EXPECT_EQ(hb::meanDarkness({}), 0.0);
}

TEST(Metrics, NonWhiteFractionCountsEveryInkedPixel) {
    const Image img = {255, 254, 0, 255};
    EXPECT_DOUBLE_EQ(hb::nonWhiteFraction(img), 0.5);
    EXPECT_EQ(hb::nonWhiteFraction(constantImage(4, 255)), 0.0);
    EXPECT_EQ(hb::nonWhiteFraction(constantImage(4, 254)), 1.0);
    EXPECT_EQ(hb::nonWhiteFraction({}), 0.0);
}

TEST(Metrics, ConstantImageHasZeroVariation) {
    EXPECT_NEAR(hb::uniformityCv(constantImage(32, 128), 32, 2.0), 0.0, 1e-12);
    EXPECT_EQ(hb::uniformityCv(constantImage(32, 255), 32, 2.0), 0.0); // mean 0 → 0
}

TEST(Metrics, EvenlySpacedLinesAreMoreUniformThanClumpedOnes) {
    const uint32_t size = 64;
    const Image even = horizontalLines(size, {0, 8, 16, 24, 32, 40, 48, 56});
    const Image clumped = horizontalLines(size, {0, 1, 2, 3, 4, 5, 6, 7});
    ASSERT_DOUBLE_EQ(hb::meanDarkness(even), hb::meanDarkness(clumped));
    const double sigma = size / 16.0;
    const double evenCv = hb::uniformityCv(even, size, sigma);
    const double clumpedCv = hb::uniformityCv(clumped, size, sigma);
    EXPECT_LT(evenCv, 0.1);
    EXPECT_GT(clumpedCv, 1.0);
    EXPECT_LT(evenCv, clumpedCv);
}

TEST(Metrics, UniformityWrapsAround) {
    const uint32_t size = 32;
    const Image img = horizontalLines(size, {0, 1, 30, 31}); // one clump across the edge
    const Image shifted = cyclicShift(img, size, 5, 13);
    EXPECT_NEAR(hb::uniformityCv(img, size, 2.0), hb::uniformityCv(shifted, size, 2.0), 1e-12);
    const Image noise = randomImage(size, 7);
    EXPECT_NEAR(hb::uniformityCv(noise, size, 3.0),
                hb::uniformityCv(cyclicShift(noise, size, 17, 3), size, 3.0), 1e-12);
}

TEST(Metrics, UniformityWithoutBlurIsPixelVariation) {
    // Half black, half white: darkness 0 or 1, mean 0.5, stddev 0.5 → CV 1.
    const Image img = horizontalLines(4, {0, 1});
    EXPECT_NEAR(hb::uniformityCv(img, 4, 0.0), 1.0, 1e-12);
}

TEST(Metrics, UniformityRejectsMismatchedSizes) {
    EXPECT_EQ(hb::uniformityCv(constantImage(8, 0), 9, 1.0), 0.0);
    EXPECT_EQ(hb::uniformityCv({}, 0, 1.0), 0.0);
}

TEST(Metrics, CoherenceOfAnUpsampledImageIsOne) {
    const Image coarse = randomImage(16, 1);
    EXPECT_NEAR(hb::levelCoherence(coarse, 16, boxUpsample(coarse, 16, 2), 32), 1.0, 1e-9);
    EXPECT_NEAR(hb::levelCoherence(coarse, 16, boxUpsample(coarse, 16, 4), 64), 1.0, 1e-9);
}

TEST(Metrics, CoherenceOfUnrelatedImagesIsNearZero) {
    const Image coarse = randomImage(16, 1);
    const Image fine = randomImage(32, 2);
    EXPECT_LT(std::abs(hb::levelCoherence(coarse, 16, fine, 32)), 0.2);
}

TEST(Metrics, CoherenceIsZeroWithoutVarianceOrForBadSizes) {
    const Image coarse = randomImage(16, 1);
    EXPECT_EQ(hb::levelCoherence(coarse, 16, constantImage(32, 255), 32), 0.0);
    EXPECT_EQ(hb::levelCoherence(constantImage(16, 0), 16, randomImage(32, 3), 32), 0.0);
    EXPECT_EQ(hb::levelCoherence(coarse, 16, randomImage(24, 3), 24), 0.0);
    EXPECT_EQ(hb::levelCoherence(randomImage(32, 3), 32, coarse, 16), 0.0);
}

namespace {

/// Tone t: horizontal black bands covering (t+1)/4 of the rows, identical at every level
/// (the finer level is the coarser one upsampled), so coherence is exactly 1.
hb::Tam bandedTam(uint32_t toneCount, uint32_t finestSize, uint32_t levelCount) {
    hb::TamSpec spec;
    spec.toneCount = toneCount;
    spec.finestSize = finestSize;
    spec.levelCount = levelCount;
    hb::Tam tam = hb::makeEmptyTam(spec);
    for (uint32_t tone = 0; tone < toneCount; ++tone)
        for (uint32_t level = 0; level < levelCount; ++level) {
            const uint32_t mip = tam.mipOfLevel(level);
            const uint32_t size = tam.mipSize(mip);
            const uint32_t band = size / 16; // rows per band step
            auto img = tam.image(tone, mip);
            for (uint32_t y = 0; y < size; ++y)
                for (uint32_t x = 0; x < size; ++x)
                    img[size_t(y) * size + x] = (y / band) % 4 < tone + 1 ? 0 : 255;
            hb::CellReport& cell = tam.report[tone * levelCount + level];
            cell.tone = tone;
            cell.level = level;
            cell.size = size;
            cell.target = (tone + 1) / 4.0;
        }
    return tam;
}

} // namespace

TEST(Metrics, QualityOfASmallTam) {
    hb::Tam tam = bandedTam(3, 32, 2);    // sizes 16, 32: all cells < 64 px
    tam.report[1 * 2 + 1].target += 0.05; // tone 1, finest level: off by 0.05
    tam.report[2 * 2 + 0].target -= 0.02;
    const hb::TamQuality q = hb::measureQuality(tam);
    EXPECT_NEAR(q.maxErrorSmall, 0.05, 1e-12);
    EXPECT_EQ(q.maxErrorLarge, 0.0);
    EXPECT_EQ(q.uniformityCells, 0u);
    EXPECT_EQ(q.meanUniformityCv, 0.0);
    EXPECT_NEAR(q.meanLevelCoherence, 1.0, 1e-9);
}

TEST(Metrics, QualityUsesLargeLightCellsForUniformity) {
    hb::Tam tam = bandedTam(2, 64, 2); // sizes 32, 64; targets 0.25, 0.5
    tam.report[0 * 2 + 1].target = 0.26;
    const hb::TamQuality q = hb::measureQuality(tam);
    EXPECT_NEAR(q.maxErrorLarge, 0.01, 1e-12);
    EXPECT_NEAR(q.maxErrorSmall, 0.0, 1e-12);
    ASSERT_EQ(q.uniformityCells, 1u); // tone 0 at 64 px; tone 1's target is not < 0.5
    EXPECT_DOUBLE_EQ(q.meanUniformityCv, hb::uniformityCv(tam.image(0, 0), 64, 4.0));
    EXPECT_NEAR(q.meanLevelCoherence, 1.0, 1e-9);
}

TEST(Metrics, QualityOfAMalformedTamIsZero) {
    hb::Tam tam = bandedTam(2, 32, 2);
    tam.texels.resize(10);
    const hb::TamQuality q = hb::measureQuality(tam);
    EXPECT_EQ(q.uniformityCells, 0u);
    EXPECT_EQ(q.meanLevelCoherence, 0.0);
}
