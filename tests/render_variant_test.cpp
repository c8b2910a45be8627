// White-box tests of how a frame's options become a pipeline variant and uniforms: the light
// counts per type that the shaders' unrolled light loops are specialised for, the specular
// and light-colour switches, and the type-sorted light packing those loops rely on.
#include "render/uniforms.hpp"
#include "render/variant.hpp"

#include <gtest/gtest.h>

#include <set>
#include <string>
#include <vector>

namespace {

using namespace hatch;
using namespace hatch::detail;

Light lightOf(LightType type) {
    Light l;
    l.type = type;
    return l;
}

PipelineVariant variantFor(const Material& material, const std::vector<Light>& lights) {
    return chooseVariant(material, countLights(lights), {}, 8, boxFilterFirstMip(material, 128));
}

TEST(PipelineVariants, CountTheLightsOfEachType) {
    const std::vector<Light> lights = {
        lightOf(LightType::Spot), lightOf(LightType::Directional), lightOf(LightType::Point),
        lightOf(LightType::Spot), lightOf(LightType::Directional), lightOf(LightType::Spot),
    };
    const PipelineVariant v = variantFor({}, lights);
    EXPECT_EQ(v.lights.directional, 2u);
    EXPECT_EQ(v.lights.point, 1u);
    EXPECT_EQ(v.lights.spot, 3u);
    const SpecializationValues values = specializationValues(v);
    EXPECT_EQ(values.directionalLights, 2u);
    EXPECT_EQ(values.pointLights, 1u);
    EXPECT_EQ(values.spotLights, 3u);
}

TEST(PipelineVariants, EveryMixOfLightTypesHasItsOwnKey) {
    std::set<uint32_t> keys;
    size_t mixes = 0;
    for (uint32_t d = 0; d <= kMaxLights; ++d)
        for (uint32_t p = 0; d + p <= kMaxLights; ++p)
            for (uint32_t s = 0; d + p + s <= kMaxLights; ++s) {
                std::vector<Light> lights;
                lights.insert(lights.end(), d, lightOf(LightType::Directional));
                lights.insert(lights.end(), p, lightOf(LightType::Point));
                lights.insert(lights.end(), s, lightOf(LightType::Spot));
                keys.insert(variantFor({}, lights).key());
                ++mixes;
            }
    EXPECT_EQ(keys.size(), mixes);
    EXPECT_EQ(mixes, 165u); // C(8 + 3, 3)
}

TEST(PipelineVariants, SpecularOnlyWhereItCanReachTheImage) {
    Material s;
    s.specularStrength = 0.5f;
    s.lookup = LookupSource::Diffuse;
    EXPECT_FALSE(variantFor(s, {}).specular) << "hatching from the diffuse term only";
    s.lookup = LookupSource::DiffuseAndSpecular;
    EXPECT_TRUE(variantFor(s, {}).specular);
    s.lookup = LookupSource::Specular;
    EXPECT_TRUE(variantFor(s, {}).specular);
    s.lookup = LookupSource::Diffuse;
    s.hatching = false;
    EXPECT_FALSE(variantFor(s, {}).specular) << "no-hatch mode shows the (diffuse) lookup";
    s.lookup = LookupSource::DiffuseAndSpecular;
    EXPECT_TRUE(variantFor(s, {}).specular) << "… or the lookup with its highlights";
    s.specularStrength = 0;
    EXPECT_FALSE(variantFor(s, {}).specular);
    s.hatching = true;
    EXPECT_FALSE(variantFor(s, {}).specular);
}

TEST(PipelineVariants, LightColoursWheneverTheMaterialShowsThem) {
    Material s;
    EXPECT_FALSE(variantFor(s, {}).lightColors);
    s.showLightColors = true;
    EXPECT_TRUE(variantFor(s, {}).lightColors);
    s.hatching = false; // the same colour composition without hatching
    EXPECT_TRUE(variantFor(s, {}).lightColors);
}

TEST(PipelineVariants, ToneEvaluationAndNoHatchChooseTheShadingPath) {
    Material s;
    s.tone = ToneEvaluation::PerVertex;
    EXPECT_EQ(variantFor(s, {}).path, ShadingPath::PerVertex);
    s.tone = ToneEvaluation::PerFragment;
    EXPECT_EQ(variantFor(s, {}).path, ShadingPath::PerFragment);
    s.tone = ToneEvaluation::Filtered;
    EXPECT_EQ(variantFor(s, {}).path, ShadingPath::Filtered);
    s.tone = ToneEvaluation::InterpolatedLookup;
    EXPECT_EQ(variantFor(s, {}).path, ShadingPath::InterpolatedLookup);
    s.hatching = false;
    EXPECT_EQ(variantFor(s, {}).path, ShadingPath::NoHatch);
    // A hatched surface texture varies inside faces: per-vertex weights cannot carry it.
    s.hatching = true;
    s.tone = ToneEvaluation::PerVertex;
    s.surface = SurfaceTexture::Hatched;
    const ItemTraits textured{true, false, true};
    EXPECT_EQ(chooseVariant(s, {}, textured, 8, boxFilterFirstMip(s, 128)).path,
              ShadingPath::InterpolatedLookup);
    s.surface = SurfaceTexture::AsIs;
    EXPECT_EQ(chooseVariant(s, {}, textured, 8, boxFilterFirstMip(s, 128)).path,
              ShadingPath::PerVertex);
}

// The box-filter switch by cell size (thesis §6.2.5: "levels of 32×32 and smaller are
// replaced"): the first replaced mip counts down from the finest size.
TEST(PipelineVariants, BoxFilterCellSizeCountsFromTheFinestLevel) {
    Material s;
    EXPECT_GE(boxFilterFirstMip(s, 256), 1000.0f) << "0 replaces nothing";
    s.boxFilterCellSize = 256;
    EXPECT_EQ(boxFilterFirstMip(s, 256), 0.0f);
    s.boxFilterCellSize = 32;
    EXPECT_EQ(boxFilterFirstMip(s, 256), 3.0f); // 256, 128, 64, then 32
    EXPECT_EQ(boxFilterFirstMip(s, 64), 1.0f);
    // A switch past the coarsest mip the sampler can reach compiles no box blend at all.
    Material none;
    EXPECT_FALSE(chooseVariant(none, {}, {}, 9, boxFilterFirstMip(none, 256)).boxBlend);
    EXPECT_TRUE(chooseVariant(s, {}, {}, 9, boxFilterFirstMip(s, 256)).boxBlend);
    s.hatching = false;
    EXPECT_FALSE(chooseVariant(s, {}, {}, 9, boxFilterFirstMip(s, 256)).boxBlend);
}

TEST(MaterialPacking, RefusesTheSpecularTrapAndBadCellSizes) {
    const TamShape tam{64, 6, 7};
    Material m;
    m.lookup = LookupSource::Specular;
    ASSERT_TRUE(packMaterial(m, tam, 0).ok()) << "specular strength 1 by default";
    m.specularStrength = 0;
    const auto trap = packMaterial(m, tam, 3);
    ASSERT_FALSE(trap.ok());
    EXPECT_NE(trap.error().message.find("material 3"), std::string::npos);
    m.lookup = LookupSource::DiffuseAndSpecular;
    EXPECT_TRUE(packMaterial(m, tam, 0).ok());
    m.boxFilterCellSize = 24; // not a power of two
    EXPECT_FALSE(packMaterial(m, tam, 0).ok());
    m.boxFilterCellSize = 128; // larger than the TAM
    EXPECT_FALSE(packMaterial(m, tam, 0).ok());
    m.boxFilterCellSize = 16;
    m.boxFilterTransition = BoxFilterTransition::Hard;
    const auto packed = packMaterial(m, tam, 0);
    ASSERT_TRUE(packed.ok()) << packed.error().message;
    EXPECT_EQ(packed->sampling[1], 2.0f); // mip 2 of 64 holds the 16-texel cells
    EXPECT_EQ(packed->sampling[2], 6.0f); // the TAM's tones
    EXPECT_EQ(packed->sampling[3], 1.0f); // hard
    m.boxFilterTransition = BoxFilterTransition::Crossfade;
    EXPECT_EQ(packMaterial(m, tam, 0)->sampling[3], 0.0f);
}

TEST(LightPacking, LightsAreSortedByTypeAndPackedForTheirTypesCode) {
    Light spot = lightOf(LightType::Spot);
    spot.position[0] = 3;
    spot.direction[0] = 0;
    spot.direction[1] = 0;
    spot.direction[2] = -2; // not unit: packed normalised
    spot.attenuationStart = 1;
    spot.range = 3;
    spot.spotInnerCos = 0.9f;
    spot.spotOuterCos = 0.7f;
    Light directional = lightOf(LightType::Directional);
    directional.direction[0] = 0;
    directional.direction[1] = -4;
    directional.direction[2] = 0;
    directional.intensity = 0.25f;
    Light point = lightOf(LightType::Point);
    point.position[1] = 2;
    point.attenuationStart = 0.5f;
    point.range = 2.5f;
    const std::vector<Light> lights = {spot, point, directional};
    FrameParams frame;
    frame.lights = lights;
    auto packed = packView(frame, {64, 64});
    ASSERT_TRUE(packed.ok()) << packed.error().message;
    const LightUniform& first = packed->lights[0];
    const LightUniform& second = packed->lights[1];
    const LightUniform& third = packed->lights[2];

    // Directional first: the unit direction towards the light, and its intensity.
    EXPECT_FLOAT_EQ(first.position[1], 1.0f);
    EXPECT_FLOAT_EQ(first.color[3], 0.25f);
    // Then the point light: position, attenuation start and 1 / (range - start)².
    EXPECT_FLOAT_EQ(second.position[1], 2.0f);
    EXPECT_FLOAT_EQ(second.falloff[0], 0.5f);
    EXPECT_FLOAT_EQ(second.falloff[1], 0.25f);
    // Then the spot light, whose cone maps cos · z + w to 0 at the outer edge, 1 at the inner.
    EXPECT_FLOAT_EQ(third.position[0], 3.0f);
    EXPECT_FLOAT_EQ(third.direction[2], -1.0f);
    EXPECT_FLOAT_EQ(third.falloff[1], 0.25f);
    EXPECT_NEAR(0.7f * third.falloff[2] + third.falloff[3], 0.0f, 1e-5f);
    EXPECT_NEAR(0.9f * third.falloff[2] + third.falloff[3], 1.0f, 1e-5f);
}

TEST(LightPacking, AnUnknownLightTypeIsAnError) {
    Light odd;
    odd.type = static_cast<LightType>(7);
    FrameParams frame;
    frame.lights = std::span(&odd, 1);
    auto packed = packView(frame, {64, 64});
    ASSERT_FALSE(packed.ok());
    EXPECT_NE(packed.error().message.find("unknown type"), std::string::npos);
}

} // namespace
