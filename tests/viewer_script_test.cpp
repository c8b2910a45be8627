// hatch-viewer's scene files, scripts, presets, animation and errors. The scene writer is tested
// on its own (written, read back by hatch-render's reader, equal); the rest runs the viewer
// under xvfb-run on lavapipe with the validation layers (any message fails the run), driven by
// script files, at 320×240 with a small TAM, and checks its screenshots with image statistics,
// against each other and against hatch-render's pictures of the same scenes.
#include "process_runner.hpp"
#include "test_paths.hpp"
#include "viewer_images.hpp"

#include "object_materials.hpp"
#include "scene_json.hpp"
#include "scene_write.hpp"
#include "viewer_presets.hpp"

#include "hatch/bake/spec_text.hpp"

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include <sys/stat.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

namespace {

using hatch::test::changedFraction;
using hatch::test::contains;
using hatch::test::inkOf;
using hatch::test::readRgb;
using hatch::test::Rgb8;
using hatch::test::RunResult;
using hatch::test::writeText;
namespace render_cli = hatch::render_cli;

constexpr uint32_t kWidth = 320;
constexpr uint32_t kHeight = 240;
constexpr const char* kXvfbRun = "/usr/bin/xvfb-run";
const std::vector<std::string> kSmallSpec = {"--tone-count",  "6", "--finest-size", "64",
                                             "--level-count", "3", "--candidates",  "32"};
/// The same spec as a scene file's "tam".
constexpr const char* kSmallTam =
    R"({"tone-count": 6, "finest-size": 64, "level-count": 3, "candidates": 32})";

std::string viewerBinary() {
#ifdef HATCH_VIEWER_EXE
    return HATCH_VIEWER_EXE;
#else
    return {};
#endif
}

std::string modelsDir() {
    return hatch::test::dataDir() + "/models";
}

// --- the scene writer: write, read back, equal ---

render_cli::RenderOptions readScene(const std::string& text, const std::string& path) {
    render_cli::RenderOptions options;
    const auto applied = render_cli::applySceneText(text, path, options);
    EXPECT_TRUE(applied) << (applied ? "" : applied.error().message);
    return options;
}

std::vector<hatch::Material> materialsOf(const render_cli::RenderOptions& options) {
    auto materials = render_cli::objectMaterials(options, 1, {2, 3});
    if (auto* failure = std::get_if<render_cli::RenderFailure>(&materials)) {
        ADD_FAILURE() << failure->message;
        return {};
    }
    return std::get<std::vector<hatch::Material>>(materials);
}

std::vector<float> tilingOf(const render_cli::RenderOptions& options) {
    std::vector<float> tiling;
    for (const render_cli::SceneObject& object : options.objects)
        tiling.push_back(object.tiling.value_or(-1.0f));
    return tiling;
}

void expectSameMaterial(const hatch::Material& a, const hatch::Material& b, size_t i) {
    SCOPED_TRACE("object " + std::to_string(i));
    EXPECT_EQ(a.tam, b.tam);
    EXPECT_EQ(a.hatching, b.hatching);
    EXPECT_EQ(a.lookup, b.lookup);
    EXPECT_EQ(a.combine, b.combine);
    EXPECT_EQ(a.tone, b.tone);
    EXPECT_EQ(a.diffuseStrength, b.diffuseStrength);
    EXPECT_EQ(a.specularStrength, b.specularStrength);
    EXPECT_EQ(a.specularIndex, b.specularIndex);
    EXPECT_EQ(a.objectColorInLookup, b.objectColorInLookup);
    EXPECT_EQ(a.showObjectColor, b.showObjectColor);
    EXPECT_EQ(a.showLightColors, b.showLightColors);
    for (int c = 0; c < 3; ++c) {
        EXPECT_EQ(a.hatchForeground[c], b.hatchForeground[c]);
        EXPECT_EQ(a.hatchBackground[c], b.hatchBackground[c]);
        EXPECT_EQ(a.outlineColor[c], b.outlineColor[c]);
    }
    EXPECT_EQ(a.lodBias, b.lodBias);
    EXPECT_EQ(a.boxFilterCellSize, b.boxFilterCellSize);
    EXPECT_EQ(a.boxFilterTransition, b.boxFilterTransition);
    EXPECT_EQ(a.surface, b.surface);
    EXPECT_EQ(a.mapping, b.mapping);
    EXPECT_EQ(a.tilingUnit, b.tilingUnit);
    EXPECT_EQ(a.outlineWidth, b.outlineWidth);
    EXPECT_EQ(a.doubleSided, b.doubleSided);
}

/// A scene with every kind of section and value the writer has to carry.
const char* kRichScene = R"({
  "width": 200, "height": 150,
  "tam": {"style": "cross45", "tone-count": 6, "finest-size": 64},
  "tams": {"fine": {"style": "parallel", "candidates": 40}, "file": "tam_file.ktx2"},
  "camera": {"distance": 4.5, "azimuth": 30, "elevation": -12.5, "fov": 40},
  "objects": [
    {"mesh": "sphere", "segments": 24, "transform": {"translate": [-1.1, 0.2, 0.1],
     "rotate": [10, 20, 30], "scale": [0.5, 0.6, 0.7]}, "tiling": 3, "color": [0.9, 0.8, 0.1]},
    {"mesh": "knot", "tube-segments": 12, "tam": "fine",
     "shading": {"phong": true, "lookup": "both", "combine": "sum", "ink": [0.8, 0.1, 0.1],
                 "outline-width": 1.5, "box-cell": 8, "box-switch": "hard", "tone": "vertex"}},
    {"model": "quad.obj", "normalize": false, "texture": "off", "tam": "file",
     "shading": {"show-light-colors": true, "spec-index": 7.25, "mapping": "field",
                 "tiling-unit": "unit"}}
  ],
  "lights": [
    {"type": "directional", "direction": [0.2, -0.7, -0.7], "color": [1, 0.95, 0.6], "intensity": 0.45},
    {"type": "point", "position": [-2.2, 0.3, 1.2], "color": [0.5, 1, 0.5], "intensity": 0.7, "start": 0.5, "range": 4},
    {"type": "spot", "position": [0, 2, 2], "direction": [0, -1, -1], "inner": 10, "outer": 25}
  ],
  "shading": {"ambient": 0.1, "ambient-color": [0.6, 0.7, 1], "paper": [1, 0.98, 0.9],
              "show-object-color": true, "lod-bias": -0.5}
})";

TEST(ViewerSceneFile, WrittenSceneReadsBackEqual) {
    const std::string dir = hatch::test::scratchDir("viewer_scene_roundtrip");
    const render_cli::RenderOptions first = readScene(kRichScene, dir + "/rich.json");
    const std::vector<hatch::Material> materials = materialsOf(first);
    ASSERT_EQ(materials.size(), 3u);
    std::vector<float> tiling = {3.0f, 1.25f, 2.0f};
    const std::string text = render_cli::sceneFileText({first, materials, tiling}, dir);
    const render_cli::RenderOptions second = readScene(text, dir + "/written.json");

    ASSERT_EQ(second.objects.size(), first.objects.size()) << text;
    for (size_t i = 0; i < first.objects.size(); ++i) {
        const render_cli::SceneObject &a = first.objects[i], &b = second.objects[i];
        EXPECT_EQ(a.mesh, b.mesh);
        EXPECT_EQ(a.modelPath, b.modelPath);
        EXPECT_EQ(a.normalize, b.normalize);
        EXPECT_EQ(a.segments, b.segments);
        EXPECT_EQ(a.tubeSegments, b.tubeSegments);
        EXPECT_EQ(a.transform.translate, b.transform.translate);
        EXPECT_EQ(a.transform.rotateDegrees, b.transform.rotateDegrees);
        EXPECT_EQ(a.transform.scale, b.transform.scale);
        EXPECT_EQ(a.color, b.color);
        EXPECT_EQ(a.texture, b.texture);
        EXPECT_EQ(a.tam, b.tam);
    }
    EXPECT_EQ(tilingOf(second), tiling) << "each object's tiling as drawn";
    const std::vector<hatch::Material> reread = materialsOf(second);
    ASSERT_EQ(reread.size(), materials.size());
    for (size_t i = 0; i < materials.size(); ++i)
        expectSameMaterial(materials[i], reread[i], i);

    ASSERT_EQ(second.lights.size(), first.lights.size());
    for (size_t i = 0; i < first.lights.size(); ++i) {
        const hatch::Light &a = first.lights[i], &b = second.lights[i];
        EXPECT_EQ(a.type, b.type);
        for (int c = 0; c < 3; ++c) {
            EXPECT_EQ(a.position[c], b.position[c]);
            EXPECT_NEAR(a.direction[c], b.direction[c], 1e-6f);
            EXPECT_EQ(a.color[c], b.color[c]);
        }
        EXPECT_EQ(a.intensity, b.intensity);
        EXPECT_EQ(a.attenuationStart, b.attenuationStart);
        EXPECT_EQ(a.range, b.range);
        EXPECT_NEAR(a.spotInnerCos, b.spotInnerCos, 1e-6f);
        EXPECT_NEAR(a.spotOuterCos, b.spotOuterCos, 1e-6f);
    }
    EXPECT_EQ(second.camera.distance, first.camera.distance);
    EXPECT_EQ(second.camera.azimuthDegrees, first.camera.azimuthDegrees);
    EXPECT_EQ(second.camera.elevationDegrees, first.camera.elevationDegrees);
    EXPECT_EQ(second.camera.fovDegrees, first.camera.fovDegrees);
    EXPECT_EQ(second.shading.ambientStrength, first.shading.ambientStrength);
    for (int c = 0; c < 3; ++c) {
        EXPECT_EQ(second.shading.ambientColor[c], first.shading.ambientColor[c]);
        EXPECT_EQ(second.shading.material.hatchBackground[c],
                  first.shading.material.hatchBackground[c]);
    }
    EXPECT_EQ(second.width, 200u);
    EXPECT_EQ(second.height, 150u);
    EXPECT_EQ(hatch::bake::specToText(second.spec), hatch::bake::specToText(first.spec));
    ASSERT_EQ(second.tams.size(), 2u);
    for (size_t i = 0; i < 2; ++i) {
        EXPECT_EQ(second.tams[i].name, first.tams[i].name);
        EXPECT_EQ(second.tams[i].path, first.tams[i].path);
        EXPECT_EQ(hatch::bake::specToText(second.tams[i].spec),
                  hatch::bake::specToText(first.tams[i].spec));
    }
    // Paths under the scene's folder are written relative to it.
    EXPECT_TRUE(contains(text, R"("model": "quad.obj")")) << text;
    // Written again from what was read: the same text.
    EXPECT_EQ(render_cli::sceneFileText({second, reread, tilingOf(second)}, dir), text);
}

TEST(ViewerSceneFile, FailedWriteLeavesThePreviousFile) {
    const std::string dir = hatch::test::scratchDir("viewer_scene_atomic");
    const render_cli::RenderOptions options =
        readScene(R"({"objects": [{"mesh": "torus"}]})", dir + "/a.json");
    const std::vector<hatch::Material> materials = materialsOf(options);
    const std::vector<float> tiling = {4.0f};
    const std::string path = dir + "/scene.json";
    ASSERT_TRUE(render_cli::writeSceneFile({options, materials, tiling}, path));
    const std::vector<uint8_t> before = hatch::test::fileBytes(path);
    EXPECT_FALSE(before.empty());
    // The target is a folder: the write fails, and nothing is left behind.
    std::filesystem::create_directories(dir + "/folder.json");
    EXPECT_FALSE(render_cli::writeSceneFile({options, materials, tiling}, dir + "/folder.json"));
    EXPECT_FALSE(
        render_cli::writeSceneFile({options, materials, tiling}, dir + "/no/such/dir.json"));
    EXPECT_EQ(hatch::test::fileBytes(path), before);
    EXPECT_EQ(hatch::test::entriesOf(dir), (std::set<std::string>{"scene.json", "folder.json"}));
}

// --- scripts: parse errors ---

RunResult runViewer(const std::vector<std::string>& args) {
    return hatch::test::runProgram(viewerBinary(), args);
}

class ViewerScript : public ::testing::Test {
protected:
    void SetUp() override {
        if (viewerBinary().empty())
            GTEST_SKIP() << "hatch-viewer is not built (needs libimgui-dev and libglfw3-dev)";
        scratch_ = hatch::test::scratchDir(
            std::string("viewer_script_") +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
        const std::string runtime = scratch_ + "/xdg";
        std::filesystem::create_directories(runtime);
        ::chmod(runtime.c_str(), 0700);
        ::setenv("XDG_RUNTIME_DIR", runtime.c_str(), 1);
        ::setenv("HATCH_CACHE_DIR", (hatch::test::binaryDir() + "/viewer-test-cache").c_str(), 1);
    }
    void requireXvfb() {
        if (!std::filesystem::exists(kXvfbRun))
            GTEST_SKIP() << "xvfb-run is not installed (apt-get install xvfb xauth)";
    }
    std::string path(const std::string& name) const { return scratch_ + "/" + name; }
    /// Writes `script` and runs the viewer on it under xvfb-run for `frames` frames:
    /// validation on, the UI hidden, `scene` flags, 320×240, then the small TAM spec.
    RunResult runScript(const std::string& script, uint32_t frames,
                        const std::vector<std::string>& scene = {},
                        const std::string& lastFrame = "") {
        writeText(path("script.txt"), script);
        std::vector<std::string> args = {"-a",           "-s",           "-screen 0 640x480x24",
                                         viewerBinary(), "--validation", "--device",
                                         "lavapipe",     "--hide-ui"};
        args.insert(args.end(), scene.begin(), scene.end());
        args.insert(args.end(),
                    {"--width", std::to_string(kWidth), "--height", std::to_string(kHeight)});
        args.insert(args.end(), kSmallSpec.begin(), kSmallSpec.end());
        args.insert(args.end(),
                    {"--frames", std::to_string(frames), "--script", path("script.txt")});
        if (!lastFrame.empty())
            args.insert(args.end(), {"--screenshot", lastFrame});
        return hatch::test::runProgram(kXvfbRun, args);
    }
    /// hatch-render's picture of `args` at 320×240 with the small TAM spec.
    void render(std::vector<std::string> args, const std::string& out) {
        args.insert(args.end(),
                    {"--width", std::to_string(kWidth), "--height", std::to_string(kHeight),
                     "--device", "lavapipe", "--validation", "--out", out});
        args.insert(args.end(), kSmallSpec.begin(), kSmallSpec.end());
        const RunResult run = hatch::test::runProgram(hatch::test::hatchRenderBinary(), args);
        EXPECT_EQ(run.exitCode, 0) << run.err;
    }
    std::string scratch_;
};

TEST_F(ViewerScript, InvalidScriptExitsTwoBeforeAnyWindow) {
    struct Case {
        std::string text, message;
    };
    const std::vector<Case> cases = {
        {"0 set camera distance 4\nx screenshot a.png\n",
         ":2: the frame 'x': expected an integer in 0..1000000"},
        {"# comment\n\n3 jump\n",
         ":3: unknown action 'jump' (set, load, save, screenshot, record, discard, clip, spin, "
         "orbit, zoom, or a viewer action: add-light, remove-light, light, object, load-tam, "
         "rebake, cancel-rebake, export-tam, show-tam-cells)"},
        {"0 set object 0 ink 2,0,0\n", ":1: set object 0 ink '2,0,0': "},
        {"0 set object 0 wobble 1\n", ":1: set object: unknown key 'wobble'"},
        {"0 set light 9 intensity 1\n", ":1: set light '9': the scene has 8 (0-7)"},
        {"0 load preset fig9_9\n", ":1: load preset: no preset 'fig9_9' (fig3_2, "},
        {"0 clip speed -1\n", ":1: clip speed '-1': "},
        {"0 set camera fov\n", ":1: set camera: expected 'set camera KEY VALUE'"},
        {"0 load scene\n", ":1: load: expected 'load scene FILE'"},
        {"0 set object 0 ink \x1b[31m\n", ":1: set object 0 ink '\\x1b[31m': "},
    };
    for (const Case& c : cases) {
        writeText(path("bad.txt"), c.text);
        const RunResult run = runViewer({"--script", path("bad.txt"), "--frames", "1"});
        EXPECT_EQ(run.exitCode, 2) << c.text;
        EXPECT_EQ(run.out, "");
        EXPECT_EQ(hatch::test::lines(run.err).size(), 1u) << run.err;
        EXPECT_TRUE(
            contains(run.err, "hatch-viewer: error: --script: " + path("bad.txt") + c.message))
            << run.err;
    }
    const RunResult missing = runViewer({"--script", path("none.txt"), "--frames", "1"});
    EXPECT_EQ(missing.exitCode, 2);
    EXPECT_TRUE(contains(missing.err, "none.txt: no such file")) << missing.err;
    const RunResult preset = runViewer({"--preset", "nope", "--frames", "1"});
    EXPECT_EQ(preset.exitCode, 2);
    EXPECT_TRUE(contains(preset.err, "--preset 'nope': no such preset")) << preset.err;
}

TEST(ViewerPresets, EveryPresetFileIsAValidScene) {
    for (const hatch::viewer::Preset& preset : hatch::viewer::presets()) {
        render_cli::RenderOptions options;
        const std::string file = hatch::viewer::presetPath(preset);
        const auto applied = render_cli::applySceneFile(file, options);
        EXPECT_TRUE(applied) << file << ": " << (applied ? "" : applied.error().message);
    }
    EXPECT_NE(hatch::viewer::findPreset("fig3_2"), nullptr);
    EXPECT_NE(hatch::viewer::findPreset("fig6_3"), nullptr);
    EXPECT_NE(hatch::viewer::findPreset("fig6_8"), nullptr);
    EXPECT_EQ(hatch::viewer::findPreset("fig6_99"), nullptr);
}

// --- windowed runs ---

/// Mean of channel `c` over the image, 0…255.
double meanOf(const Rgb8& image, int c) {
    double sum = 0;
    for (size_t i = 0; i < image.pixels.size(); i += 3)
        sum += image.pixels[i + size_t(c)];
    return sum / double(std::max<size_t>(image.pixels.size() / 3, 1));
}

void expectClean(const RunResult& run) {
    EXPECT_EQ(run.exitCode, 0) << run.err;
    EXPECT_EQ(run.err, "");
}

TEST_F(ViewerScript, ActionsChangeFieldsAndTakeScreenshots) {
    requireXvfb();
    const RunResult run = runScript("0 screenshot " + path("a.png") +
                                        "\n"
                                        "1 set object 0 ink 0.8,0.1,0.1  # red strokes\n"
                                        "1 set camera distance 6\n"
                                        "2 screenshot " +
                                        path("b.png") +
                                        "\n"
                                        "3 set object 0 phong true\n"
                                        "3 screenshot " +
                                        path("c.png") + "\n",
                                    4);
    expectClean(run);
    for (const char* name : {"a.png", "b.png", "c.png"})
        EXPECT_TRUE(contains(run.out, "wrote " + path(name))) << run.out;
    const Rgb8 a = readRgb(path("a.png")), b = readRgb(path("b.png")), c = readRgb(path("c.png"));
    ASSERT_EQ(a.width, kWidth);
    // Grey ink at first; then red ink (red above green), and a smaller, farther knot.
    EXPECT_NEAR(meanOf(a, 0), meanOf(a, 1), 0.2);
    EXPECT_GT(meanOf(b, 0) - meanOf(b, 1), 0.8);
    EXPECT_LT(inkOf(b), inkOf(a));
    // No hatching: a continuous tone, changed from the strokes.
    EXPECT_GT(changedFraction(b, c), 0.02);
}

TEST_F(ViewerScript, SavedSceneRendersTheSameInHatchRender) {
    requireXvfb();
    const RunResult run =
        runScript("0 set object 0 tone vertex\n"
                  "0 set light 0 direction -0.3,-0.8,-0.5\n"
                  "0 set camera azimuth 40\n"
                  "0 set ambient 0.1\n"
                  "1 save scene " +
                      path("saved.json") + "\n2 screenshot " + path("viewer.png") + "\n",
                  3, {"--mesh", "torus"});
    expectClean(run);
    EXPECT_TRUE(contains(run.out, "saved " + path("saved.json"))) << run.out;
    ASSERT_TRUE(std::filesystem::exists(path("saved.json")));
    render({"--scene", path("saved.json")}, path("render.png"));
    const Rgb8 viewer = readRgb(path("viewer.png")), rendered = readRgb(path("render.png"));
    EXPECT_GT(inkOf(viewer), 0.005) << "strokes are drawn";
    EXPECT_LT(changedFraction(viewer, rendered, 8), 0.001);
    // Without the edits the pictures differ: the comparison can fail.
    render({"--mesh", "torus"}, path("unedited.png"));
    EXPECT_GT(changedFraction(viewer, readRgb(path("unedited.png"))), 0.02);
}

TEST_F(ViewerScript, PresetMatchesHatchRenderOfItsScene) {
    requireXvfb();
    const RunResult run =
        runScript("0 screenshot " + path("preset.png") + "\n", 1, {"--preset", "fig6_13"});
    expectClean(run);
    render({"--scene", hatch::viewer::presetPath(*hatch::viewer::findPreset("fig6_13"))},
           path("render.png"));
    const Rgb8 viewer = readRgb(path("preset.png")), rendered = readRgb(path("render.png"));
    EXPECT_GT(meanOf(viewer, 0) - meanOf(viewer, 2), 1.0) << "the coloured lights show";
    EXPECT_LT(changedFraction(viewer, rendered, 8), 0.001);
}

TEST_F(ViewerScript, BadFilesKeepThePreviousScene) {
    requireXvfb();
    writeText(path("corrupt.json"), "{\"objects\": [");
    writeText(path("invalid.json"), R"({"objects": [{"mesh": "cube"}]})");
    writeText(path("corrupt.obj"), "v 1 2\nf 1 2 9\n");
    writeText(path("good.json"), R"({"objects": [{"mesh": "sphere"}], "camera": {"distance": 4}})");
    const RunResult run = runScript(
        "0 screenshot " + path("before.png") +
            "\n"
            "1 load scene " +
            path("missing.json") + "\n1 load scene " + path("corrupt.json") + "\n1 load scene " +
            path("invalid.json") + "\n1 load model " + path("corrupt.obj") + "\n2 screenshot " +
            path("after.png") + "\n3 load scene " + path("good.json") + "\n4 screenshot " +
            path("good.png") + "\n",
        5);
    EXPECT_EQ(run.exitCode, 0) << run.err;
    const std::vector<std::string> errors = hatch::test::lines(run.err);
    ASSERT_EQ(errors.size(), 4u) << run.err;
    EXPECT_TRUE(contains(errors[0], "script.txt:2: '" + path("missing.json") + "': no such file"))
        << errors[0];
    EXPECT_TRUE(contains(errors[1], "script.txt:3: '" + path("corrupt.json") + "': not valid JSON"))
        << errors[1];
    EXPECT_TRUE(contains(errors[2], "objects[0].mesh")) << errors[2];
    EXPECT_TRUE(contains(errors[3], "script.txt:5: ")) << errors[3];
    EXPECT_TRUE(contains(run.out, "opened " + path("good.json"))) << run.out;
    const Rgb8 before = readRgb(path("before.png")), after = readRgb(path("after.png"));
    EXPECT_EQ(before.pixels, after.pixels) << "the knot stays";
    EXPECT_GT(changedFraction(before, readRgb(path("good.png"))), 0.05) << "the sphere replaced it";
}

TEST_F(ViewerScript, UnsavedChangesAreNotReplacedWithoutDiscard) {
    requireXvfb();
    writeText(path("good.json"), R"({"objects": [{"mesh": "sphere"}], "camera": {"distance": 4}})");
    const RunResult run =
        runScript("0 set object 0 phong true\n"
                  "1 load scene " +
                      path("good.json") + "\n2 screenshot " + path("kept.png") +
                      "\n3 discard\n3 load scene " + path("good.json") + "\n4 screenshot " +
                      path("replaced.png") + "\n5 set camera distance 5\n5 save scene " +
                      path("s.json") + "\n6 load scene " + path("good.json") + "\n",
                  7);
    EXPECT_EQ(run.exitCode, 0) << run.err;
    const std::vector<std::string> errors = hatch::test::lines(run.err);
    ASSERT_EQ(errors.size(), 1u) << run.err;
    EXPECT_TRUE(contains(errors[0], "script.txt:2: the scene has unsaved changes; not replaced"))
        << errors[0];
    // A saved scene is not modified: the last load goes ahead.
    size_t opened = 0;
    for (const std::string& line : hatch::test::lines(run.out))
        opened += contains(line, "opened " + path("good.json"));
    EXPECT_EQ(opened, 2u) << run.out;
    const Rgb8 kept = readRgb(path("kept.png")), replaced = readRgb(path("replaced.png"));
    EXPECT_GT(changedFraction(kept, replaced), 0.05);
}

TEST_F(ViewerScript, ClipTimelineAndSpin) {
    requireXvfb();
    const std::string bend = modelsDir() + "/bend.gltf";
    const RunResult run = runScript("0 clip pause\n0 screenshot " + path("t0.png") +
                                        "\n1 clip time 0.5\n1 screenshot " + path("t05.png") +
                                        "\n2 clip time 1\n2 screenshot " + path("t1.png") +
                                        "\n3 spin object 0 900\n3 clip play\n3 clip speed 0\n"
                                        "4 clip speed 1\n5 screenshot " +
                                        path("spun.png") + "\n",
                                    6, {"--model", bend, "--animation", "bend"});
    expectClean(run);
    const Rgb8 t0 = readRgb(path("t0.png")), t05 = readRgb(path("t05.png")),
               t1 = readRgb(path("t1.png")), spun = readRgb(path("spun.png"));
    EXPECT_GT(changedFraction(t0, t05, 32), 0.005) << "the joint has turned";
    EXPECT_EQ(t0.pixels, t1.pixels) << "the 1 s clip wraps to its start";
    EXPECT_GT(changedFraction(t05, spun, 32), 0.005) << "the model has spun, the clip played on";
    // hatch-render's picture of the same clip time: the strokes stay on the skinned surface.
    render({"--model", bend, "--animation", "bend", "--animation-time", "0.5"}, path("render.png"));
    EXPECT_LT(changedFraction(t05, readRgb(path("render.png")), 8), 0.001);
}

} // namespace

namespace {

/// The number of frames (subimages) of an image file.
int subimagesOf(const std::string& file) {
    auto in = OIIO::ImageInput::open(file);
    if (!in)
        return 0;
    int count = 0;
    while (in->seek_subimage(count, 0))
        ++count;
    return count;
}

TEST_F(ViewerScript, RecordsAFrameSequenceAndAGif) {
    requireXvfb();
    const std::string folder = path("rec");
    const RunResult run =
        runScript("0 spin object 0 300\n0 record start " + folder + "\n3 record stop\n", 5);
    expectClean(run);
    EXPECT_TRUE(contains(run.out, "wrote " + folder + "/recording.gif")) << run.out;
    EXPECT_EQ(hatch::test::entriesOf(folder),
              (std::set<std::string>{"frame_0000.png", "frame_0001.png", "frame_0002.png",
                                     "recording.gif"}));
    EXPECT_EQ(subimagesOf(folder + "/recording.gif"), 3);
    // The knot turns 30 degrees a frame: the frames differ.
    EXPECT_GT(changedFraction(readRgb(folder + "/frame_0000.png"),
                              readRgb(folder + "/frame_0002.png"), 32),
              0.01);
}

} // namespace

namespace {

// An object moved, turned and scaled in the viewer is saved so: hatch-render draws the saved
// scene as the viewer showed it (a model, whose box centring comes after the transform).
TEST_F(ViewerScript, MovedObjectIsSavedWhereItIsShown) {
    requireXvfb();
    const std::string bend = modelsDir() + "/bend.gltf";
    const RunResult run =
        runScript("0 screenshot " + path("before.png") +
                      "\n1 set object 0 translate 0.4,-0.2,0.3\n"
                      "1 set object 0 rotate 0,35,-20\n"
                      "1 set object 0 scale 0.8\n"
                      "1 save scene " +
                      path("moved.json") + "\n2 screenshot " + path("moved.png") + "\n",
                  3, {"--model", bend});
    expectClean(run);
    const Rgb8 before = readRgb(path("before.png")), moved = readRgb(path("moved.png"));
    EXPECT_GT(changedFraction(before, moved), 0.02);
    render({"--scene", path("moved.json")}, path("render.png"));
    EXPECT_LT(changedFraction(moved, readRgb(path("render.png")), 8), 0.001);
}

} // namespace

namespace {

// The scripted light orbit, camera orbit and zoom (thesis Figs 6.4, 6.5, 6.7) per second of the
// timeline (1/10 s a frame in a --frames run) give the frames hatch-render's --light-orbit,
// --orbit and --zoom give over its frames.
TEST_F(ViewerScript, OrbitsAndZoomMatchHatchRender) {
    requireXvfb();
    // 150 degrees a second: 30 degrees at frame 2 (0.2 s), as frame 1 of 3 with 90 degrees.
    RunResult run = runScript("0 orbit light 150\n2 screenshot " + path("light.png") + "\n", 3);
    expectClean(run);
    render({"--light-orbit", "90", "--frames", "3"}, path("light/f.png"));
    EXPECT_LT(changedFraction(readRgb(path("light.png")), readRgb(path("light/f_0001.png")), 8),
              0.001);
    EXPECT_GT(changedFraction(readRgb(path("light.png")), readRgb(path("light/f_0000.png")), 8),
              0.005)
        << "the lights have turned";
    run = runScript(
        "0 orbit camera 300\n0 zoom camera 5\n2 screenshot " + path("camera.png") + "\n", 3);
    expectClean(run);
    // 300 degrees and 5 units a second: at frame 2 (0.2 s) 60 degrees round and at distance
    // 3 + 1, as frame 2 of 3 with --orbit 90 and --zoom 4,4.
    render({"--orbit", "90", "--zoom", "4,4", "--frames", "3"}, path("camera/f.png"));
    EXPECT_LT(changedFraction(readRgb(path("camera.png")), readRgb(path("camera/f_0002.png")), 8),
              0.001);
}

} // namespace

namespace {

/// The mean x of the dark pixels (the strokes), in pixels.
double inkCentreX(const Rgb8& image) {
    double sum = 0;
    size_t count = 0;
    for (uint32_t y = 0; y < image.height; ++y)
        for (uint32_t x = 0; x < image.width; ++x) {
            const uint8_t* p = image.at(x, y);
            if (std::max({p[0], p[1], p[2]}) < 100) {
                sum += x;
                ++count;
            }
        }
    return count == 0 ? 0 : sum / double(count);
}

// Panning (a middle or right drag; "set camera pan" in a script) moves the picture sideways.
TEST_F(ViewerScript, PanMovesThePictureSideways) {
    requireXvfb();
    const RunResult run =
        runScript("0 screenshot " + path("centre.png") + "\n1 set camera pan 0.6,0\n1 screenshot " +
                      path("right.png") + "\n2 set camera pan -0.6,0\n" + "2 screenshot " +
                      path("left.png") + "\n",
                  3);
    expectClean(run);
    const double centre = inkCentreX(readRgb(path("centre.png")));
    EXPECT_GT(inkCentreX(readRgb(path("right.png"))), centre + 15);
    EXPECT_LT(inkCentreX(readRgb(path("left.png"))), centre - 15);
}

} // namespace

namespace {

// A script runs the control panel's actions too: a live re-bake started by the script swaps in
// the TAM hatch-render bakes from the same spec (the run goes on until it has).
TEST_F(ViewerScript, ScriptRunsTheLiveRebake) {
    requireXvfb();
    const RunResult run = runScript("0 screenshot " + path("before.png") +
                                        "\n0 rebake style=parallel base-angle=45\n",
                                    2, {}, path("after.png"));
    expectClean(run);
    render({"--style", "parallel", "--base-angle", "45"}, path("render.png"));
    const Rgb8 before = readRgb(path("before.png")), after = readRgb(path("after.png"));
    EXPECT_GT(changedFraction(before, after), 0.02) << "the re-baked TAM shows";
    EXPECT_LT(changedFraction(after, readRgb(path("render.png")), 8), 0.001);
}

} // namespace

namespace {

// The panel's edits are saved too: a live re-bake's spec and an object colour, so hatch-render
// draws the saved scene as the viewer showed it.
TEST_F(ViewerScript, SavedSceneCarriesTheRebakeAndTheObjectColour) {
    requireXvfb();
    const RunResult run =
        runScript("0 rebake style=parallel base-angle=45\n"
                  "0 object 0 color 0.9,0.3,0.2\n"
                  "0 object 0 show-object-color true\n"
                  "end save scene " +
                      path("saved.json") + "\nend screenshot " + path("viewer.png") + "\n",
                  2);
    expectClean(run);
    ASSERT_TRUE(std::filesystem::exists(path("saved.json"))) << run.out;
    // Saved after the swap ("end"): the re-bake's spec is in the file.
    const std::vector<uint8_t> bytes = hatch::test::fileBytes(path("saved.json"));
    const std::string saved(bytes.begin(), bytes.end());
    EXPECT_TRUE(contains(saved, R"("style": "parallel")")) << saved;
    render({"--scene", path("saved.json")}, path("render.png"));
    const Rgb8 viewer = readRgb(path("viewer.png"));
    EXPECT_GT(meanOf(viewer, 0) - meanOf(viewer, 2), 1.0) << "the object colour shows";
    EXPECT_LT(changedFraction(viewer, readRgb(path("render.png")), 8), 0.001);
}

} // namespace

namespace {

/// Pixels next to an edge of `image`: a 4-neighbour differs by more than 16 in a channel, or a
/// pixel within `reach` of one that does.
std::vector<bool> edgeMask(const Rgb8& image, int reach) {
    const int w = int(image.width), h = int(image.height);
    std::vector<bool> edge(size_t(w) * size_t(h), false);
    const auto differs = [&](int x0, int y0, int x1, int y1) {
        const uint8_t *a = image.at(uint32_t(x0), uint32_t(y0)),
                      *b = image.at(uint32_t(x1), uint32_t(y1));
        for (int c = 0; c < 3; ++c)
            if (std::abs(int(a[c]) - int(b[c])) > 16)
                return true;
        return false;
    };
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            if ((x + 1 < w && differs(x, y, x + 1, y)) || (y + 1 < h && differs(x, y, x, y + 1)))
                for (int dy = -reach; dy <= reach + 1; ++dy)
                    for (int dx = -reach; dx <= reach + 1; ++dx)
                        if (x + dx >= 0 && x + dx < w && y + dy >= 0 && y + dy < h)
                            edge[size_t(y + dy) * size_t(w) + size_t(x + dx)] = true;
    return edge;
}

// --msaa 4: the viewer's pass draws 4 samples a pixel and resolves them into the swapchain
// image. The picture differs from --msaa 1 only along edges (strokes, silhouettes), and is
// hatch-render's --msaa 4 picture of the same scene.
TEST_F(ViewerScript, MsaaSmoothsEdgesOnlyAndMatchesHatchRender) {
    requireXvfb();
    RunResult run = runScript("", 1, {"--msaa", "1"}, path("one.png"));
    expectClean(run);
    run = runScript("", 1, {"--msaa", "4"}, path("four.png"));
    expectClean(run);
    const Rgb8 one = readRgb(path("one.png")), four = readRgb(path("four.png"));
    ASSERT_EQ(four.width, kWidth);
    const std::vector<bool> edges = edgeMask(one, 2);
    size_t changed = 0, changedOffEdges = 0;
    for (size_t i = 0; i < one.pixels.size(); i += 3) {
        bool differs = false;
        for (size_t c = 0; c < 3; ++c)
            differs = differs || std::abs(int(one.pixels[i + c]) - int(four.pixels[i + c])) > 8;
        if (!differs)
            continue;
        ++changed;
        if (!edges[i / 3])
            ++changedOffEdges;
    }
    const double pixels = double(one.pixels.size() / 3);
    EXPECT_GT(double(changed) / pixels, 0.005) << "4 samples change the edges";
    EXPECT_LT(double(changed) / pixels, 0.5);
    // The few others lie on triangle edges inside the surface, where the samples of two
    // triangles' interpolated tones are averaged (measured: 20 of 1413 changed pixels).
    EXPECT_LT(double(changedOffEdges), 0.03 * double(changed))
        << changedOffEdges << " of " << changed << " changed pixels lie off the edges";
    render({"--msaa", "4"}, path("render4.png"));
    EXPECT_LT(changedFraction(four, readRgb(path("render4.png")), 8), 0.001);
    render({"--msaa", "1"}, path("render1.png"));
    EXPECT_GT(changedFraction(four, readRgb(path("render1.png")), 8), 0.005)
        << "the comparison tells 4 samples from 1";
}

// With the UI shown (ImGui's pipeline at the pass's 4 samples) and a resize, --msaa 4 stays
// validation-clean; counts the device does not offer are refused with the ones it does.
TEST_F(ViewerScript, MsaaWithTheUiAndRefusedCounts) {
    requireXvfb();
    const RunResult ui = hatch::test::runProgram(kXvfbRun, {"-a",
                                                            "-s",
                                                            "-screen 0 640x480x24",
                                                            viewerBinary(),
                                                            "--validation",
                                                            "--device",
                                                            "lavapipe",
                                                            "--width",
                                                            "320",
                                                            "--height",
                                                            "240",
                                                            "--tone-count",
                                                            "6",
                                                            "--finest-size",
                                                            "64",
                                                            "--level-count",
                                                            "3",
                                                            "--candidates",
                                                            "32",
                                                            "--msaa",
                                                            "4",
                                                            "--frames",
                                                            "3",
                                                            "--screenshot",
                                                            path("ui.png")});
    expectClean(ui);
    EXPECT_EQ(readRgb(path("ui.png")).width, kWidth);
    const RunResult bad = runViewer({"--msaa", "3", "--frames", "1"});
    hatch::test::expectBadInput(bad, "hatch-viewer", "--msaa '3': expected 1, 2, 4 or 8");
    // lavapipe offers 1 and 4 samples: 8 is a runtime error naming them.
    const RunResult eight = hatch::test::runProgram(kXvfbRun, {"-a",
                                                               viewerBinary(),
                                                               "--device",
                                                               "lavapipe",
                                                               "--width",
                                                               "64",
                                                               "--height",
                                                               "64",
                                                               "--tone-count",
                                                               "6",
                                                               "--finest-size",
                                                               "64",
                                                               "--level-count",
                                                               "3",
                                                               "--candidates",
                                                               "32",
                                                               "--msaa",
                                                               "8",
                                                               "--frames",
                                                               "1"});
    EXPECT_EQ(eight.exitCode, 1);
    EXPECT_TRUE(contains(eight.err, "--msaa 8: the device's framebuffers allow 1, 4 samples"))
        << eight.err;
}

// The animation's state and the rest of what the viewer shows are saved: the camera's pan, the
// object's spin (its angle so far and its rate), the light and camera orbits (the angles in the
// lights and the azimuth, the rates in "animation"), the zoom and Material::ambientScale. The
// saved scene is hatch-render's picture of the frame shown; opened again, the viewer shows it
// and keeps the rates.
TEST_F(ViewerScript, ZoomStopsWhereSceneFilesDoSoASavedSceneLoads) {
    requireXvfb();
    // 500 units a second for two steps of 0.1 s would take the camera to 103 units, past the
    // 45 that a scene file's camera.distance accepts; the viewer stops there, so hatch-render
    // renders what it saves.
    const RunResult run =
        runScript("0 zoom camera 500\n3 save scene " + path("far.json") + "\n", 4);
    expectClean(run);
    const std::vector<uint8_t> bytes = hatch::test::fileBytes(path("far.json"));
    const std::string saved(bytes.begin(), bytes.end());
    EXPECT_TRUE(contains(saved, R"("distance": 45)")) << saved;
    render({"--scene", path("far.json")}, path("far.png"));
}

TEST_F(ViewerScript, SavedSceneKeepsPanSpinOrbitsZoomAndAmbientScale) {
    requireXvfb();
    // Frame 2 is drawn with the pose after two steps of 0.1 s; the save at frame 3 comes
    // before frame 3 moves it on.
    const RunResult run =
        runScript("0 set camera pan 0.3,0.2\n"
                  "0 object 0 ambient-scale 0.3\n"
                  "0 set ambient 0.4\n"
                  "0 spin object 0 100\n"
                  "0 orbit light 150\n"
                  "0 orbit camera 60\n"
                  "0 zoom camera 1\n"
                  "2 screenshot " +
                      path("viewer.png") + "\n3 save scene " + path("saved.json") + "\n",
                  4);
    expectClean(run);
    const std::vector<uint8_t> bytes = hatch::test::fileBytes(path("saved.json"));
    const std::string saved(bytes.begin(), bytes.end());
    for (const char* key :
         {R"("pan": [0.3, 0.2])", R"("ambient-scale": 0.3)", R"("spin": 20)",
          R"("spin-speed": 100)", R"("orbit-speed": 60)", R"("light-orbit-speed": 150)",
          R"("zoom-speed": 1)", R"("azimuth": 12)"})
        EXPECT_TRUE(contains(saved, key)) << key << " in\n" << saved;
    render({"--scene", path("saved.json")}, path("render.png"));
    const Rgb8 viewer = readRgb(path("viewer.png")), rendered = readRgb(path("render.png"));
    EXPECT_GT(inkOf(viewer), 0.005);
    EXPECT_EQ(changedFraction(viewer, rendered, 0), 0.0) << "no pixel differs";
    render({}, path("unedited.png"));
    EXPECT_GT(changedFraction(viewer, readRgb(path("unedited.png"))), 0.02)
        << "the comparison can fail";
    // Opened again: frame 0 is the saved pose, and the rates are there to be saved again.
    const RunResult again = runScript("0 save scene " + path("again.json") + "\n", 1,
                                      {"--scene", path("saved.json")}, path("reopened.png"));
    expectClean(again);
    EXPECT_EQ(changedFraction(readRgb(path("reopened.png")), rendered, 0), 0.0);
    // The rates again (the lights' directions are normalised when read: not the same digits).
    const std::vector<uint8_t> againBytes = hatch::test::fileBytes(path("again.json"));
    const std::string resaved(againBytes.begin(), againBytes.end());
    for (const char* key : {R"("spin": 20)", R"("spin-speed": 100)", R"("orbit-speed": 60)",
                            R"("light-orbit-speed": 150)", R"("zoom-speed": 1)",
                            R"("pan": [0.3, 0.2])", R"("ambient-scale": 0.3)"})
        EXPECT_TRUE(contains(resaved, key)) << key << " in\n" << resaved;
}

// The timeline is saved as shown: each clip's time as its "animation-time" (hatch-render poses
// the same), and the timeline's speed and pause ("clip-speed", "clip-playing"), which the
// viewer takes up again when it opens the file. Playing, the time saved is the time shown.
TEST_F(ViewerScript, SavedSceneKeepsTheTimelinesTimeSpeedAndPause) {
    requireXvfb();
    const std::string bend = modelsDir() + "/bend.gltf";
    const std::vector<std::string> model = {"--model", bend, "--animation", "bend"};
    RunResult run =
        runScript("0 clip pause\n0 clip time 0.25\n0 clip speed 0.5\n1 screenshot " +
                      path("paused.png") + "\n2 save scene " + path("paused.json") + "\n",
                  3, model);
    expectClean(run);
    const std::vector<uint8_t> bytes = hatch::test::fileBytes(path("paused.json"));
    const std::string saved(bytes.begin(), bytes.end());
    for (const char* key :
         {R"("animation-time": 0.25)", R"("clip-speed": 0.5)", R"("clip-playing": false)"})
        EXPECT_TRUE(contains(saved, key)) << key << " in\n" << saved;
    const Rgb8 paused = readRgb(path("paused.png"));
    render({"--scene", path("paused.json")}, path("render.png"));
    EXPECT_LT(changedFraction(paused, readRgb(path("render.png")), 8), 0.001);
    render(model, path("start.png"));
    EXPECT_GT(changedFraction(paused, readRgb(path("start.png")), 32), 0.005)
        << "the comparison can fail: time 0 looks different";
    // Opened again: still paused at 0.25 s two frames on, and saved again the same.
    run = runScript("2 save scene " + path("again.json") + "\n", 3,
                    {"--scene", path("paused.json")}, path("reopened.png"));
    expectClean(run);
    EXPECT_EQ(changedFraction(paused, readRgb(path("reopened.png")), 0), 0.0);
    const std::vector<uint8_t> againBytes = hatch::test::fileBytes(path("again.json"));
    const std::string again(againBytes.begin(), againBytes.end());
    for (const char* key :
         {R"("animation-time": 0.25)", R"("clip-speed": 0.5)", R"("clip-playing": false)"})
        EXPECT_TRUE(contains(again, key)) << key << " in\n" << again;
    // Playing at 0.5x: frame 2 is drawn 0.25 + 2 steps of 0.1 s x 0.5 = 0.35 s in; the save at
    // frame 3 comes before frame 3 moves it on.
    run = runScript("0 clip time 0.25\n0 clip speed 0.5\n2 screenshot " + path("playing.png") +
                        "\n3 save scene " + path("playing.json") + "\n",
                    4, model);
    expectClean(run);
    const std::vector<uint8_t> playingBytes = hatch::test::fileBytes(path("playing.json"));
    const std::string playing(playingBytes.begin(), playingBytes.end());
    EXPECT_TRUE(contains(playing, R"("animation-time": 0.35)")) << playing;
    EXPECT_FALSE(contains(playing, "clip-playing")) << "playing is the default";
    render({"--scene", path("playing.json")}, path("render_playing.png"));
    EXPECT_LT(changedFraction(readRgb(path("playing.png")), readRgb(path("render_playing.png")), 8),
              0.001);
}

// A TAM loaded from a KTX2 file and re-baked live is saved with the re-bake's spec, not its
// file (which holds the TAM before the re-bake): hatch-render bakes the same TAM from it.
TEST_F(ViewerScript, RebakedKtx2TamIsSavedAsItsSpec) {
    requireXvfb();
    RunResult run = runScript("0 export-tam 0 ktx2 " + path("small.ktx2") + "\n", 1);
    expectClean(run);
    ASSERT_TRUE(std::filesystem::exists(path("small.ktx2"))) << run.out;
    // --tam FILE takes no spec flags: runScript's small spec is left out.
    writeText(path("rebake.txt"), "0 rebake style=parallel base-angle=45\nend save scene " +
                                      path("saved.json") + "\nend screenshot " +
                                      path("viewer.png") + "\n");
    run = hatch::test::runProgram(
        kXvfbRun,
        {"-a", "-s", "-screen 0 640x480x24", viewerBinary(), "--validation", "--device", "lavapipe",
         "--hide-ui", "--tam", path("small.ktx2"), "--width", std::to_string(kWidth), "--height",
         std::to_string(kHeight), "--frames", "2", "--script", path("rebake.txt")});
    expectClean(run);
    const std::vector<uint8_t> bytes = hatch::test::fileBytes(path("saved.json"));
    const std::string saved(bytes.begin(), bytes.end());
    EXPECT_TRUE(contains(saved, R"("style": "parallel")")) << saved;
    EXPECT_FALSE(contains(saved, "small.ktx2")) << saved;
    const RunResult rendered =
        hatch::test::runProgram(hatch::test::hatchRenderBinary(),
                                {"--scene", path("saved.json"), "--width", std::to_string(kWidth),
                                 "--height", std::to_string(kHeight), "--device", "lavapipe",
                                 "--validation", "--out", path("render.png")});
    EXPECT_EQ(rendered.exitCode, 0) << rendered.err;
    EXPECT_LT(changedFraction(readRgb(path("viewer.png")), readRgb(path("render.png")), 8), 0.001);
}

} // namespace
