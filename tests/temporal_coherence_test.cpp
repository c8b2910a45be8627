// Temporal coherence (docs/quality.md, thesis §6.2.2): under a slow light sweep no frame changes
// much more than its neighbours (no popping), in every tone evaluation mode; and the same
// measure rejects sequences that pop.
//
// The measure: d_i = mean over the pixels of |darkness_{i+1} − darkness_i| for consecutive
// frames, and for each i the ratio of d_i to the median of its four nearest neighbours
// (d_{i−2}, d_{i−1}, d_{i+1}, d_{i+2}; fewer at the ends); the popping ratio is the largest.
// A steady sweep changes the image by a similar amount from one frame to the next, so the
// ratio stays near 1; a frame in which the tone jumps stands out against its neighbours.
// The ratio to the median of the whole sequence (max d_i / median d_i) is printed too, but
// not asserted: it also moves with the lit area, which changes slowly over a sweep (measured
// 1.7 on the smooth sweeps here, where a jump in the middle of the sweep measures only 2.0,
// because the light at the front changes the least).
#include "hatch/bake/baker.hpp"
#include "hatch/form/stroke_mapping.hpp"
#include "hatch/mesh.hpp"
#include "scene_renderer.hpp"
#include "vulkan_fixture.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

namespace {

using namespace hatch;

constexpr uint32_t kSize = 128;
constexpr int kFrames = 48;
constexpr double kStepDegrees = 3.0; // the light turns 3° per frame, 141° over the sweep
/// The largest accepted popping ratio. Measured (lavapipe): 1.07 to 1.08 on the smooth
/// sweeps in all three modes; 2.9 when the light skips 3 steps in one frame, 4.5 for a
/// one-column tone jump, infinite for a stutter. 2 leaves a margin of almost 2× to the smooth
/// sweeps and 1.45× to the smallest jump.
constexpr double kMaxRatio = 2.0;

double meanAbsDifference(const test::RgbaImage& a, const test::RgbaImage& b) {
    double sum = 0;
    for (uint32_t y = 0; y < a.height; ++y)
        for (uint32_t x = 0; x < a.width; ++x)
            sum += std::abs(a.darkness(x, y) - b.darkness(x, y));
    return sum / double(a.width * a.height);
}

double median(std::vector<double> values) {
    std::sort(values.begin(), values.end());
    const size_t n = values.size();
    return n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

double ratio(double value, double reference) {
    if (reference > 0)
        return value / reference;
    return value > 0 ? std::numeric_limits<double>::infinity() : 1.0;
}

struct Popping {
    std::vector<double> diffs;
    double localRatio = 0;  ///< max over i of d_i / median of its 4 neighbours (asserted)
    double globalRatio = 0; ///< max d_i / median d_i (reported)
    double medianDiff = 0;
};

Popping measurePopping(const std::vector<test::RgbaImage>& frames) {
    Popping p;
    for (size_t i = 1; i < frames.size(); ++i)
        p.diffs.push_back(meanAbsDifference(frames[i - 1], frames[i]));
    const size_t n = p.diffs.size();
    for (size_t i = 0; i < n; ++i) {
        std::vector<double> neighbours;
        for (size_t j = i >= 2 ? i - 2 : 0; j <= std::min(i + 2, n - 1); ++j)
            if (j != i)
                neighbours.push_back(p.diffs[j]);
        p.localRatio = std::max(p.localRatio, ratio(p.diffs[i], median(neighbours)));
    }
    p.medianDiff = median(p.diffs);
    p.globalRatio = ratio(*std::max_element(p.diffs.begin(), p.diffs.end()), p.medianDiff);
    return p;
}

class TemporalCoherenceTest : public test::VulkanTest {
protected:
    static void SetUpTestSuite() {
        bake::TamSpec spec = test::smallSpec(bake::HatchStyle::Cross90);
        spec.toneCount = 8;
        spec.candidates = spec.candidatesDark = 32;
        auto tam = bake::bakeCpu(spec, bake::builtinPenProfile());
        ASSERT_TRUE(tam.ok()) << tam.error().message;
        scene_ = std::make_unique<test::SceneRenderer>(test::lavapipeContext(), *tam);
        ASSERT_TRUE(scene_->ok());
        sphere_ = scene_->upload(makeSphere(48, 24));
        // The same sphere with field mapping (lapped patches), rigid and skinned: joint 1
        // carries the upper half, blended over the equator.
        MeshData skinned = makeSphere(48, 24);
        skinned.jointCount = 2;
        for (const Vertex& v : skinned.vertices) {
            const float t = std::clamp((v.position[1] + 0.2f) / 0.4f, 0.0f, 1.0f);
            VertexSkin s;
            s.joints[1] = 1;
            s.weights[0] = 1 - t;
            s.weights[1] = t;
            skinned.skin.push_back(s);
        }
        auto rigidField = form::buildStrokeMapping(makeSphere(48, 24));
        auto skinnedField = form::buildStrokeMapping(skinned);
        ASSERT_TRUE(rigidField.ok() && skinnedField.ok());
        fieldSphere_ = scene_->upload(rigidField->mesh);
        skinnedFieldSphere_ = scene_->upload(skinnedField->mesh);
    }
    static void TearDownTestSuite() { scene_.reset(); }

    /// The sphere lit by a directional light at `degrees` around the vertical axis, from the
    /// left (−70°) through the front (0°) to the right; a little from above.
    static test::RgbaImage renderFrame(ToneEvaluation mode, double degrees, float ambient,
                                       int clipFrame = -1, bool field = false) {
        const double a = degrees * std::numbers::pi / 180.0;
        const Light light =
            test::directionalLight({-float(std::sin(a)), -0.3f, -float(std::cos(a))}, 1.0f);
        FrameParams frame;
        frame.camera = cameraAt({0, 0, 3}, 1.0f);
        frame.ambientStrength = ambient;
        frame.lights = std::span(&light, 1);
        Material material = scene_->material();
        material.tone = mode;
        material.tiling = 4;
        DrawItem item;
        item.mesh = sphere_;
        std::vector<float> palette;
        if (field) {
            material.mapping = TextureMapping::Field;
            material.tiling = 8; // across the sphere's size 2: 4 per unit, as the UV case
            item.mesh = fieldSphere_;
        }
        if (clipFrame >= 0) {
            // A clip: the upper half turns about the vertical axis by 1° per frame.
            const double b = clipFrame * std::numbers::pi / 180.0;
            const float c = float(std::cos(b)), s = float(std::sin(b));
            palette = {1, 0, 0,  0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1,
                       c, 0, -s, 0, 0, 1, 0, 0, s, 0, c, 0, 0, 0, 0, 1};
            item.mesh = skinnedFieldSphere_;
            item.joints = palette;
        }
        return scene_->render(frame, material, item, kSize, kSize);
    }

    /// Frame i shows the light at step position(i) of the sweep, with ambient(i).
    static std::vector<test::RgbaImage> sweep(ToneEvaluation mode,
                                              const std::function<double(int)>& position,
                                              const std::function<float(int)>& ambient,
                                              bool field = false, bool clip = false) {
        std::vector<test::RgbaImage> frames;
        for (int i = 0; i < kFrames; ++i)
            frames.push_back(renderFrame(mode, -70.0 + kStepDegrees * position(i), ambient(i),
                                         clip ? i : -1, field));
        return frames;
    }

    static std::unique_ptr<test::SceneRenderer> scene_;
    static MeshId sphere_, fieldSphere_, skinnedFieldSphere_;
};

std::unique_ptr<test::SceneRenderer> TemporalCoherenceTest::scene_;
MeshId TemporalCoherenceTest::sphere_ = 0;
MeshId TemporalCoherenceTest::fieldSphere_ = 0;
MeshId TemporalCoherenceTest::skinnedFieldSphere_ = 0;

double steady(int frame) {
    return double(frame);
}
float noAmbient(int) {
    return 0.0f;
}

const char* modeName(ToneEvaluation mode) {
    switch (mode) {
    case ToneEvaluation::PerVertex:
        return "per-vertex";
    case ToneEvaluation::PerFragment:
        return "per-fragment";
    case ToneEvaluation::Filtered:
        return "filtered";
    case ToneEvaluation::InterpolatedLookup:
        return "interpolated lookup";
    }
    return "?";
}

void report(const char* what, const Popping& p) {
    std::printf("%-36s popping ratio %.2f (to the whole sequence: %.2f), median change %.4f\n",
                what, p.localRatio, p.globalRatio, p.medianDiff);
    for (double d : p.diffs)
        std::printf(" %.4f", d);
    std::printf("\n");
}

TEST_F(TemporalCoherenceTest, SlowLightSweepDoesNotPop) {
    ASSERT_TRUE(scene_ && scene_->ok());
    for (ToneEvaluation mode : {ToneEvaluation::PerVertex, ToneEvaluation::PerFragment,
                                ToneEvaluation::Filtered, ToneEvaluation::InterpolatedLookup}) {
        const Popping p = measurePopping(sweep(mode, steady, noAmbient));
        report(modeName(mode), p);
        EXPECT_GT(p.medianDiff, 1e-3) << "the sweep must change the image";
        EXPECT_LE(p.localRatio, kMaxRatio) << modeName(mode);
    }
}

// Field mapping (lapped patches): the same sweep, on the rigid sphere and on a skinned clip whose
// upper half turns while the light sweeps.
TEST_F(TemporalCoherenceTest, FieldMappingDoesNotPopRigidOrSkinned) {
    ASSERT_TRUE(scene_ && scene_->ok());
    for (bool clip : {false, true})
        for (ToneEvaluation mode :
             {ToneEvaluation::PerVertex, ToneEvaluation::PerFragment, ToneEvaluation::Filtered}) {
            const Popping p = measurePopping(sweep(mode, steady, noAmbient, true, clip));
            const std::string what =
                std::string("field, ") + (clip ? "skinned clip, " : "") + modeName(mode);
            report(what.c_str(), p);
            EXPECT_GT(p.medianDiff, 1e-3) << "the sweep must change the image";
            EXPECT_LE(p.localRatio, kMaxRatio) << what;
        }
    // And the measure still sees a jump with field mapping (on the rigid sphere: on the clip
    // the joint's own motion changes the image more than the light's skip, measured 1.87).
    const Popping skip = measurePopping(sweep(
        ToneEvaluation::PerFragment, [](int i) { return i < 24 ? i : i + 2.0; }, noAmbient, true));
    report("  field: light skips 3 steps", skip);
    EXPECT_GT(skip.localRatio, kMaxRatio);
}

// The same measure rejects sequences in which the lookup jumps.
TEST_F(TemporalCoherenceTest, PoppingSequencesAreRejected) {
    ASSERT_TRUE(scene_ && scene_->ok());
    {
        const ToneEvaluation mode = ToneEvaluation::PerFragment; // the others measure the same
        // A tone that moves by a whole TAM column at once, with no blending in between: from
        // frame 24 on, the ambient term adds 1 / (T + 1) to the lookup, one column of the
        // 8-tone TAM, everywhere at once.
        const Popping column =
            measurePopping(sweep(mode, steady, [](int i) { return i < 24 ? 0.0f : 1.0f / 9.0f; }));
        report("  one-column tone jump at frame 24", column);
        EXPECT_GT(column.localRatio, kMaxRatio);
        // The light skips ahead by 3 steps at frame 24, then sweeps on.
        const Popping skip = measurePopping(sweep(
            mode, [](int i) { return i < 24 ? i : i + 2.0; }, noAmbient));
        report("  light skips 3 steps at frame 24", skip);
        EXPECT_GT(skip.localRatio, kMaxRatio);
        // Stutter: the light holds for 4 frames, then jumps 4 steps (the same mean speed).
        const Popping stutter = measurePopping(sweep(
            mode, [](int i) { return 4.0 * (i / 4); }, noAmbient));
        report("  light holds 4 frames, jumps 4 steps", stutter);
        EXPECT_GT(stutter.localRatio, kMaxRatio);
    }
}

} // namespace
