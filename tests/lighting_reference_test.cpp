// The illumination model (GUIDE §5, thesis §5.1) against a CPU reference: a plane rendered in
// plain Phong under directional, point and spot lights, in any order and any mix of types,
// must match the formulas pixel for pixel. Each mix of light types is its own pipeline
// variant with its own shader code per type, so every type and count is checked.
#include "hatch/mesh.hpp"
#include "renderer_fixture.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

namespace hatch::test {
namespace {

using Vec3 = std::array<float, 3>;

Vec3 sub(const Vec3& a, const Vec3& b) {
    return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
}
float dot(const Vec3& a, const Vec3& b) {
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
Vec3 scaled(const Vec3& a, float s) {
    return {a[0] * s, a[1] * s, a[2] * s};
}
Vec3 normalized(const Vec3& a) {
    return scaled(a, 1.0f / std::sqrt(dot(a, a)));
}
float smoothstep(float edge0, float edge1, float x) {
    const float t = std::clamp((x - edge0) / (edge1 - edge0), 0.0f, 1.0f);
    return t * t * (3 - 2 * t);
}

// Light strength at p and the unit direction towards the light, as documented in
// hatch/renderer.hpp: point and spot lights are at full strength up to attenuationStart and
// fade (smoothstep) to zero at the range; spot lights fade from the inner to the outer cone.
float strengthAt(const Light& light, const Vec3& p, Vec3& toLight) {
    const Vec3 direction = normalized({light.direction[0], light.direction[1], light.direction[2]});
    if (light.type == LightType::Directional) {
        toLight = scaled(direction, -1);
        return light.intensity;
    }
    const Vec3 d = sub({light.position[0], light.position[1], light.position[2]}, p);
    const float dist = std::sqrt(dot(d, d));
    toLight = scaled(d, 1 / dist);
    const float span = light.range - light.attenuationStart;
    const float beyond = std::max(dist - light.attenuationStart, 0.0f);
    float strength = light.intensity * smoothstep(0, 1, 1 - beyond * beyond / (span * span));
    if (light.type == LightType::Spot)
        strength *= smoothstep(light.spotOuterCos, light.spotInnerCos, -dot(toLight, direction));
    return strength;
}

// Plain Phong at p with normal n: ambient + Σ (diffuse · albedo + specular) · light colour.
Vec3 phong(const Shading& s, std::span<const Light> lights, const Vec3& p, const Vec3& n,
           const Vec3& eye) {
    Vec3 c = scaled({s.ambientColor[0], s.ambientColor[1], s.ambientColor[2]}, s.ambientStrength);
    const Vec3 view = normalized(sub(eye, p));
    for (const Light& light : lights) {
        Vec3 toLight;
        const float strength = strengthAt(light, p, toLight);
        const float nl = dot(toLight, n);
        const float diff = std::max(0.0f, nl) * strength * s.diffuseStrength;
        const Vec3 r = sub(scaled(n, 2 * nl), toLight); // reflect(-toLight, n)
        const float spec = nl > 0 ? std::pow(std::max(0.0f, dot(r, view)), s.specularIndex) *
                                        strength * s.specularStrength
                                  : 0;
        for (int i = 0; i < 3; ++i)
            c[i] += (diff + spec) * light.color[i];
    }
    return c;
}

class LightingReferenceTest : public RendererFixture {
protected:
    void SetUp() override {
        RendererFixture::SetUp();
        auto plane = renderer_->uploadMesh(makePlane(8, 2.0f));
        ASSERT_TRUE(plane.ok()) << plane.error().message;
        plane_ = *plane;
        shading_.plainPhong = true;
        shading_.ambientStrength = 0.05f;
        shading_.diffuseStrength = 0.7f;
        shading_.specularStrength = 0.4f;
        shading_.specularIndex = 12;
    }

    // The plane y = 0 (x, z in [-1, 1]) seen straight from above through an orthographic
    // view that fills the target: pixel centre (px, py) shows world point (x, 0, z) with x, z
    // the centre's NDC coordinates. The eye for specular is a point above the plane.
    std::vector<uint8_t> renderPlane(std::span<const Light> lights) {
        FrameParams frame;
        // Column-major: clip = (x, z, 0.5 - 0.1 y, 1), so the plane's front faces the view.
        const float view[16] = {1, 0, 0, 0, 0, 0, -0.1f, 0, 0, 1, 0, 0, 0, 0, 0.5f, 1};
        std::copy(std::begin(view), std::end(view), frame.camera.view);
        std::copy(kEye.begin(), kEye.end(), frame.camera.position);
        frame.shading = shading_;
        frame.lights = lights;
        DrawItem item;
        item.mesh = plane_;
        auto pixels = offscreen_->render([&](VkCommandBuffer cmd) {
            auto r = renderer_->draw(cmd, offscreen_->target(), frame, std::span(&item, 1));
            EXPECT_TRUE(r.ok()) << r.error().message;
        });
        EXPECT_TRUE(pixels.ok()) << pixels.error().message;
        return pixels ? *pixels : std::vector<uint8_t>{};
    }

    // The largest difference (in 1/255) between the rendered plane and the reference, over
    // every pixel and colour channel.
    int largestError(std::span<const Light> lights, const std::vector<uint8_t>& rgba) const {
        int worst = 0;
        for (uint32_t py = 0; py < kSize; ++py)
            for (uint32_t px = 0; px < kSize; ++px) {
                const float x = (float(px) + 0.5f) / kSize * 2 - 1;
                const float z = (float(py) + 0.5f) / kSize * 2 - 1;
                const Vec3 c = phong(shading_, lights, {x, 0, z}, {0, 1, 0}, kEye);
                for (int i = 0; i < 3; ++i) {
                    const int expected = int(std::lround(std::clamp(c[i], 0.0f, 1.0f) * 255));
                    const int actual = rgba[(size_t(py) * kSize + px) * 4 + size_t(i)];
                    worst = std::max(worst, std::abs(actual - expected));
                }
            }
        return worst;
    }

    static constexpr Vec3 kEye = {0.2f, 2.5f, 0.3f};
    MeshId plane_ = 0;
    Shading shading_;
};

Light directional(const Vec3& direction, const Vec3& color, float intensity) {
    Light l;
    l.type = LightType::Directional;
    std::copy(direction.begin(), direction.end(), l.direction);
    std::copy(color.begin(), color.end(), l.color);
    l.intensity = intensity;
    return l;
}

Light point(const Vec3& position, const Vec3& color, float start, float range) {
    Light l;
    l.type = LightType::Point;
    std::copy(position.begin(), position.end(), l.position);
    std::copy(color.begin(), color.end(), l.color);
    l.intensity = 0.9f;
    l.attenuationStart = start;
    l.range = range;
    return l;
}

Light spot(const Vec3& position, const Vec3& direction, const Vec3& color) {
    Light l = point(position, color, 0.3f, 3.0f);
    l.type = LightType::Spot;
    std::copy(direction.begin(), direction.end(), l.direction);
    l.spotInnerCos = 0.97f;
    l.spotOuterCos = 0.85f;
    return l;
}

// The reference is evaluated at pixel centres in float; the GPU interpolates the position
// across the plane, so a couple of 1/255 steps separate them at most.
constexpr int kTolerance = 2;

TEST_F(LightingReferenceTest, EachLightTypeMatchesTheFormulas) {
    const std::vector<std::vector<Light>> cases = {
        {directional({-0.3f, -1, 0.2f}, {1, 0.9f, 0.8f}, 0.8f)},
        {point({0.3f, 0.6f, -0.2f}, {0.8f, 1, 0.9f}, 0.2f, 1.4f)},
        {spot({-0.2f, 1.2f, 0.1f}, {0.1f, -1, -0.1f}, {1, 1, 0.7f})},
    };
    for (const auto& lights : cases) {
        const auto rgba = renderPlane(lights);
        ASSERT_EQ(rgba.size(), size_t(kSize) * kSize * 4);
        EXPECT_LE(largestError(lights, rgba), kTolerance) << "light type " << int(lights[0].type);
    }
}

TEST_F(LightingReferenceTest, MixedLightsInAnyOrderMatchTheFormulas) {
    const Light d1 = directional({-0.3f, -1, 0.2f}, {0.5f, 0.4f, 0.3f}, 0.5f);
    const Light d2 = directional({0.5f, -0.6f, -0.4f}, {0.2f, 0.3f, 0.5f}, 0.4f);
    const Light p1 = point({0.5f, 0.5f, 0.4f}, {0.6f, 0.3f, 0.2f}, 0.1f, 1.2f);
    const Light p2 = point({-0.6f, 0.4f, -0.3f}, {0.2f, 0.5f, 0.3f}, 0.4f, 1.5f);
    const Light s1 = spot({0.1f, 1.0f, -0.5f}, {0, -1, 0.3f}, {0.4f, 0.4f, 0.6f});
    const Light s2 = spot({-0.4f, 1.1f, 0.5f}, {0.2f, -1, -0.2f}, {0.5f, 0.5f, 0.2f});
    // Types interleaved, in several orders and counts (up to kMaxLights).
    const std::vector<std::vector<Light>> cases = {
        {s1, d1, p1},
        {p1, s1, d1},
        {p2, d2, s2, p1, d1, s1},
        {s1, s2, p1, p2, d1, d2, s1, p2},
    };
    std::vector<uint8_t> firstOrder;
    for (const auto& lights : cases) {
        const auto rgba = renderPlane(lights);
        ASSERT_EQ(rgba.size(), size_t(kSize) * kSize * 4);
        EXPECT_LE(largestError(lights, rgba), kTolerance) << lights.size() << " lights";
        if (firstOrder.empty())
            firstOrder = rgba;
        else if (lights.size() == 3) {
            int largest = 0;
            for (size_t i = 0; i < rgba.size(); ++i)
                largest = std::max(largest, std::abs(int(rgba[i]) - int(firstOrder[i])));
            EXPECT_LE(largest, 1) << "the same three lights in another order";
        }
    }
}

TEST_F(LightingReferenceTest, NoLightsLeavesAmbientOnly) {
    const auto rgba = renderPlane({});
    ASSERT_EQ(rgba.size(), size_t(kSize) * kSize * 4);
    EXPECT_LE(largestError({}, rgba), 1);
    EXPECT_EQ(rgba[0], std::lround(shading_.ambientStrength * 255));
}

} // namespace
} // namespace hatch::test
