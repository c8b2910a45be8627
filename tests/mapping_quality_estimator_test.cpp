// The mapping-quality estimator on synthetic images whose stroke angle, width and spacing are
// known: straight anti-aliased bands drawn analytically (no renderer involved).
#include "hatch/mapping_quality/quality_summary.hpp"
#include "hatch/mapping_quality/stroke_cells.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace hatch::mapping_quality {
namespace {

constexpr double kPi = std::numbers::pi;

/// Parallel bands at `angleDegrees` (image axes, x right, y down), `width` px wide at half
/// darkness, their centres `spacing` px apart; box-filtered edges (one pixel of ramp).
DarknessImage bands(uint32_t size, double angleDegrees, double width, double spacing,
                    double offset = 0.3) {
    DarknessImage image{size, size, std::vector<float>(size_t(size) * size)};
    const double a = angleDegrees * kPi / 180;
    const double nx = -std::sin(a), ny = std::cos(a); // across the bands
    for (uint32_t y = 0; y < size; ++y)
        for (uint32_t x = 0; x < size; ++x) {
            const double across = (x + 0.5) * nx + (y + 0.5) * ny + offset;
            double phase = std::fmod(across, spacing);
            if (phase < 0)
                phase += spacing;
            const double distance = std::abs(phase - spacing / 2); // to the band's centre
            image.darkness[size_t(y) * size + x] =
                float(std::clamp(width / 2 - distance + 0.5, 0.0, 1.0));
        }
    return image;
}

CoverageMask fullMask(uint32_t size) {
    return {size, size, std::vector<uint8_t>(size_t(size) * size, 1)};
}

double lineAngleBetween(double a, double b) {
    double d = std::fmod(std::abs(a - b), 180.0);
    return d > 90 ? 180 - d : d;
}

TEST(MappingQualityEstimator, AngleWidthAndSpacingOfStraightBands) {
    for (double angle : {0.0, 17.0, 45.0, 80.0, 123.0, 160.0}) {
        for (auto [width, spacing] :
             {std::pair{1.5, 5.0}, std::pair{2.0, 6.0}, std::pair{3.0, 9.0}}) {
            SCOPED_TRACE(testing::Message()
                         << "angle " << angle << " width " << width << " spacing " << spacing);
            const DarknessImage image = bands(64, angle, width, spacing);
            const CellStrokes cell = measureCell(image, fullMask(64), {0, 0, 64, 64});
            ASSERT_TRUE(cell.measured);
            EXPECT_LT(lineAngleBetween(cell.strokeAngle, angle), 2.0);
            EXPECT_NEAR(cell.width, width, 0.3);
            EXPECT_NEAR(cell.spacing, spacing, 0.3);
            EXPECT_GT(cell.coherence, 0.9);
        }
    }
}

TEST(MappingQualityEstimator, WidthFollowsTheBandsNotTheirSpacing) {
    const CellStrokes thin = measureCell(bands(64, 30, 2, 10), fullMask(64), {0, 0, 64, 64});
    const CellStrokes thick = measureCell(bands(64, 30, 5, 10), fullMask(64), {0, 0, 64, 64});
    ASSERT_TRUE(thin.measured && thick.measured);
    EXPECT_NEAR(thick.width - thin.width, 3.0, 0.4);
    EXPECT_NEAR(thin.spacing, thick.spacing, 0.3);
}

TEST(MappingQualityEstimator, PixelsOffTheObjectAreIgnored) {
    // Bands inside a disc; outside it the image is pure ink, which would be one huge run if
    // the mask were not honoured.
    DarknessImage image = bands(64, 60, 2, 7);
    CoverageMask mask = fullMask(64);
    for (uint32_t y = 0; y < 64; ++y)
        for (uint32_t x = 0; x < 64; ++x)
            if (std::hypot(x + 0.5 - 32, y + 0.5 - 32) > 26) {
                mask.covered[size_t(y) * 64 + x] = 0;
                image.darkness[size_t(y) * 64 + x] = 1;
            }
    const CellStrokes cell = measureCell(image, mask, {0, 0, 64, 64});
    ASSERT_TRUE(cell.measured);
    EXPECT_LT(lineAngleBetween(cell.strokeAngle, 60), 2.0);
    EXPECT_NEAR(cell.width, 2.0, 0.3);
    EXPECT_NEAR(cell.spacing, 7.0, 0.3);
}

TEST(MappingQualityEstimator, CellsBelowTheCoverageAreLeftOut) {
    const DarknessImage image = bands(128, 10, 2, 6);
    CoverageMask mask = fullMask(128);
    for (uint32_t y = 0; y < 128; ++y)
        for (uint32_t x = 64; x < 128; ++x)
            mask.covered[size_t(y) * 128 + x] = (x >= 96) ? 0 : 1; // cells at x 96.. are off
    CellOptions options;
    options.cellSize = 32;
    options.minCoverage = 0.95;
    const std::vector<CellStrokes> cells = measureCells(image, mask, options);
    EXPECT_EQ(cells.size(), 4u * 3u);
    EXPECT_EQ(countCoveredCells(mask, options), 4u * 3u);
    options.minCoverage = 0.5; // the cells at x 64..96 are fully covered, 96.. not at all
    EXPECT_EQ(countCoveredCells(mask, options), 4u * 3u);
    for (const CellStrokes& cell : cells)
        EXPECT_LT(cell.cell.x, 96u);
}

TEST(MappingQualityEstimator, FewRunsAreNotAMeasure) {
    // One band in an empty cell: too few runs for a width.
    DarknessImage image{32, 32, std::vector<float>(32 * 32, 0.0f)};
    for (uint32_t x = 0; x < 32; ++x)
        image.darkness[16 * 32 + x] = 1;
    EXPECT_FALSE(measureCell(image, fullMask(32), {0, 0, 32, 32}, 64).measured);
}

ScreenField constantField(uint32_t size, double armDegrees, double otherDegrees) {
    ScreenField field;
    field.mask = fullMask(size);
    field.angleA.assign(size_t(size) * size, float(armDegrees * kPi / 180));
    field.angleB.assign(size_t(size) * size, float(otherDegrees * kPi / 180));
    return field;
}

TEST(MappingQualityEstimator, AngleToTheFieldIsModuloTheCross) {
    const DarknessImage image = bands(64, 40, 2, 7);
    const CellStrokes cell = measureCell(image, fullMask(64), {0, 0, 64, 64});
    ASSERT_TRUE(cell.measured);
    // The strokes at 40°; the field's arms at 52° and 142°: 12° from the nearer arm.
    const CellQuality near = compareWithField(cell, constantField(64, 52, 142));
    ASSERT_TRUE(near.angleToField.has_value());
    EXPECT_NEAR(*near.angleToField, 12.0, 2.0);
    // Arms at 135° and 45° (either representative of the cross): 5° from the strokes.
    const CellQuality swapped = compareWithField(cell, constantField(64, 135 + 180, 45));
    ASSERT_TRUE(swapped.angleToField.has_value());
    EXPECT_NEAR(*swapped.angleToField, 5.0, 2.0);
    // Strokes diagonal to the cross: 40° off both arms at 0° and 90°.
    const CellQuality diagonal = compareWithField(cell, constantField(64, 0, 90));
    EXPECT_NEAR(*diagonal.angleToField, 40.0, 2.0);
}

TEST(MappingQualityEstimator, SummaryMediansAndPercentiles) {
    std::vector<CellQuality> cells;
    for (int i = 1; i <= 11; ++i) {
        CellQuality cell;
        cell.strokes.width = i;        // 1 … 11: median 6, p90 10
        cell.strokes.spacing = 2 * i;  // median 12, p90 20
        cell.angleToField = double(i); // median 6
        cells.push_back(cell);
    }
    const QualitySummary s = summarise(cells, 0.4);
    EXPECT_EQ(s.cells, 11u);
    EXPECT_DOUBLE_EQ(s.width.median, 6);
    EXPECT_DOUBLE_EQ(s.width.p90, 10);
    EXPECT_NEAR(s.width.ratio, 10.0 / 6.0, 1e-12);
    EXPECT_DOUBLE_EQ(s.spacing.median, 12);
    EXPECT_DOUBLE_EQ(s.angleToField.median, 6);
    EXPECT_EQ(s.fieldCells, 11u);
}

} // namespace
} // namespace hatch::mapping_quality
