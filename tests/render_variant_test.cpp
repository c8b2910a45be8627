// White-box tests of how a frame's options become a pipeline variant and uniforms: the light
// counts per type that the shaders' unrolled light loops are specialised for, the specular
// and light-colour switches, and the type-sorted light packing those loops rely on.
#include "render_uniforms.hpp"
#include "render_variant.hpp"

#include <gtest/gtest.h>

#include <set>
#include <vector>

namespace {

using namespace hatch;
using namespace hatch::detail;

Light lightOf(LightType type) {
    Light l;
    l.type = type;
    return l;
}

PipelineVariant variantFor(const Shading& shading, const std::vector<Light>& lights) {
    return chooseVariant(shading, lights, {}, 8);
}

TEST(PipelineVariants, CountTheLightsOfEachType) {
    const std::vector<Light> lights = {
        lightOf(LightType::Spot), lightOf(LightType::Directional), lightOf(LightType::Point),
        lightOf(LightType::Spot), lightOf(LightType::Directional), lightOf(LightType::Spot),
    };
    const PipelineVariant v = variantFor({}, lights);
    EXPECT_EQ(v.directionalLights, 2u);
    EXPECT_EQ(v.pointLights, 1u);
    EXPECT_EQ(v.spotLights, 3u);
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
    Shading s;
    s.specularStrength = 0.5f;
    s.lookup = LookupSource::Diffuse;
    EXPECT_FALSE(variantFor(s, {}).specular) << "hatching from the diffuse term only";
    s.lookup = LookupSource::DiffuseAndSpecular;
    EXPECT_TRUE(variantFor(s, {}).specular);
    s.lookup = LookupSource::Specular;
    EXPECT_TRUE(variantFor(s, {}).specular);
    s.lookup = LookupSource::Diffuse;
    s.plainPhong = true;
    EXPECT_TRUE(variantFor(s, {}).specular) << "Phong shows its highlights";
    s.specularStrength = 0;
    EXPECT_FALSE(variantFor(s, {}).specular);
    s.plainPhong = false;
    s.lookup = LookupSource::DiffuseAndSpecular;
    EXPECT_FALSE(variantFor(s, {}).specular);
}

TEST(PipelineVariants, LightColoursOnlyWhenHatchingShowsThem) {
    Shading s;
    EXPECT_FALSE(variantFor(s, {}).lightColors);
    s.showLightColors = true;
    EXPECT_TRUE(variantFor(s, {}).lightColors);
    s.plainPhong = true; // Phong multiplies by the light colours in its own code
    EXPECT_FALSE(variantFor(s, {}).lightColors);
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
    auto packed = packFrame(frame, 8, {64, 64});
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
    auto packed = packFrame(frame, 8, {64, 64});
    ASSERT_FALSE(packed.ok());
    EXPECT_NE(packed.error().message.find("unknown type"), std::string::npos);
}

} // namespace
