// Bake quality (docs/quality.md): the candidate search spreads strokes more evenly than random
// placement, and the GPU baker is clean under synchronization validation.
#include "hatch/bake/metrics.hpp"

#include "vulkan_fixture.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <optional>

using namespace hatch::bake;

namespace {

/// 128 px, 2 TAM levels, 4 tones: the 128 and 64 px cells of the tones lighter than 0.5
/// count for uniformity.
TamSpec uniformitySpec(HatchStyle style, uint32_t candidates) {
    TamSpec spec;
    spec.finestSize = 128;
    spec.levelCount = 2;
    spec.toneCount = 4;
    spec.style = style;
    spec.candidates = candidates;
    spec.candidatesDark = candidates;
    return spec;
}

/// Mean uniformity CV (σ = size/16) of the bake of `spec`, or nullopt (test failed) on error.
std::optional<TamQuality> qualityOf(const TamSpec& spec) {
    const std::optional<Tam> tam = hatch::test::bakeOnCpu(spec);
    if (!tam)
        return std::nullopt;
    return measureQuality(*tam);
}

class Uniformity : public ::testing::TestWithParam<HatchStyle> {};

TEST_P(Uniformity, SearchBeatsRandomPlacement) {
    const std::optional<TamQuality> searched = qualityOf(uniformitySpec(GetParam(), 300));
    const std::optional<TamQuality> random = qualityOf(uniformitySpec(GetParam(), 1));
    ASSERT_TRUE(searched && random);
    ASSERT_GT(searched->uniformityCells, 0u);
    ASSERT_EQ(searched->uniformityCells, random->uniformityCells);
    ASSERT_GT(random->meanUniformityCv, 0.0);
    const double ratio = searched->meanUniformityCv / random->meanUniformityCv;
    std::printf("uniformity %s: CV %.4f with 300 candidates, %.4f with 1, ratio %.3f\n",
                toString(GetParam()), searched->meanUniformityCv, random->meanUniformityCv, ratio);
    RecordProperty("uniformity_ratio", std::to_string(ratio));
    EXPECT_LE(ratio, 0.6);
}

std::string styleName(const ::testing::TestParamInfo<HatchStyle>& info) {
    return toString(info.param);
}

INSTANTIATE_TEST_SUITE_P(Styles, Uniformity,
                         ::testing::Values(HatchStyle::Parallel, HatchStyle::Cross90), styleName);

class GpuQuality : public hatch::test::VulkanTest {};

// The uniformity figures above come from the CPU baker; the GPU bakes the same TAM.
TEST_F(GpuQuality, UniformitySpecBakesLikeTheCpu) {
    const TamSpec spec = uniformitySpec(HatchStyle::Parallel, 300);
    const std::optional<Tam> gpu = hatch::test::bakeOnGpu(spec);
    const std::optional<Tam> cpu = hatch::test::bakeOnCpu(spec);
    ASSERT_TRUE(gpu && cpu);
    EXPECT_TRUE(gpu->texels == cpu->texels) << "texels differ";
    EXPECT_TRUE(gpu->strokes == cpu->strokes) << "stroke records differ";
}

// One bake on a context with synchronization validation: any hazard fails the test (TearDown).
TEST_F(GpuQuality, SynchronizationValidationIsClean) {
    hatch::HeadlessContext& context = hatch::test::syncValidationContext();
    auto baker = GpuBaker::create(context.handles());
    ASSERT_TRUE(baker.ok()) << baker.error().message;
    TamSpec spec = hatch::test::smallSpec(HatchStyle::Cross90);
    spec.toneCount = 3;
    auto profile = resolveProfile(spec);
    ASSERT_TRUE(profile.ok()) << profile.error().message;
    auto tam = baker->bake(spec, profile.value());
    ASSERT_TRUE(tam.ok()) << tam.error().message;
    const std::optional<Tam> cpu = hatch::test::bakeOnCpu(spec);
    ASSERT_TRUE(cpu.has_value());
    EXPECT_TRUE(tam->texels == cpu->texels);
}

} // namespace
