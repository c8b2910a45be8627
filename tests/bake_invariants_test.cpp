// The invariants every bake must satisfy (docs/baking.md), for every hatching style, on small
// specs: GPU == CPU, tone nesting, level nesting, tolerance, toroidal wrap, determinism and the
// box-filtered small mips.
#include "hatch/bake/metrics.hpp"

#include "vulkan_fixture.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <map>
#include <numbers>
#include <optional>
#include <span>
#include <string>
#include <vector>

using namespace hatch::bake;
using hatch::test::bakeOnCpu;
using hatch::test::bakeOnGpu;
using hatch::test::smallSpec;

namespace {

/// Stroke::angle steps per full turn (HATCH_ANGLE_STEPS of shaders/bake/tam_math.h, which has no
/// public C++ name).
constexpr double kAngleSteps = 4096.0;

/// The CPU and the GPU bake of smallSpec(style), baked once per process.
struct StyleBakes {
    Tam cpu;
    Tam gpu;
};

const StyleBakes* bakesFor(HatchStyle style) {
    static std::map<HatchStyle, StyleBakes> cache;
    if (auto it = cache.find(style); it != cache.end())
        return &it->second;
    const TamSpec spec = smallSpec(style);
    std::optional<Tam> cpu = bakeOnCpu(spec);
    std::optional<Tam> gpu = bakeOnGpu(spec);
    if (!cpu || !gpu)
        return nullptr;
    return &cache.emplace(style, StyleBakes{std::move(*cpu), std::move(*gpu)}).first->second;
}

/// Mean absolute difference between columns (or rows) a and b of a size×size image.
double lineDifference(std::span<const uint8_t> img, uint32_t size, uint32_t a, uint32_t b,
                      bool columns) {
    double sum = 0;
    for (uint32_t i = 0; i < size; ++i) {
        const size_t ia = columns ? size_t(i) * size + a : size_t(a) * size + i;
        const size_t ib = columns ? size_t(i) * size + b : size_t(b) * size + i;
        sum += std::abs(int(img[ia]) - int(img[ib]));
    }
    return sum / size;
}

/// Whether a stroke's footprint at a level of `size` pixels reaches over a tile edge.
bool crossesEdge(const Stroke& s, double halfWidthPx, uint32_t size) {
    const double angle = 2.0 * std::numbers::pi * s.angle / kAngleSteps;
    const double halfLength = s.length / 65536.0 / 2.0;
    const double reach = (halfWidthPx + 0.5) / size; // coverage ends half a pixel out
    const double cx = s.centerX / 65536.0;
    const double cy = s.centerY / 65536.0;
    const double ex = halfLength * std::abs(std::cos(angle)) + reach;
    const double ey = halfLength * std::abs(std::sin(angle)) + reach;
    return cx - ex < 0 || cx + ex > 1 || cy - ey < 0 || cy + ey > 1;
}

class BakeInvariants : public hatch::test::VulkanTest,
                       public ::testing::WithParamInterface<HatchStyle> {
protected:
    void SetUp() override {
        VulkanTest::SetUp();
        bakes_ = bakesFor(GetParam());
        ASSERT_NE(bakes_, nullptr);
    }
    const Tam& cpu() const { return bakes_->cpu; }
    const Tam& gpu() const { return bakes_->gpu; }

private:
    const StyleBakes* bakes_ = nullptr;
};

TEST_P(BakeInvariants, GpuEqualsCpu) {
    ASSERT_EQ(gpu().texels.size(), cpu().texels.size());
    EXPECT_TRUE(gpu().texels == cpu().texels) << "texels differ";
    EXPECT_EQ(gpu().strokes.size(), cpu().strokes.size());
    EXPECT_TRUE(gpu().strokes == cpu().strokes) << "stroke records differ";
    ASSERT_EQ(gpu().report.size(), cpu().report.size());
    for (size_t i = 0; i < cpu().report.size(); ++i) {
        const CellReport& g = gpu().report[i];
        const CellReport& c = cpu().report[i];
        EXPECT_EQ(g.strokes, c.strokes) << "cell " << c.tone << "," << c.level;
        EXPECT_EQ(g.added, c.added) << "cell " << c.tone << "," << c.level;
        EXPECT_EQ(g.steps, c.steps) << "cell " << c.tone << "," << c.level;
        EXPECT_EQ(g.measured, c.measured) << "cell " << c.tone << "," << c.level;
    }
    EXPECT_FALSE(cpu().strokes.empty());
}

TEST_P(BakeInvariants, ToneNesting) {
    const Tam& tam = gpu();
    for (uint32_t mip = 0; mip < tam.mipCount; ++mip)
        for (uint32_t t = 0; t + 1 < tam.toneCount; ++t) {
            const auto lighter = tam.image(t, mip);
            const auto darker = tam.image(t + 1, mip);
            size_t violations = 0;
            for (size_t i = 0; i < lighter.size(); ++i)
                violations += darker[i] > lighter[i] ? 1 : 0;
            EXPECT_EQ(violations, 0u) << "tone " << t + 1 << " is lighter than tone " << t << " at "
                                      << violations << " pixels of mip " << mip;
        }
}

TEST_P(BakeInvariants, LevelNestingOfStrokes) {
    const Tam& tam = gpu();
    const uint32_t levels = tam.spec.levelCount;
    // Drawing order: tone by tone, coarsest level first, so every stroke of cell (t, l) is
    // already drawn when cell (t, l+1) or (t+1, l) is filled.
    for (const Stroke& s : tam.strokes) {
        ASSERT_LT(s.tone, tam.toneCount);
        ASSERT_LT(s.level, levels);
    }
    for (size_t i = 1; i < tam.strokes.size(); ++i) {
        const Stroke& a = tam.strokes[i - 1];
        const Stroke& b = tam.strokes[i];
        ASSERT_TRUE(a.tone < b.tone || (a.tone == b.tone && a.level <= b.level))
            << "stroke " << i << " out of order";
    }
    for (uint32_t t = 0; t < tam.toneCount; ++t)
        for (uint32_t l = 0; l < levels; ++l) {
            uint32_t inherited = 0, own = 0;
            for (const Stroke& s : tam.strokes) {
                inherited += s.tone <= t && s.level <= l ? 1 : 0;
                own += s.tone == t && s.level == l ? 1 : 0;
            }
            // The report counts exactly the strokes of the coarser levels and lighter tones.
            EXPECT_EQ(tam.cell(t, l).strokes, inherited) << "cell " << t << "," << l;
            EXPECT_EQ(tam.cell(t, l).added, own) << "cell " << t << "," << l;
            if (l + 1 < levels) {
                EXPECT_LE(tam.cell(t, l).strokes, tam.cell(t, l + 1).strokes);
            }
            if (t + 1 < tam.toneCount) {
                EXPECT_LE(tam.cell(t, l).strokes, tam.cell(t + 1, l).strokes);
            }
        }
}

TEST_P(BakeInvariants, LevelCoherence) {
    // A coarse level's strokes reappear in the finer level at the same place, so the two
    // correlate. Dots are too small for that to dominate (the finer level needs four times
    // as many, and a dot shrinks to a quarter after box filtering): for stippling only the
    // mean correlation must stay clearly positive (unrelated dots would give about 0).
    const Tam& tam = gpu();
    const bool dots = tam.spec.style == HatchStyle::Stipple;
    uint32_t pairs = 0;
    double sum = 0;
    for (uint32_t t = 0; t < tam.toneCount; ++t)
        for (uint32_t l = 0; l + 1 < tam.spec.levelCount; ++l) {
            const uint32_t coarseMip = tam.mipOfLevel(l);
            const uint32_t fineMip = tam.mipOfLevel(l + 1);
            const auto coarse = tam.image(t, coarseMip);
            const auto fine = tam.image(t, fineMip);
            if (meanDarkness(coarse) == 0 || meanDarkness(fine) == 0)
                continue; // an all-white cell has no correlation to measure
            const double r =
                levelCoherence(coarse, tam.mipSize(coarseMip), fine, tam.mipSize(fineMip));
            if (!dots) {
                EXPECT_GT(r, 0.3) << "tone " << t << ", levels " << l << "/" << l + 1;
            }
            sum += r;
            ++pairs;
        }
    ASSERT_GT(pairs, 0u);
    EXPECT_GT(sum / pairs, dots ? 0.1 : 0.4) << "mean level coherence";
}

TEST_P(BakeInvariants, EveryCellWithinTolerance) {
    const Tam& tam = gpu();
    ASSERT_EQ(tam.spec.toneMeasure, ToneMeasure::Darkness); // what is recomputed below
    const std::vector<double> targets = toneTargets(tam.spec);
    for (uint32_t t = 0; t < tam.toneCount; ++t)
        for (uint32_t l = 0; l < tam.spec.levelCount; ++l) {
            const CellReport& cell = tam.cell(t, l);
            EXPECT_TRUE(cell.withinTolerance) << "cell " << t << "," << l;
            EXPECT_DOUBLE_EQ(cell.target, targets[t]);
            const uint32_t mip = tam.mipOfLevel(l);
            const double measured = meanDarkness(tam.image(t, mip));
            EXPECT_NEAR(cell.darkness, measured, 1e-9) << "cell " << t << "," << l;
            EXPECT_NEAR(cell.measured, measured, 1e-9) << "cell " << t << "," << l;
            EXPECT_LE(std::abs(measured - targets[t]), toleranceForSize(tam.spec, tam.mipSize(mip)))
                << "cell " << t << "," << l << ": measured " << measured << ", target "
                << targets[t];
        }
}

TEST_P(BakeInvariants, StrokesCrossTheTileEdges) {
    const Tam& tam = gpu();
    size_t crossing = 0;
    for (const Stroke& s : tam.strokes)
        crossing += crossesEdge(s, tam.spec.strokeWidth / 2, levelSize(tam.spec, s.level));
    if (tam.spec.style == HatchStyle::Stipple) {
        EXPECT_GT(crossing, 0u) << "no dot crosses an edge";
    } else {
        // Strokes are at least 0.3 tile widths long, so well over a third reach over an edge.
        EXPECT_GT(double(crossing), 0.3 * double(tam.strokes.size()))
            << crossing << " of " << tam.strokes.size() << " strokes cross an edge";
    }
}

TEST_P(BakeInvariants, SeamIsInvisible) {
    const Tam& tam = gpu();
    const uint32_t size = tam.spec.finestSize;
    const uint32_t finest = tam.mipOfLevel(tam.spec.levelCount - 1);
    // Darkest tone: across the wrap (last ↔ first column/row) the image changes no more than
    // between neighbouring columns/rows inside it.
    const auto dark = tam.image(tam.toneCount - 1, finest);
    for (bool columns : {true, false}) {
        double interior = 0;
        for (uint32_t i = 0; i + 1 < size; ++i)
            interior += lineDifference(dark, size, i, i + 1, columns);
        interior /= size - 1;
        const double wrap = lineDifference(dark, size, size - 1, 0, columns);
        EXPECT_GT(interior, 0.0);
        EXPECT_LE(wrap, 2.0 * interior)
            << (columns ? "columns" : "rows") << ": wrap " << wrap << ", interior " << interior;
    }
    if (tam.spec.style == HatchStyle::Stipple)
        return;
    // Lightest tone: first layer only, nearly horizontal, so columns far apart differ a lot
    // while a stroke that continues over the edge keeps the wrap neighbours alike. Strokes cut
    // at the edge would make the last and the first column as unrelated as distant ones.
    const auto light = tam.image(0, finest);
    double distant = 0;
    for (uint32_t i = 0; i < size; ++i)
        distant += lineDifference(light, size, i, (i + size / 2) % size, true);
    distant /= size;
    const double wrap = lineDifference(light, size, size - 1, 0, true);
    EXPECT_LT(wrap, 0.5 * distant) << "wrap " << wrap << ", distant columns " << distant;
}

TEST_P(BakeInvariants, Deterministic) {
    TamSpec spec = smallSpec(GetParam());
    const std::optional<Tam> again = bakeOnGpu(spec);
    ASSERT_TRUE(again.has_value());
    EXPECT_TRUE(again->texels == gpu().texels) << "a second GPU bake differs";
    EXPECT_TRUE(again->strokes == gpu().strokes) << "a second GPU bake chose other strokes";

    spec.seed += 1;
    const std::optional<Tam> reseeded = bakeOnGpu(spec);
    ASSERT_TRUE(reseeded.has_value());
    EXPECT_FALSE(reseeded->texels == gpu().texels) << "the seed does not change the bake";
}

TEST_P(BakeInvariants, SmallMipsAreBoxFiltered) {
    const Tam& tam = gpu();
    ASSERT_EQ(tam.mipSize(tam.mipCount - 1), 1u) << "the mip chain must end at 1x1";
    ASSERT_GT(tam.mipCount, tam.spec.levelCount);
    for (uint32_t mip = tam.spec.levelCount; mip < tam.mipCount; ++mip)
        for (uint32_t t = 0; t < tam.toneCount; ++t) {
            const auto src = tam.image(t, mip - 1);
            const auto dst = tam.image(t, mip);
            const uint32_t size = tam.mipSize(mip);
            const uint32_t srcSize = 2 * size;
            for (uint32_t y = 0; y < size; ++y)
                for (uint32_t x = 0; x < size; ++x) {
                    const size_t i = size_t(2 * y) * srcSize + 2 * x;
                    const uint32_t sum =
                        src[i] + src[i + 1] + src[i + srcSize] + src[i + srcSize + 1];
                    ASSERT_EQ(dst[size_t(y) * size + x], (sum + 2) / 4)
                        << "mip " << mip << ", tone " << t << ", pixel " << x << "," << y;
                }
        }
}

std::string styleName(const ::testing::TestParamInfo<HatchStyle>& info) {
    return toString(info.param);
}

INSTANTIATE_TEST_SUITE_P(AllStyles, BakeInvariants,
                         ::testing::Values(HatchStyle::Parallel, HatchStyle::Cross90,
                                           HatchStyle::Cross45, HatchStyle::Cross25,
                                           HatchStyle::Custom, HatchStyle::Stipple),
                         styleName);

} // namespace
