// The shading model (thesis §5.1–5.2) against a CPU reference. A plane seen straight from
// above in no-hatch mode, where the image is the lookup value as a continuous grey composed
// with the ink and paper, object and light colours, must match the formulas pixel for pixel,
// under directional, point and spot lights in any order and mix, for every lookup source and
// max/sum choice, with the ambient colour, strength and scale. Hatched with a flat TAM (each
// tone one constant grey), the Appendix B blend and the colour composition are computable
// too; and on a coarse sphere Praun's per-vertex blend weights, interpolated over each face,
// are checked against a CPU rasterisation of the same triangles. Each mix of light types is
// its own pipeline variant with its own shader code per type, so every type and count is
// checked.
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

float luminance(const float* c) {
    return 0.2126f * c[0] + 0.7152f * c[1] + 0.0722f * c[2];
}

/// The frame-wide inputs of the reference.
struct Scene {
    std::span<const Light> lights;
    Vec3 ambientColor = {1, 1, 1};
    float ambientStrength = 0;
    Vec3 eye = {0, 0, 0};
};

/// The hatch lookup value at p with unit normal n (render_common.glsl, hatchLookup): per light
/// the diffuse term, the specular term or both, combined by max or sum, optionally scaled by
/// the object colour's luminance, plus the ambient strength × scale; and the light colour, the
/// ambient colour × strength × scale plus Σ colour × intensity × attenuation.
float lookupAt(const Material& m, const Scene& scene, const float* objectColor, const Vec3& p,
               const Vec3& n, Vec3& tint) {
    const float ambient = scene.ambientStrength * m.ambientScale;
    tint = scaled(scene.ambientColor, ambient);
    const Vec3 view = normalized(sub(scene.eye, p));
    float value = 0;
    for (const Light& light : scene.lights) {
        Vec3 toLight;
        const float strength = strengthAt(light, p, toLight);
        const float nl = dot(toLight, n);
        const float diff = std::max(0.0f, nl) * strength * m.diffuseStrength;
        const Vec3 r = sub(scaled(n, 2 * nl), toLight); // reflect(-toLight, n)
        const float spec = nl > 0 ? std::pow(std::max(0.0f, dot(r, view)), m.specularIndex) *
                                        strength * m.specularStrength
                                  : 0;
        const float v = m.lookup == LookupSource::Diffuse    ? diff
                        : m.lookup == LookupSource::Specular ? spec
                                                             : diff + spec;
        value = m.combine == LightCombine::Max ? std::max(value, v) : value + v;
        for (int i = 0; i < 3; ++i)
            tint[size_t(i)] += light.color[i] * strength;
    }
    if (m.objectColorInLookup)
        value *= luminance(objectColor);
    return value + ambient;
}

/// A TAM whose tones are each one constant grey (0…1, light to dark as given), so the hatched
/// value h of a blend is computable: `greys[t]` is tone t.
struct FlatTam {
    std::vector<float> greys;
    std::vector<uint8_t> texels;
    static constexpr uint32_t kSize = 4, kMips = 3;

    explicit FlatTam(std::vector<float> tones) : greys(std::move(tones)) {
        for (float& g : greys) // what the R8 texels hold
            g = float(std::lround(g * 255)) / 255.0f;
        for (uint32_t mip = 0; mip < kMips; ++mip)
            for (float g : greys)
                texels.insert(texels.end(), size_t(kSize >> mip) * (kSize >> mip),
                              uint8_t(std::lround(g * 255)));
    }
    TamTexture texture() const { return {kSize, uint32_t(greys.size()), kMips, texels}; }
    /// Tone j of the blend's extended list: white for j = 0, tone j - 1 after.
    float extended(int j) const { return j <= 0 ? 1.0f : greys[size_t(j - 1)]; }

    /// Appendix B: the tone coordinate u = (1 − lookup)(T + 1) − 1, clamped to [0, T], falls
    /// between blend entries k and k + 1 (entry 0 white) with weight w on the darker.
    void weights(float lookup, int& k, float& w) const {
        const float tones = float(greys.size());
        const float u = std::clamp((1 - lookup) * (tones + 1) - 1, 0.0f, tones);
        const float ceiling = std::max(std::ceil(u), 1.0f) - 1.0f;
        k = int(ceiling);
        w = u - ceiling;
    }
    /// The hatched value of a pixel whose lookup is `lookup` (per-fragment blend).
    float blend(float lookup) const {
        int k;
        float w;
        weights(lookup, k, w);
        return (1 - w) * extended(k) + w * extended(k + 1);
    }
};

/// The colour of a pixel with hatch value h (0 ink … 1 paper) and light colour `tint`
/// (hatch_fragment.glsl): h · paper + (1 − h) · ink, times the object colour and the light
/// colour where the material shows them.
Vec3 compose(const Material& m, float h, const float* objectColor, const Vec3& tint) {
    Vec3 c;
    for (size_t i = 0; i < 3; ++i) {
        c[i] = h * m.hatchBackground[i] + (1 - h) * m.hatchForeground[i];
        if (m.showObjectColor)
            c[i] *= objectColor[i];
        if (m.showLightColors)
            c[i] *= tint[i];
    }
    return c;
}

int toByte(float v) {
    return int(std::lround(std::clamp(v, 0.0f, 1.0f) * 255));
}

class LightingReferenceTest : public RendererFixture {
protected:
    void SetUp() override {
        RendererFixture::SetUp();
        if (HasFatalFailure())
            return;
        auto plane = renderer_->uploadMesh(makePlane(8, 2.0f));
        ASSERT_TRUE(plane.ok()) << plane.error().message;
        plane_ = *plane;
        auto flat = renderer_->createTam(flatTam_.texture());
        ASSERT_TRUE(flat.ok()) << flat.error().message;
        flatTamId_ = *flat;
        material_.tam = flatTamId_;
        material_.hatching = false;
        material_.diffuseStrength = 0.7f;
        material_.specularStrength = 0.4f;
        material_.specularIndex = 12;
        material_.lookup = LookupSource::DiffuseAndSpecular;
        material_.combine = LightCombine::Sum;
        material_.showLightColors = true;
        scene_.ambientStrength = 0.05f;
        scene_.eye = kEye;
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
        std::copy(scene_.ambientColor.begin(), scene_.ambientColor.end(), frame.ambientColor);
        frame.ambientStrength = scene_.ambientStrength;
        frame.materials = std::span(&material_, 1);
        frame.lights = lights;
        DrawItem item;
        item.mesh = plane_;
        std::copy(std::begin(objectColor_), std::end(objectColor_), item.objectColor);
        return renderFrame(frame, std::span(&item, 1));
    }

    /// The reference colour of world point (x, 0, z).
    Vec3 expectedAt(std::span<const Light> lights, float x, float z) const {
        Scene scene = scene_;
        scene.lights = lights;
        Vec3 tint;
        const float lookup = lookupAt(material_, scene, objectColor_, {x, 0, z}, {0, 1, 0}, tint);
        const float h =
            material_.hatching ? flatTam_.blend(lookup) : std::clamp(lookup, 0.0f, 1.0f);
        return compose(material_, h, objectColor_, tint);
    }

    // The largest difference (in 1/255) between the rendered plane and the reference, over
    // every pixel and colour channel.
    int largestError(std::span<const Light> lights, const std::vector<uint8_t>& rgba) const {
        int worst = 0;
        for (uint32_t py = 0; py < kSize; ++py)
            for (uint32_t px = 0; px < kSize; ++px) {
                const float x = (float(px) + 0.5f) / kSize * 2 - 1;
                const float z = (float(py) + 0.5f) / kSize * 2 - 1;
                const Vec3 c = expectedAt(lights, x, z);
                for (int i = 0; i < 3; ++i) {
                    const int actual = rgba[(size_t(py) * kSize + px) * 4 + size_t(i)];
                    worst = std::max(worst, std::abs(actual - toByte(c[size_t(i)])));
                }
            }
        return worst;
    }

    static constexpr Vec3 kEye = {0.2f, 2.5f, 0.3f};
    MeshId plane_ = 0;
    /// Four tones, unevenly spaced so that the blend bends at every interval.
    FlatTam flatTam_{{0.85f, 0.35f, 0.25f, 0.05f}};
    TamId flatTamId_ = 0;
    Material material_; ///< no-hatch (or hatched with the flat TAM)
    Scene scene_;
    float objectColor_[4] = {1, 1, 1, 1};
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
    material_.showLightColors = false;
    const auto rgba = renderPlane({});
    ASSERT_EQ(rgba.size(), size_t(kSize) * kSize * 4);
    EXPECT_LE(largestError({}, rgba), 1);
    EXPECT_EQ(rgba[0], std::lround(scene_.ambientStrength * 255));
}

/// The fraction of pixels whose red, green or blue differs by more than 4 / 255.
double differingFraction(const std::vector<uint8_t>& a, const std::vector<uint8_t>& b) {
    size_t n = 0;
    for (size_t i = 0; i < a.size(); i += 4)
        n += std::abs(int(a[i]) - int(b[i])) > 4 || std::abs(int(a[i + 1]) - int(b[i + 1])) > 4 ||
             std::abs(int(a[i + 2]) - int(b[i + 2])) > 4;
    return double(n) / double(a.size() / 4);
}

// The no-hatch panels of thesis Figs 6.10–6.12: every lookup source with max and with sum
// gives its own image, and each is the reference's lookup value as a grey.
TEST_F(LightingReferenceTest, NoHatchHonoursLookupSourceAndCombine) {
    const std::vector<Light> lights = {
        directional({-0.3f, -1, 0.2f}, {1, 1, 1}, 0.6f),
        point({0.4f, 0.5f, -0.3f}, {1, 1, 1}, 0.1f, 1.5f),
    };
    material_.showLightColors = false;
    material_.specularStrength = 0.9f;
    std::vector<std::vector<uint8_t>> images;
    for (LookupSource lookup :
         {LookupSource::Diffuse, LookupSource::Specular, LookupSource::DiffuseAndSpecular})
        for (LightCombine combine : {LightCombine::Max, LightCombine::Sum}) {
            material_.lookup = lookup;
            material_.combine = combine;
            images.push_back(renderPlane(lights));
            ASSERT_EQ(images.back().size(), size_t(kSize) * kSize * 4);
            EXPECT_LE(largestError(lights, images.back()), kTolerance)
                << "lookup " << int(lookup) << ", combine " << int(combine);
        }
    for (size_t a = 0; a < images.size(); ++a)
        for (size_t b = a + 1; b < images.size(); ++b)
            EXPECT_GT(differingFraction(images[a], images[b]), 0.05)
                << "combinations " << a << " and " << b << " look the same";
}

// Ink and paper, object colour (shown, and in the lookup), light colours, ambient colour and
// the material's ambient scale, without hatching.
TEST_F(LightingReferenceTest, NoHatchComposesTheColoursLikeHatching) {
    const std::vector<Light> lights = {
        directional({-0.3f, -1, 0.2f}, {1, 0.8f, 0.5f}, 0.5f),
        spot({-0.2f, 1.2f, 0.1f}, {0.1f, -1, -0.1f}, {0.4f, 0.6f, 1}),
    };
    scene_.ambientColor = {0.3f, 0.5f, 0.9f};
    scene_.ambientStrength = 0.15f;
    material_.ambientScale = 1.5f;
    material_.hatchForeground[0] = 0.2f, material_.hatchForeground[1] = 0.05f;
    material_.hatchForeground[2] = 0.1f;
    material_.hatchBackground[0] = 1, material_.hatchBackground[1] = 0.95f;
    material_.hatchBackground[2] = 0.8f;
    objectColor_[0] = 0.9f, objectColor_[1] = 0.6f, objectColor_[2] = 0.4f;
    material_.showObjectColor = true;
    const auto shown = renderPlane(lights);
    EXPECT_LE(largestError(lights, shown), kTolerance);
    material_.objectColorInLookup = true;
    const auto inLookup = renderPlane(lights);
    EXPECT_LE(largestError(lights, inLookup), kTolerance);
    EXPECT_GT(differingFraction(shown, inLookup), 0.2);
    material_.ambientScale = 0; // this material ignores the frame's ambient light
    const auto noAmbient = renderPlane(lights);
    EXPECT_LE(largestError(lights, noAmbient), kTolerance);
    EXPECT_GT(differingFraction(inLookup, noAmbient), 0.2);
}

// Hatched with the flat TAM: the Appendix B blend of the tones' greys, then the same colour
// composition, the light colours and the ambient colour included (thesis §5.1.1).
TEST_F(LightingReferenceTest, HatchedOptionsMatchTheBlendOfAFlatTam) {
    const std::vector<Light> lights = {
        directional({-0.3f, -1, 0.2f}, {1, 0.9f, 0.6f}, 0.45f),
        point({0.3f, 0.6f, -0.2f}, {0.6f, 1, 0.7f}, 0.2f, 1.4f),
    };
    material_.hatching = true;
    material_.tone = ToneEvaluation::PerFragment;
    scene_.ambientColor = {0.9f, 0.7f, 1};
    scene_.ambientStrength = 0.1f;
    std::vector<std::vector<uint8_t>> images;
    for (LookupSource lookup : {LookupSource::Diffuse, LookupSource::DiffuseAndSpecular})
        for (LightCombine combine : {LightCombine::Max, LightCombine::Sum}) {
            material_.lookup = lookup;
            material_.combine = combine;
            images.push_back(renderPlane(lights));
            EXPECT_LE(largestError(lights, images.back()), kTolerance)
                << "lookup " << int(lookup) << ", combine " << int(combine);
        }
    for (size_t a = 0; a < images.size(); ++a)
        for (size_t b = a + 1; b < images.size(); ++b)
            EXPECT_GT(differingFraction(images[a], images[b]), 0.02) << a << " vs " << b;
    // The hatched value differs from the no-hatch grey: the blend of uneven tones bends.
    material_.hatching = false;
    EXPECT_GT(differingFraction(images.back(), renderPlane(lights)), 0.2);
}

// --- Praun's per-vertex tone on a coarse sphere -------------------------------------------

/// What the CPU rasteriser needs of a vertex after the vertex stage.
struct ShadedVertex {
    float sx = 0, sy = 0, depth = 0, w = 1; ///< pixel position, NDC depth, clip w
    float lookup = 0;
    float praun = 0; ///< Σ_j weight_j · tone_j: the vertex's share of Praun's blend
    Vec3 normal{};
};

class PerVertexToneTest : public LightingReferenceTest {
protected:
    static constexpr Vec3 kSphereEye = {0, 0, 3};

    void SetUp() override {
        LightingReferenceTest::SetUp();
        if (HasFatalFailure())
            return;
        sphereData_ = makeSphere(12, 6);
        auto sphere = renderer_->uploadMesh(sphereData_);
        ASSERT_TRUE(sphere.ok()) << sphere.error().message;
        sphere_ = *sphere;
        light_ = directional({0.45f, -0.35f, -1}, {1, 1, 1}, 1.0f);
    }

    std::vector<uint8_t> renderSphere(ToneEvaluation tone) {
        Material m;
        m.tam = flatTamId_;
        m.tone = tone;
        m.tiling = 4;
        FrameParams frame;
        frame.camera = cameraAt(kSphereEye, 1.0f);
        frame.lights = std::span(&light_, 1);
        frame.materials = std::span(&m, 1);
        DrawItem item;
        item.mesh = sphere_;
        return renderFrame(frame, std::span(&item, 1));
    }

    /// The vertex stage on the CPU: the same camera matrices, the lookup (diffuse under one
    /// directional light) and Praun's weights turned into the vertex's blended grey.
    std::vector<ShadedVertex> shadeVertices() const {
        const Camera camera = cameraAt(kSphereEye, 1.0f);
        const float* v = camera.view;
        const float* pr = camera.projection;
        Scene scene;
        scene.lights = std::span(&light_, 1);
        scene.eye = kSphereEye;
        Material m;
        const float white[3] = {1, 1, 1};
        std::vector<ShadedVertex> out;
        for (const Vertex& vertex : sphereData_.vertices) {
            const float p[4] = {vertex.position[0], vertex.position[1], vertex.position[2], 1};
            float eye[4], clip[4];
            for (int r = 0; r < 4; ++r) {
                eye[r] = 0;
                for (int c = 0; c < 4; ++c)
                    eye[r] += v[c * 4 + r] * p[c];
            }
            for (int r = 0; r < 4; ++r) {
                clip[r] = 0;
                for (int c = 0; c < 4; ++c)
                    clip[r] += pr[c * 4 + r] * eye[c];
            }
            ShadedVertex s;
            s.w = clip[3];
            s.sx = (clip[0] / clip[3] * 0.5f + 0.5f) * float(kSize);
            s.sy = (clip[1] / clip[3] * 0.5f + 0.5f) * float(kSize);
            s.depth = clip[2] / clip[3];
            s.normal = normalized({vertex.normal[0], vertex.normal[1], vertex.normal[2]});
            Vec3 tint;
            s.lookup = lookupAt(m, scene, white, {p[0], p[1], p[2]}, s.normal, tint);
            int k;
            float w;
            flatTam_.weights(s.lookup, k, w);
            s.praun = (1 - w) * flatTam_.extended(k) + w * flatTam_.extended(k + 1);
            out.push_back(s);
        }
        return out;
    }

    /// Per pixel: Praun's blend (the vertices' weights interpolated), the per-fragment-like
    /// blend of the interpolated lookup, and the per-fragment blend of the interpolated normal;
    /// -1 where no face covers the pixel centre at least 1 px inside its edges.
    struct Expected {
        std::vector<float> praun, interpolatedLookup, perFragment;
    };
    Expected rasterise() const {
        const std::vector<ShadedVertex> verts = shadeVertices();
        Expected e;
        const size_t n = size_t(kSize) * kSize;
        e.praun.assign(n, -1);
        e.interpolatedLookup.assign(n, -1);
        e.perFragment.assign(n, -1);
        std::vector<float> nearest(n, 2.0f);
        const Vec3 toLight =
            normalized({-light_.direction[0], -light_.direction[1], -light_.direction[2]});
        for (size_t t = 0; t + 2 < sphereData_.indices.size(); t += 3) {
            const ShadedVertex* c[3] = {&verts[sphereData_.indices[t]],
                                        &verts[sphereData_.indices[t + 1]],
                                        &verts[sphereData_.indices[t + 2]]};
            const float area = (c[1]->sx - c[0]->sx) * (c[2]->sy - c[0]->sy) -
                               (c[2]->sx - c[0]->sx) * (c[1]->sy - c[0]->sy);
            if (std::abs(area) < 1e-6f || !facesTheCamera(t))
                continue; // culled, as the renderer culls back faces
            for (uint32_t py = 0; py < kSize; ++py)
                for (uint32_t px = 0; px < kSize; ++px) {
                    const float x = float(px) + 0.5f, y = float(py) + 0.5f;
                    float b[3];
                    bool inside = true;
                    for (int i = 0; i < 3; ++i) {
                        const ShadedVertex& p1 = *c[(i + 1) % 3];
                        const ShadedVertex& p2 = *c[(i + 2) % 3];
                        const float edge =
                            (p2.sx - p1.sx) * (y - p1.sy) - (p2.sy - p1.sy) * (x - p1.sx);
                        b[i] = edge / area;
                        const float length = std::hypot(p2.sx - p1.sx, p2.sy - p1.sy);
                        if (b[i] * std::abs(area) / length < 1.0f) // within 1 px of an edge
                            inside = false;
                    }
                    if (!inside)
                        continue;
                    float depth = 0, sum = 0, pw[3];
                    for (int i = 0; i < 3; ++i) {
                        depth += b[i] * c[i]->depth;
                        pw[i] = b[i] / c[i]->w; // perspective-correct weights
                        sum += pw[i];
                    }
                    const size_t index = size_t(py) * kSize + px;
                    if (depth >= nearest[index])
                        continue;
                    nearest[index] = depth;
                    float praun = 0, lookup = 0;
                    Vec3 normal{};
                    for (int i = 0; i < 3; ++i) {
                        const float wi = pw[i] / sum;
                        praun += wi * c[i]->praun;
                        lookup += wi * c[i]->lookup;
                        for (size_t k = 0; k < 3; ++k)
                            normal[k] += wi * c[i]->normal[k];
                    }
                    e.praun[index] = praun;
                    e.interpolatedLookup[index] = flatTam_.blend(lookup);
                    e.perFragment[index] =
                        flatTam_.blend(std::max(0.0f, dot(normalized(normal), toLight)));
                }
        }
        return e;
    }

    /// Whether triangle `first` / 3 faces the camera (counter-clockwise seen from outside).
    bool facesTheCamera(size_t first) const {
        auto at = [&](size_t i) {
            const float* p = sphereData_.vertices[sphereData_.indices[first + i]].position;
            return Vec3{p[0], p[1], p[2]};
        };
        const Vec3 e1 = sub(at(1), at(0)), e2 = sub(at(2), at(0));
        const Vec3 normal = {e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2],
                             e1[0] * e2[1] - e1[1] * e2[0]};
        return dot(normal, sub(kSphereEye, at(0))) > 0;
    }

    /// Pixels where `expected` is known, and of those the ones whose red differs by more
    /// than `tolerance` / 255.
    static std::pair<size_t, size_t> mismatches(const std::vector<float>& expected,
                                                const std::vector<uint8_t>& rgba, int tolerance) {
        size_t known = 0, off = 0;
        for (size_t i = 0; i < expected.size(); ++i) {
            if (expected[i] < 0)
                continue;
            ++known;
            off += std::abs(int(rgba[4 * i]) - toByte(expected[i])) > tolerance;
        }
        return {known, off};
    }

    MeshData sphereData_;
    MeshId sphere_ = 0;
    Light light_;
};

// Praun's 6-way blend: the blend weights computed at the vertices and interpolated over the
// face, so a face mixes the tones of all its vertices. With flat tones the pixel's value is
// the interpolation of the vertices' blended greys, which the CPU rasteriser reproduces; the
// interpolated-lookup mode (the old "per-vertex") and per-fragment tone blend the interpolated
// lookup instead, and on a 12-segment sphere that differs clearly.
TEST_F(PerVertexToneTest, WeightsInterpolateAsPraunsFormula) {
    const Expected e = rasterise();
    const auto perVertex = renderSphere(ToneEvaluation::PerVertex);
    const auto interpolated = renderSphere(ToneEvaluation::InterpolatedLookup);
    const auto perFragment = renderSphere(ToneEvaluation::PerFragment);
    saveForInspection("praun_per_vertex", perVertex);
    saveForInspection("praun_interpolated_lookup", interpolated);
    saveForInspection("praun_per_fragment", perFragment);

    const auto [known, praunOff] = mismatches(e.praun, perVertex, 3);
    ASSERT_GT(known, size_t(kSize) * kSize / 4) << "the sphere should cover the image";
    EXPECT_LE(praunOff, known / 200) << "per-vertex tone is not Praun's interpolated weights";
    const auto [known2, lookupOff] = mismatches(e.interpolatedLookup, interpolated, 3);
    EXPECT_LE(lookupOff, known2 / 200) << "interpolated lookup does not blend per fragment";
    const auto [known3, fragmentOff] = mismatches(e.perFragment, perFragment, 3);
    EXPECT_LE(fragmentOff, known3 / 200);

    // The formulas differ on this mesh, and so do the images.
    const auto [known4, praunVsLookup] = mismatches(e.interpolatedLookup, perVertex, 3);
    EXPECT_GT(praunVsLookup, known4 / 10) << "the test cannot tell the modes apart";
    size_t differing = 0;
    for (size_t i = 0; i < perVertex.size(); i += 4)
        differing += std::abs(int(perVertex[i]) - int(perFragment[i])) > 3;
    EXPECT_GT(differing, perVertex.size() / 4 / 10)
        << "per-vertex and per-fragment tone should differ clearly (thesis Figs 6.19, 6.20)";
}

} // namespace
} // namespace hatch::test
