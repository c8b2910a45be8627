// White-box tests of the stroke rasteriser both bakers share (shaders/bake/tam_math.h):
// the column walk visits every inked pixel exactly once, wrapping is exact, and strokes are
// anti-aliased at every angle (the thesis's rotated raster strokes were jagged at 45°).
#include "bake_plan.hpp"
#include "hatch/bake/stroke_profile.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <vector>

namespace {

using namespace hatch::bake;
using namespace hatch::bake::detail;

const TamTables& tables() {
    static const TamTables t = makeTables(uniformProfile());
    return t;
}

/// Coverage per wrapped pixel from the footprint walk; counts visits of inked pixels.
std::vector<int> rasterise(const StrokeSpec& s, int halfWidthQ8, uint32_t sizeLog,
                           std::map<uint32_t, int>* visits = nullptr) {
    const Footprint f = hatchFootprint(tables(), s, halfWidthQ8, sizeLog);
    std::vector<int> image(size_t(1) << (2 * sizeLog), 0);
    for (int i = 0; i < f.mCount; ++i) {
        int major = 0, first = 0, count = 0;
        hatchColumnRange(f, i, major, first, count);
        for (int j = 0; j < count; ++j) {
            int px = 0, py = 0;
            hatchPixel(f, major, first + j, px, py);
            const int cov = hatchColumnCoverage(tables(), f, i, px, py);
            if (cov == 0)
                continue;
            const uint32_t idx = hatchWrapIndex(px, py, sizeLog);
            image[idx] = cov;
            if (visits)
                ++(*visits)[idx];
        }
    }
    return image;
}

StrokeSpec stroke(uint32_t cx, uint32_t cy, double length, double degrees) {
    const double turns = degrees / 360.0 - std::floor(degrees / 360.0);
    return {cx, cy, uint32_t(std::lround(length * 65536.0)),
            uint32_t(std::lround(turns * HATCH_ANGLE_STEPS)) & (HATCH_ANGLE_STEPS - 1)};
}

TEST(StrokeRaster, WalkVisitsEveryInkedPixelExactlyOnce) {
    for (const uint32_t sizeLog : {3u, 4u, 6u}) // 8, 16, 64 px
        for (double degrees = 0; degrees < 360; degrees += 11.25)
            for (double length : {0.0, 0.3, 0.7, 0.95, 1.0})
                for (int halfWidth : {64, 192, 512}) {
                    if (halfWidth * 2 * 4 > (128 << sizeLog))
                        continue; // validate() rejects strokes wider than a quarter of a level
                    const StrokeSpec s = stroke(0x1234, 0xfedc, length, degrees);
                    std::map<uint32_t, int> visits;
                    const std::vector<int> walked = rasterise(s, halfWidth, sizeLog, &visits);
                    for (const auto& [idx, n] : visits)
                        ASSERT_EQ(n, 1) << "pixel " << idx << " inked twice at " << degrees << "°";
                    // Brute force over every pixel and its nearest periodic images.
                    const Footprint f = hatchFootprint(tables(), s, halfWidth, sizeLog);
                    const int size = 1 << sizeLog;
                    for (int y = 0; y < size; ++y)
                        for (int x = 0; x < size; ++x) {
                            int best = 0;
                            for (int oy = -1; oy <= 1; ++oy)
                                for (int ox = -1; ox <= 1; ++ox)
                                    best = std::max(best, hatchCoverage(tables(), f, x + ox * size,
                                                                        y + oy * size));
                            ASSERT_EQ(walked[size_t(y) * size + x], best)
                                << "pixel (" << x << ", " << y << ") at " << degrees << "°, length "
                                << length << ", half width " << halfWidth;
                        }
                }
}

TEST(StrokeRaster, HalfTileShiftIsAnExactRoll) {
    const uint32_t sizeLog = 6;
    const int size = 1 << sizeLog;
    for (double degrees : {0.0, 17.0, 45.0, 90.0, 133.0}) {
        // Centre near the corner: the stroke crosses two edges.
        const StrokeSpec a = stroke(0x0400, 0xfc00, 0.6, degrees);
        StrokeSpec b = a;
        b.centerX = (a.centerX + 0x8000) & 0xffff;
        b.centerY = (a.centerY + 0x8000) & 0xffff;
        const std::vector<int> ia = rasterise(a, 192, sizeLog);
        const std::vector<int> ib = rasterise(b, 192, sizeLog);
        int inked = 0;
        for (int y = 0; y < size; ++y)
            for (int x = 0; x < size; ++x) {
                const int rolled = ia[size_t((y + size / 2) % size) * size + (x + size / 2) % size];
                ASSERT_EQ(ib[size_t(y) * size + x], rolled) << "at " << degrees << "°";
                inked += rolled > 0;
            }
        EXPECT_GT(inked, 40);
    }
}

TEST(StrokeRaster, AntiAliasedAtEveryAngle) {
    // The ink of a long stroke per unit length must not depend on its angle, and along the
    // stroke the ink of each column (of the major axis) must be nearly constant: an aliased
    // line would alternate between whole-pixel steps.
    const uint32_t sizeLog = 8; // 256 px
    const int size = 1 << sizeLog;
    const double width = 1.5;
    for (double degrees = 0; degrees < 180; degrees += 7.5) {
        const StrokeSpec s = stroke(0x8000, 0x8000, 0.6, degrees);
        const std::vector<int> img = rasterise(s, int(width * 128), sizeLog);
        const double rad = degrees * M_PI / 180;
        const bool xMajor = std::abs(std::cos(rad)) >= std::abs(std::sin(rad));
        std::vector<double> columnInk(size, 0);
        double total = 0;
        for (int y = 0; y < size; ++y)
            for (int x = 0; x < size; ++x) {
                const double ink = img[size_t(y) * size + x] / 256.0;
                columnInk[xMajor ? x : y] += ink;
                total += ink;
            }
        const double length = 0.6 * size;
        EXPECT_NEAR(total / length, width + 0.0, 0.12 * width) << degrees << "°";
        // Interior columns: the middle half of the stroke's projected extent.
        const double extent = length * std::max(std::abs(std::cos(rad)), std::abs(std::sin(rad)));
        const int lo = int(size / 2 - extent / 4), hi = int(size / 2 + extent / 4);
        double mean = 0;
        for (int c = lo; c < hi; ++c)
            mean += columnInk[c];
        mean /= (hi - lo);
        for (int c = lo; c < hi; ++c)
            ASSERT_NEAR(columnInk[c], mean, 0.08 * mean)
                << "column " << c << " at " << degrees << "°";
    }
}

} // namespace
