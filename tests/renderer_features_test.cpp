// Renderer features beyond the core shading (issue 3): outlines, triplanar mapping of meshes
// without UVs, surface textures shown as is or hatched, strokes that stay on the surface
// under rigid motion, pipeline variants, and their bad inputs. lavapipe, under validation.
#include "hatch/bake/baker.hpp"
#include "hatch/mesh.hpp"
#include "renderer_fixture.hpp"

#include <cmath>

namespace {

using namespace hatch;
using test::RendererFixture;

class RendererFeaturesTest : public RendererFixture {
protected:
    void SetUp() override {
        RendererFixture::SetUp();
        if (HasFatalFailure())
            return;
        auto sphere = renderer_->uploadMesh(makeSphere(48, 24));
        ASSERT_TRUE(sphere.ok()) << sphere.error().message;
        sphere_ = *sphere;
        MeshData bare = makeSphere(48, 24);
        for (Vertex& v : bare.vertices)
            v.uv[0] = v.uv[1] = 0;
        bare.hasUvs = false;
        auto noUvs = renderer_->uploadMesh(bare);
        ASSERT_TRUE(noUvs.ok()) << noUvs.error().message;
        sphereWithoutUvs_ = *noUvs;
    }

    /// Mean absolute difference of neighbouring pixels' red values in the middle of the
    /// image: near 0 for smooth shading, large for strokes.
    static double roughness(const std::vector<uint8_t>& rgba) {
        double sum = 0;
        for (uint32_t y = kSize / 2 - 10; y < kSize / 2 + 10; ++y)
            for (uint32_t x = kSize / 2 - 10; x < kSize / 2 + 10; ++x)
                sum += std::abs(red(rgba, x, y) - red(rgba, x + 1, y)) +
                       std::abs(red(rgba, x, y) - red(rgba, x, y + 1));
        return sum / 400.0;
    }

    static bool isColour(const uint8_t* p, int r, int g, int b) {
        return std::abs(p[0] - r) < 40 && std::abs(p[1] - g) < 40 && std::abs(p[2] - b) < 40;
    }

    MeshId sphere_ = 0, sphereWithoutUvs_ = 0;
};

/// A column-major rotation about +Y by `radians`.
std::array<float, 16> rotationY(float radians) {
    const float c = std::cos(radians), s = std::sin(radians);
    return {c, 0, -s, 0, 0, 1, 0, 0, s, 0, c, 0, 0, 0, 0, 1};
}

TEST_F(RendererFeaturesTest, OutlineIsARingOfTheGivenWidth) {
    const Light light = frontLight(4); // white paper inside: only the outline is coloured
    for (float width : {0.0f, 2.0f, 5.0f}) {
        Material shading;
        shading.outlineWidth = width;
        shading.outlineColor[0] = 1; // red
        shading.outlineColor[1] = shading.outlineColor[2] = 0;
        const auto rgba = renderMesh(sphere_, shading, std::span(&light, 1));
        test::RendererFixture::saveForInspection("outline_" + std::to_string(int(width)), rgba);
        // Along the middle row and column, from each image edge inwards: the red run
        // between the white background and the white sphere.
        auto redRun = [&](int x0, int y0, int dx, int dy) {
            int run = 0;
            for (int x = x0, y = y0; x >= 0 && y >= 0 && x < int(kSize) && y < int(kSize);
                 x += dx, y += dy) {
                const uint8_t* p = &rgba[(size_t(y) * kSize + size_t(x)) * 4];
                if (isColour(p, 255, 0, 0))
                    ++run;
                else if (run > 0 || !isColour(p, 255, 255, 255))
                    break;
            }
            return run;
        };
        const int mid = int(kSize / 2);
        for (int run : {redRun(0, mid, 1, 0), redRun(int(kSize) - 1, mid, -1, 0),
                        redRun(mid, 0, 0, 1), redRun(mid, int(kSize) - 1, 0, -1)})
            EXPECT_NEAR(run, width, 1.01) << "outline width " << width;
    }
}

TEST_F(RendererFeaturesTest, MeshesWithoutUvsHatchThroughTriplanarMapping) {
    const Light light = frontLight(0.5f);
    Material shading;
    shading.tiling = 4;
    const double withUvs = roughness(renderMesh(sphere_, shading, std::span(&light, 1)));
    const auto automatic = renderMesh(sphereWithoutUvs_, shading, std::span(&light, 1));
    test::RendererFixture::saveForInspection("triplanar_auto", automatic);
    EXPECT_GT(roughness(automatic), 0.5 * withUvs) << "triplanar should show strokes";
    // The same all-zero UVs declared as UVs and mapped by them (TextureMapping::Uv): one
    // texel, flat. (Auto finds them degenerate and maps triplanar: AutoFallsBackFromUnfitUvs.)
    MeshData constant = makeSphere(48, 24);
    for (Vertex& v : constant.vertices)
        v.uv[0] = v.uv[1] = 0;
    auto constantUvs = renderer_->uploadMesh(constant);
    ASSERT_TRUE(constantUvs.ok()) << constantUvs.error().message;
    Material byUvs = shading;
    byUvs.mapping = TextureMapping::Uv;
    const double flat = roughness(renderMesh(*constantUvs, byUvs, std::span(&light, 1)));
    EXPECT_LT(flat, 0.1 * withUvs) << "constant UVs should sample one texel";
    // Forcing UV mapping on a mesh without UVs is refused.
    shading.mapping = TextureMapping::Uv;
    shading.tam = tamId_;
    FrameParams frame;
    frame.materials = std::span(&shading, 1);
    frame.frameIndex = nextFrame();
    DrawItem item;
    item.mesh = sphereWithoutUvs_;
    Result<void> drawn;
    auto pixels = offscreen_->render([&](VkCommandBuffer cmd) {
        drawn = renderer_->draw(cmd, offscreen_->target(), frame, std::span(&item, 1));
    });
    ASSERT_TRUE(pixels.ok());
    EXPECT_FALSE(drawn.ok()) << "TextureMapping::Uv on a mesh without UVs";
}

// TextureMapping::Auto maps by the UVs only where measureUvQuality finds them fit: the same
// sphere with UVs stretched five times along u (and with degenerate, all-zero UVs) draws
// exactly as with triplanar mapping, the good sphere exactly as with its UVs.
TEST_F(RendererFeaturesTest, AutoFallsBackFromUnfitUvs) {
    const Light light = frontLight(0.5f);
    Material automatic;
    automatic.tiling = 4;
    Material byUvs = automatic, triplanar = automatic;
    byUvs.mapping = TextureMapping::Uv;
    triplanar.mapping = TextureMapping::Triplanar;

    MeshData stretchedData = makeSphere(48, 24);
    for (Vertex& v : stretchedData.vertices)
        v.uv[0] *= 5;
    ASSERT_FALSE(measureUvQuality(stretchedData).fitForAuto);
    MeshData constantData = makeSphere(48, 24);
    for (Vertex& v : constantData.vertices)
        v.uv[0] = v.uv[1] = 0;
    ASSERT_FALSE(measureUvQuality(constantData).fitForAuto);
    for (const MeshData* data : {&stretchedData, &constantData}) {
        auto mesh = renderer_->uploadMesh(*data);
        ASSERT_TRUE(mesh.ok()) << mesh.error().message;
        const auto asAuto = renderMesh(*mesh, automatic, std::span(&light, 1));
        EXPECT_EQ(asAuto, renderMesh(*mesh, triplanar, std::span(&light, 1)));
        EXPECT_NE(asAuto, renderMesh(*mesh, byUvs, std::span(&light, 1)));
    }
    ASSERT_TRUE(measureUvQuality(makeSphere(48, 24)).fitForAuto);
    const auto goodAuto = renderMesh(sphere_, automatic, std::span(&light, 1));
    EXPECT_EQ(goodAuto, renderMesh(sphere_, byUvs, std::span(&light, 1)));
    EXPECT_NE(goodAuto, renderMesh(sphere_, triplanar, std::span(&light, 1)));
}

// Material::alphaCutoff: where the item's texture is transparent (the left half of every
// texture repetition here) the surface is cut away and the background shows; elsewhere the
// image is the uncut one; with the depth prepass too.
TEST_F(RendererFeaturesTest, AlphaCutoffCutsWhereTheTextureIsTransparent) {
    const std::vector<uint8_t> rgba = {255, 255, 255, 0, 255, 255, 255, 255}; // 2x1
    auto texture = renderer_->uploadTexture({2, 1, rgba, true});
    ASSERT_TRUE(texture.ok()) << texture.error().message;
    const Light light = frontLight(0.8f);
    DrawItem item;
    item.mesh = sphere_;
    item.texture = *texture;
    Material shading;
    shading.tiling = 4;
    const auto whole = render(shading, std::span(&light, 1), std::span(&item, 1));
    shading.alphaCutoff = 0.5f;
    const auto cut = render(shading, std::span(&light, 1), std::span(&item, 1));
    test::RendererFixture::saveForInspection("alpha_cutout", cut);
    auto pixel = [](const std::vector<uint8_t>& image, size_t i) {
        return std::array<uint8_t, 4>{image[i * 4], image[i * 4 + 1], image[i * 4 + 2],
                                      image[i * 4 + 3]};
    };
    const auto background = pixel(whole, 0); // a corner: the sphere does not reach it
    size_t sphere = 0, removed = 0, changed = 0;
    for (size_t i = 0; i < size_t(kSize) * kSize; ++i) {
        if (pixel(whole, i) == background)
            continue;
        ++sphere;
        if (pixel(cut, i) == background)
            ++removed;
        else if (pixel(cut, i) != pixel(whole, i))
            ++changed;
    }
    ASSERT_GT(sphere, 1000u);
    EXPECT_GT(double(removed) / double(sphere), 0.3) << "about half the sphere is cut away";
    EXPECT_LT(double(removed) / double(sphere), 0.7);
    EXPECT_EQ(changed, 0u) << "what is not cut is drawn as before";

    // The depth prepass cuts the same texels (renderer_cutout_test.cpp has the outline).
    FrameParams frame;
    shading.tam = tamId_;
    frame.camera = cameraAt({0, 0, 3}, 1.0f);
    frame.lights = std::span(&light, 1);
    frame.materials = std::span(&shading, 1);
    frame.depthPrepass = true;
    EXPECT_EQ(renderFrame(frame, std::span(&item, 1)), cut);
}

// Rigid motion moves the strokes with the surface (no swimming, docs/rendering.md): rotating the
// object, the camera and the light together must give the same image as not rotating
// them, for UV and triplanar mapping, in every tone mode.
TEST_F(RendererFeaturesTest, StrokesFollowRigidMotion) {
    for (TextureMapping mapping : {TextureMapping::Uv, TextureMapping::Triplanar})
        for (ToneEvaluation tone :
             {ToneEvaluation::PerVertex, ToneEvaluation::PerFragment, ToneEvaluation::Filtered}) {
            Material shading;
            shading.tiling = 4;
            shading.mapping = mapping;
            shading.tone = tone;
            Light light;
            light.direction[0] = 0.3f;
            light.direction[1] = -0.4f;
            light.direction[2] = -0.8f;
            light.intensity = 0.8f;
            DrawItem item;
            item.mesh = sphere_;
            const auto still = render(shading, std::span(&light, 1), std::span(&item, 1));
            const float angle = 0.7f;
            const auto r = rotationY(angle);
            std::copy(r.begin(), r.end(), item.model);
            Light turned = light;
            const float c = std::cos(angle), s = std::sin(angle);
            turned.direction[0] = c * light.direction[0] + s * light.direction[2];
            turned.direction[2] = -s * light.direction[0] + c * light.direction[2];
            const std::array<float, 3> eye = {3 * s, 0, 3 * c};
            const auto moved = render(shading, std::span(&turned, 1), std::span(&item, 1), eye);
            size_t differing = 0;
            for (size_t i = 0; i < still.size(); i += 4)
                differing += std::abs(int(still[i]) - int(moved[i])) > 24;
            EXPECT_LT(differing, still.size() / 4 / 200)
                << "mapping " << int(mapping) << ", tone " << int(tone);
            // And the strokes really moved on screen relative to a fixed camera.
            const auto fixedCamera = render(shading, std::span(&turned, 1), std::span(&item, 1));
            size_t changed = 0;
            for (size_t i = 0; i < still.size(); i += 4)
                changed += std::abs(int(still[i]) - int(fixedCamera[i])) > 24;
            EXPECT_GT(changed, still.size() / 4 / 50);
        }
}

TEST_F(RendererFeaturesTest, SurfaceTextureShownAsIsOrHatched) {
    // Red for u in [0, 0.5), white elsewhere, repeating: the camera on +Z sees the sphere's u
    // from 1 (left, -X) to 2 (right, +X), so the left half of the sphere is red.
    constexpr uint32_t w = 64;
    std::vector<uint8_t> rgba(w * 4);
    for (uint32_t x = 0; x < w; ++x) {
        const bool redTexel = x < w / 2;
        rgba[x * 4 + 0] = 255;
        rgba[x * 4 + 1] = rgba[x * 4 + 2] = redTexel ? 0 : 255;
        rgba[x * 4 + 3] = 255;
    }
    auto texture = renderer_->uploadTexture({w, 1, rgba, true});
    ASSERT_TRUE(texture.ok()) << texture.error().message;
    DrawItem item;
    item.mesh = sphere_;
    item.texture = *texture;
    const Light bright = frontLight(1.5f); // mostly white paper: the texture colours it
    auto countRed = [&](const std::vector<uint8_t>& img) {
        size_t n = 0;
        for (size_t i = 0; i < img.size(); i += 4)
            n += isColour(&img[i], 255, 0, 0);
        return n;
    };
    auto meanRedOfLeftHalf = [&](const std::vector<uint8_t>& img) { // of the sphere
        double sum = 0;
        int n = 0;
        for (uint32_t y = kSize * 2 / 5; y < kSize * 3 / 5; ++y)
            for (uint32_t x = kSize * 3 / 10; x < kSize * 9 / 20; ++x, ++n)
                sum += red(img, x, y);
        return sum / n;
    };
    Material shading;
    shading.surface = SurfaceTexture::Off;
    const auto off = render(shading, std::span(&bright, 1), std::span(&item, 1));
    shading.surface = SurfaceTexture::AsIs;
    const auto asIs = render(shading, std::span(&bright, 1), std::span(&item, 1));
    shading.surface = SurfaceTexture::Hatched;
    const auto hatched = render(shading, std::span(&bright, 1), std::span(&item, 1));
    Material noHatch = shading;
    noHatch.hatching = false;
    noHatch.surface = SurfaceTexture::AsIs;
    const auto phong = render(noHatch, std::span(&bright, 1), std::span(&item, 1));
    test::RendererFixture::saveForInspection("surface_off", off);
    test::RendererFixture::saveForInspection("surface_as_is", asIs);
    test::RendererFixture::saveForInspection("surface_hatched", hatched);
    const size_t sphereArea = kSize * kSize / 5;
    EXPECT_EQ(countRed(off), 0u);
    EXPECT_GT(countRed(asIs), sphereArea / 5) << "the red half should show as is";
    EXPECT_GT(countRed(phong), sphereArea / 5) << "no-hatch mode shows the texture as is";
    EXPECT_EQ(countRed(hatched), 0u) << "a hatched texture is drawn in ink, not colour";
    // Hatched: the red half (luminance 0.21) is drawn in dark tones under full light.
    EXPECT_LT(meanRedOfLeftHalf(hatched), meanRedOfLeftHalf(off) - 10);
    // … exactly as a red object with its colour in the lookup is.
    DrawItem redItem = item;
    redItem.texture = kNoTexture;
    redItem.objectColor[1] = redItem.objectColor[2] = 0;
    Material inLookup;
    inLookup.objectColorInLookup = true;
    const auto viaColour = render(inLookup, std::span(&bright, 1), std::span(&redItem, 1));
    for (uint32_t y = kSize * 2 / 5; y < kSize * 3 / 5; ++y)
        for (uint32_t x = kSize * 3 / 10; x < kSize * 9 / 20; ++x)
            ASSERT_EQ(red(hatched, x, y), red(viaColour, x, y)) << x << ", " << y;
    // Items without a texture are unaffected by the surface mode.
    item.texture = kNoTexture;
    EXPECT_EQ(render(shading, std::span(&bright, 1), std::span(&item, 1)), off);
}

// The depth prepass shades only the nearest surface: the same image as without it, on a
// torus seen from above at an angle, which hides parts of itself.
TEST_F(RendererFeaturesTest, DepthPrepassDrawsTheSameImage) {
    auto torus = renderer_->uploadMesh(makeTorus(48, 24));
    ASSERT_TRUE(torus.ok());
    DrawItem item;
    item.mesh = *torus;
    const Light light = frontLight(0.7f);
    for (ToneEvaluation tone : {ToneEvaluation::PerVertex, ToneEvaluation::Filtered}) {
        Material shading;
        shading.tone = tone;
        shading.tiling = 4;
        shading.outlineWidth = 1;
        shading.tam = tamId_;
        FrameParams frame;
        frame.camera = cameraAt({0, 2, 1.5f}, 1.0f);
        frame.lights = std::span(&light, 1);
        frame.materials = std::span(&shading, 1);
        const auto direct = renderFrame(frame, std::span(&item, 1));
        frame.depthPrepass = true;
        const auto prepassed = renderFrame(frame, std::span(&item, 1));
        size_t differing = 0, drawn = 0;
        for (size_t i = 0; i < direct.size(); i += 4) {
            differing += std::abs(int(direct[i]) - int(prepassed[i])) > 24;
            drawn += direct[i] < 250;
        }
        EXPECT_GT(drawn, direct.size() / 4 / 10) << "the torus should be hatched";
        EXPECT_LE(differing, direct.size() / 4 / 1000) << "tone " << int(tone);
    }
}

TEST_F(RendererFeaturesTest, ItemTilingOverridesTheFramesTiling) {
    const Light light = frontLight(0.5f);
    DrawItem item;
    item.mesh = sphere_;
    Material byFrame;
    byFrame.tiling = 4;
    const auto framed = render(byFrame, std::span(&light, 1), std::span(&item, 1));
    Material other;
    other.tiling = 1;
    item.tiling = 4;
    EXPECT_EQ(render(other, std::span(&light, 1), std::span(&item, 1)), framed);
    item.tiling = 0; // back to the frame's tiling: a different image
    EXPECT_NE(render(other, std::span(&light, 1), std::span(&item, 1)), framed);
}

TEST_F(RendererFeaturesTest, PreparedVariantsDrawTheSame) {
    Material shading;
    shading.tone = ToneEvaluation::Filtered;
    shading.outlineWidth = 2;
    shading.mapping = TextureMapping::Triplanar;
    const Light light = frontLight(0.6f);
    shading.tam = tamId_;
    const auto before = renderMesh(sphere_, shading, std::span(&light, 1));
    ASSERT_TRUE(renderer_->prepare(std::span(&shading, 1), std::span(&light, 1)).ok());
    const uint32_t prepared = renderer_->stats().pipelines;
    EXPECT_EQ(renderMesh(sphere_, shading, std::span(&light, 1)), before);
    EXPECT_EQ(renderMesh(sphereWithoutUvs_, shading, std::span(&light, 1)).size(), before.size());
    EXPECT_EQ(renderer_->stats().pipelines, prepared) << "prepare() compiled what draws need";
}

TEST_F(RendererFeaturesTest, BadInputIsAnErrorNotACrash) {
    const std::vector<uint8_t> four(4, 255);
    EXPECT_FALSE(renderer_->uploadTexture({0, 0, {}, true}).ok());
    EXPECT_FALSE(renderer_->uploadTexture({2, 2, four, true}).ok()); // 16 bytes expected
    EXPECT_FALSE(renderer_->uploadTexture({20000, 1, four, true}).ok());
    auto fresh = Renderer::create(test::lavapipeContext().handles());
    ASSERT_TRUE(fresh.ok());
    const Material hatched = material();
    const auto noTam = fresh->prepare(std::span(&hatched, 1), {});
    ASSERT_FALSE(noTam.ok()) << "prepare needs the material's TAM";
    EXPECT_EQ(noTam.error().code, ErrorCode::NotFound);
    const std::vector<Light> nine(kMaxLights + 1);
    EXPECT_FALSE(renderer_->prepare({}, nine).ok()) << "more lights than kMaxLights";

    auto drawFails = [&](const Material& shading, const DrawItem& item) {
        Material m = shading;
        m.tam = tamId_;
        FrameParams frame;
        frame.materials = std::span(&m, 1);
        frame.frameIndex = nextFrame();
        bool failed = false;
        auto pixels = offscreen_->render([&](VkCommandBuffer cmd) {
            failed = !renderer_->draw(cmd, offscreen_->target(), frame, std::span(&item, 1)).ok();
        });
        EXPECT_TRUE(pixels.ok()) << "a failed draw must leave the command buffer usable";
        return failed;
    };
    DrawItem unknownTexture;
    unknownTexture.mesh = sphere_;
    unknownTexture.texture = 42;
    EXPECT_TRUE(drawFails({}, unknownTexture));
    DrawItem singular;
    singular.mesh = sphere_;
    singular.model[0] = singular.model[5] = singular.model[10] = 0;
    EXPECT_TRUE(drawFails({}, singular));
    Material negativeOutline;
    negativeOutline.outlineWidth = -1;
    DrawItem negativeTiling;
    negativeTiling.mesh = sphere_;
    negativeTiling.tiling = -2;
    EXPECT_TRUE(drawFails({}, negativeTiling));
    DrawItem fine;
    fine.mesh = sphere_;
    EXPECT_FALSE(drawFails({}, fine)) << "the control: a good item draws";
    EXPECT_TRUE(drawFails(negativeOutline, fine));
    negativeOutline.outlineWidth = std::nanf("");
    EXPECT_TRUE(drawFails(negativeOutline, fine));
    DrawItem otherMaterial = fine;
    otherMaterial.material = 1; // only one material is given
    EXPECT_TRUE(drawFails({}, otherMaterial));
}

// A specular lookup with specular strength 0 would draw every pixel at the darkest tone: it
// is refused by draw() and prepare(), in both modes; other lookups may have strength 0.
TEST_F(RendererFeaturesTest, SpecularLookupWithoutSpecularStrengthIsAnError) {
    const Light light = frontLight(0.8f);
    DrawItem item;
    item.mesh = sphere_;
    for (bool hatching : {true, false}) {
        Material m = material();
        m.hatching = hatching;
        m.lookup = LookupSource::Specular;
        m.specularStrength = 0;
        FrameParams frame;
        frame.camera = cameraAt({0, 0, 3}, 1.0f);
        frame.lights = std::span(&light, 1);
        frame.materials = std::span(&m, 1);
        frame.frameIndex = nextFrame();
        Result<void> drawn;
        auto pixels = offscreen_->render([&](VkCommandBuffer cmd) {
            drawn = renderer_->draw(cmd, offscreen_->target(), frame, std::span(&item, 1));
        });
        ASSERT_TRUE(pixels.ok());
        ASSERT_FALSE(drawn.ok()) << "hatching " << hatching;
        EXPECT_EQ(drawn.error().code, ErrorCode::InvalidArgument);
        EXPECT_NE(drawn.error().message.find("specular"), std::string::npos)
            << drawn.error().message;
        EXPECT_FALSE(renderer_->prepare(std::span(&m, 1), std::span(&light, 1)).ok());
        // With strength it draws; diffuse + specular with strength 0 is plain diffuse.
        m.specularStrength = 0.5f;
        EXPECT_TRUE(renderer_->prepare(std::span(&m, 1), std::span(&light, 1)).ok());
        m.specularStrength = 0;
        m.lookup = LookupSource::DiffuseAndSpecular;
        const auto both = render(m, std::span(&light, 1), std::span(&item, 1));
        m.lookup = LookupSource::Diffuse;
        EXPECT_EQ(both, render(m, std::span(&light, 1), std::span(&item, 1)));
    }
}

// Uploads and a frame using every resource kind (TAM, box mips, a surface texture, the
// outline pass) on a context with synchronization validation: the barriers of upload and
// draw must satisfy it (the fixture fails the test on any message). A test of its own: it
// must not share a process with the plain validated context (two validated instances in one
// process crash the 1.3.239 layers at exit).
class RendererSyncTest : public test::VulkanTest {};

TEST_F(RendererSyncTest, CleanUnderSynchronizationValidation) {
    HeadlessContext& ctx = test::syncValidationContext();
    auto renderer = Renderer::create(ctx.handles());
    ASSERT_TRUE(renderer.ok()) << renderer.error().message;
    auto tam = bake::bakeCpu(test::smallSpec(bake::HatchStyle::Cross45), bake::builtinPenProfile());
    ASSERT_TRUE(tam.ok()) << tam.error().message;
    auto tamId = renderer->createTam(bake::toTamTexture(*tam));
    ASSERT_TRUE(tamId.ok()) << tamId.error().message;
    auto mesh = renderer->uploadMesh(makeTorus(24, 12));
    ASSERT_TRUE(mesh.ok());
    const std::vector<uint8_t> rgba(8 * 8 * 4, 200);
    auto texture = renderer->uploadTexture({8, 8, rgba, true});
    ASSERT_TRUE(texture.ok());
    auto target = Offscreen::create(ctx.handles(), 48, 48);
    ASSERT_TRUE(target.ok());
    DrawItem item;
    item.mesh = *mesh;
    item.texture = *texture;
    Light light;
    light.intensity = 0.7f;
    for (uint32_t frameIndex = 0; frameIndex < 3; ++frameIndex) {
        Material material;
        material.tam = *tamId;
        material.outlineWidth = 1.5f;
        material.boxFilterCellSize = 32; // mip 1 and coarser of the 64-texel TAM
        material.surface = SurfaceTexture::Hatched;
        FrameParams frame;
        frame.camera = cameraAt({0, 1, 2.5f}, 1.0f);
        frame.materials = std::span(&material, 1);
        frame.lights = std::span(&light, 1);
        frame.frameIndex = frameIndex;
        auto pixels = target->render([&](VkCommandBuffer cmd) {
            auto r = renderer->draw(cmd, target->target(), frame, std::span(&item, 1));
            EXPECT_TRUE(r.ok()) << r.error().message;
        });
        ASSERT_TRUE(pixels.ok()) << pixels.error().message;
    }
}

} // namespace
