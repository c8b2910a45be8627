// The stroke-length tracer on synthetic images whose strokes have known lengths: dashed
// straight bands, uninterrupted bands cut by the object's outline, and concentric circles
// (curved strokes), all drawn analytically (no renderer involved).
#include "hatch/mapping_quality/stroke_cells.hpp"
#include "hatch/mapping_quality/stroke_length.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>

namespace hatch::mapping_quality {
namespace {

constexpr double kPi = std::numbers::pi;

/// Box-filtered (one pixel of ramp) darkness of a distance: 1 inside `half`, 0 beyond.
double ramp(double half, double distance) {
    return std::clamp(half - distance + 0.5, 0.0, 1.0);
}

double periodic(double t, double period) {
    double phase = std::fmod(t, period);
    return phase < 0 ? phase + period : phase;
}

DarknessImage draw(uint32_t size, const std::function<double(double, double)>& darkness) {
    DarknessImage image{size, size, std::vector<float>(size_t(size) * size)};
    for (uint32_t y = 0; y < size; ++y)
        for (uint32_t x = 0; x < size; ++x)
            image.darkness[size_t(y) * size + x] = float(darkness(x + 0.5, y + 0.5));
    return image;
}

/// Bands along `angleDegrees`, `width` px wide, `spacing` apart, made of dashes `dash` px long
/// with `gap` px between them (gap 0: uninterrupted); neighbouring bands' dashes are staggered.
DarknessImage dashedBands(uint32_t size, double angleDegrees, double width, double spacing,
                          double dash, double gap) {
    const double a = angleDegrees * kPi / 180;
    const double ux = std::cos(a), uy = std::sin(a), nx = -uy, ny = ux;
    return draw(size, [=](double x, double y) {
        const double across = x * nx + y * ny + 0.3;
        const double band = std::floor(across / spacing);
        const double acrossDistance = std::abs(periodic(across, spacing) - spacing / 2);
        const double inBand = ramp(width / 2, acrossDistance);
        if (gap <= 0)
            return inBand;
        const double along = x * ux + y * uy + band * 0.37 * (dash + gap);
        const double alongDistance = std::abs(periodic(along, dash + gap) - dash / 2);
        return inBand * ramp(dash / 2, alongDistance);
    });
}

CoverageMask disk(uint32_t size, double cx, double cy, double radius) {
    CoverageMask mask{size, size, std::vector<uint8_t>(size_t(size) * size)};
    for (uint32_t y = 0; y < size; ++y)
        for (uint32_t x = 0; x < size; ++x)
            mask.covered[size_t(y) * size + x] =
                std::hypot(x + 0.5 - cx, y + 0.5 - cy) <= radius ? 1 : 0;
    return mask;
}

std::vector<StrokeTrace> tracesOf(const DarknessImage& image, const CoverageMask& mask,
                                  PixelRect cell) {
    const CellStrokes strokes = measureCell(image, mask, cell);
    EXPECT_TRUE(strokes.measured);
    return traceCellStrokes(image, mask, strokes);
}

TEST(MappingQualityStrokeLength, DashedBandsHaveTheirDashLength) {
    for (double angle : {0.0, 20.0, 65.0, 130.0})
        for (double dash : {16.0, 40.0}) {
            const DarknessImage image = dashedBands(192, angle, 2, 7, dash, 10);
            const CoverageMask mask = disk(192, 96, 96, 200); // the whole image
            const auto traces = tracesOf(image, mask, {80, 80, 32, 32});
            ASSERT_GE(traces.size(), 3u);
            const StrokeLengthSummary summary = summariseTraces(traces);
            EXPECT_NEAR(summary.medianLength, dash, 2.0) << angle << "° dashes of " << dash;
            // Two ends per dash.
            EXPECT_NEAR(summary.endsPer1000Px, 2000 / dash, 0.15 * 2000 / dash)
                << angle << "° dashes of " << dash;
        }
}

TEST(MappingQualityStrokeLength, UninterruptedBandsAreCutOnlyByTheOutline) {
    // Chords of a disk of radius 80 through its centre region: about 160 px, no visible end.
    const DarknessImage image = dashedBands(192, 35, 2, 7, 0, 0);
    const CoverageMask mask = disk(192, 96, 96, 80);
    const auto traces = tracesOf(image, mask, {80, 80, 32, 32});
    ASSERT_GE(traces.size(), 3u);
    const StrokeLengthSummary summary = summariseTraces(traces);
    EXPECT_GT(summary.medianLength, 150.0);
    EXPECT_LT(summary.medianLength, 161.0);
    EXPECT_EQ(summary.endsPer1000Px, 0.0);
}

TEST(MappingQualityStrokeLength, TracesFollowCurvedStrokes) {
    // Circles of radii 60, 67, 74 … around the image's corner: a cell on them sees nearly
    // parallel strokes that curve by 90° across the image; traced, they are long arcs cut by
    // the image's edges.
    const DarknessImage image = draw(192, [](double x, double y) {
        const double r = std::hypot(x, y);
        return ramp(1.0, std::abs(periodic(r, 7) - 3.5));
    });
    const CoverageMask mask = disk(192, 96, 96, 400);
    const auto traces = tracesOf(image, mask, {96, 96, 32, 32});
    ASSERT_GE(traces.size(), 3u);
    const StrokeLengthSummary summary = summariseTraces(traces);
    // The arc at radius ~ 180 inside the 192-px image spans about 1.2 rad: over 150 px.
    EXPECT_GT(summary.medianLength, 150.0);
    EXPECT_EQ(summary.endsPer1000Px, 0.0);
}

TEST(MappingQualityStrokeLength, StrokesMeetingAtAnAngleEndThere) {
    // Left of x = 96 the bands run at 0°, right of it at 60°: every horizontal stroke ends at
    // the join (or carries on along a 60° one after a sharp turn, which ends it as well).
    const DarknessImage left = dashedBands(192, 0, 2, 7, 0, 0);
    const DarknessImage right = dashedBands(192, 60, 2, 7, 0, 0);
    DarknessImage image = left;
    for (uint32_t y = 0; y < 192; ++y)
        for (uint32_t x = 96; x < 192; ++x)
            image.darkness[size_t(y) * 192 + x] = right.darkness[size_t(y) * 192 + x];
    const CoverageMask mask = disk(192, 96, 96, 400);
    const auto traces = tracesOf(image, mask, {32, 80, 32, 32}); // x 32 … 64: left of the join
    ASSERT_GE(traces.size(), 3u);
    for (const StrokeTrace& t : traces) {
        EXPECT_EQ(t.ends, 1); // the other end is the image's edge
        EXPECT_LT(t.length, 96 + 8.0);
    }
}

TEST(MappingQualityStrokeLength, AnUnmeasuredCellTracesNothing) {
    const DarknessImage image = dashedBands(64, 0, 2, 7, 0, 0);
    CellStrokes cell;
    cell.cell = {0, 0, 32, 32};
    EXPECT_TRUE(traceCellStrokes(image, disk(64, 32, 32, 100), cell).empty());
    EXPECT_EQ(summariseTraces({}).strokes, 0u);
}

} // namespace
} // namespace hatch::mapping_quality
