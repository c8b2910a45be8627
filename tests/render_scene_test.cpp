// hatch-render --scene / --model end to end: a scene file renders several objects (meshes and
// models) with its camera, lights, shading, TAM and output; flags after --scene override it;
// every bad scene fails with exit code 2, one error line naming the place in the file, and
// no output files.
#include "hatch/bake/stroke_profile.hpp"

#include "process_runner.hpp"
#include "test_paths.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <numeric>
#include <set>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

using hatch::test::contains;
using hatch::test::entriesOf;
using hatch::test::fileBytes;
using hatch::test::lines;
using hatch::test::runHatchRender;
using hatch::test::RunResult;
using hatch::test::writeText;

std::string modelsDir() {
    return hatch::test::dataDir() + "/models";
}

/// A TAM small enough to bake in a moment on lavapipe, as a scene's "tam" value.
const std::string kTinyTam = R"({"tone-count": 4, "candidates": 16, "candidates-dark": 16,
                                 "finest-size": 64, "level-count": 2})";

/// The same TAM as flags.
const std::vector<std::string> kTinySpecFlags = {"--tone-count",      "4",  "--candidates",  "16",
                                                 "--candidates-dark", "16", "--finest-size", "64",
                                                 "--level-count",     "2"};

/// A good scene of two meshes and a textured model; `extra` adds top-level members.
std::string goodScene(const std::string& extra = "") {
    return R"({
  "description": "two meshes and a model",
  "width": 64, "height": 48,
  "output": "out/scene.png",
  "tam": )" +
           kTinyTam +
           R"(,
  "camera": {"distance": 4, "azimuth": 30, "elevation": 25, "fov": 50},
  "objects": [
    {"name": "ball", "mesh": "sphere", "segments": 24, "color": [1, 0.5, 0.25],
     "transform": {"translate": [-0.8, 0, 0], "rotate": [0, 45, 10], "scale": 0.6}},
    {"mesh": "plane", "segments": 4, "tiling": 3,
     "transform": {"translate": [0, -0.7, 0], "scale": [2, 1, 2]}},
    {"model": ")" +
           modelsDir() +
           R"(/quad.gltf", "transform": {"translate": [0.8, 0, 0], "scale": 0.5}}
  ],
  "lights": [
    {"type": "directional", "direction": [1, -1, -1], "intensity": 0.8},
    {"type": "point", "position": [0, 2, 2], "color": [1, 0.9, 0.8], "start": 1, "range": 8},
    {"type": "spot", "position": [0, 3, 0], "direction": [0, -1, 0], "inner": 20, "outer": 35}
  ],
  "shading": {"ambient": 0.1, "specular": 0.2, "lookup": "both", "tone": "filtered",
              "surface": "hatched", "mapping": "auto", "outline-width": 1,
              "outline-color": [0.1, 0.1, 0.1], "show-object-color": true, "phong": false}
)" + extra +
           "}\n";
}

/// The width and height in a PNG's IHDR chunk, and its colour type (2 = RGB).
struct PngHeader {
    uint32_t width = 0, height = 0;
    int colorType = -1;
};

PngHeader pngHeader(const std::string& path) {
    const std::vector<uint8_t> png = fileBytes(path);
    if (png.size() < 33 || std::string(png.begin() + 12, png.begin() + 16) != "IHDR")
        return {};
    auto be32 = [&](size_t at) {
        return uint32_t(png[at]) << 24 | uint32_t(png[at + 1]) << 16 | uint32_t(png[at + 2]) << 8 |
               uint32_t(png[at + 3]);
    };
    return {be32(16), be32(20), png[25]};
}

/// The mean ink of the image read as a stroke image (dark = ink).
double meanInk(const std::string& path) {
    auto image = hatch::bake::loadStrokeProfile(path);
    if (!image.ok()) {
        ADD_FAILURE() << image.error().message;
        return 0;
    }
    return std::accumulate(image->darkness.begin(), image->darkness.end(), 0.0) / 255.0 /
           double(image->darkness.size());
}

class RenderScene : public testing::Test {
protected:
    void SetUp() override {
        ASSERT_TRUE(fs::exists(hatch::test::hatchRenderBinary()))
            << hatch::test::hatchRenderBinary()
            << " does not exist: build the hatch-render target first";
    }
};

TEST_F(RenderScene, GoodSceneRendersEveryObject) {
    const std::string dir = hatch::test::scratchDir("render_scene_good");
    writeText(dir + "/scene.json", goodScene());
    const RunResult run = runHatchRender({"--scene", dir + "/scene.json", "--validation"});
    ASSERT_EQ(run.exitCode, 0) << run.err;
    EXPECT_EQ(run.err, "");
    // The output path is relative to the scene file.
    const std::string png = dir + "/out/scene.png";
    EXPECT_TRUE(contains(run.out, "wrote " + png + "\n")) << run.out;
    EXPECT_TRUE(contains(run.out, "scene: 3 objects, 3 meshes,")) << run.out;
    EXPECT_TRUE(contains(run.out, ", 1 texture, 3 lights\n")) << run.out;
    EXPECT_TRUE(contains(run.out, "tam: baked in")) << run.out;
    EXPECT_EQ(entriesOf(dir + "/out"), std::set<std::string>{"scene.png"});
    const PngHeader header = pngHeader(png);
    EXPECT_EQ(header.width, 64u);
    EXPECT_EQ(header.height, 48u);
    EXPECT_EQ(header.colorType, 2);
    const double ink = meanInk(png);
    EXPECT_GT(ink, 0.01);
    EXPECT_LT(ink, 0.7);
}

TEST_F(RenderScene, ModelFlagRendersAModel) {
    const std::string dir = hatch::test::scratchDir("render_scene_model");
    std::vector<std::string> args = {"--model",     modelsDir() + "/hierarchy.gltf",
                                     "--width",     "48",
                                     "--height",    "48",
                                     "--mapping",   "triplanar",
                                     "--surface",   "off",
                                     "--out",       dir + "/m.png",
                                     "--validation"};
    args.insert(args.end(), kTinySpecFlags.begin(), kTinySpecFlags.end());
    const RunResult run = runHatchRender(args);
    ASSERT_EQ(run.exitCode, 0) << run.err;
    EXPECT_TRUE(contains(run.out, "scene: 1 object, 3 meshes, 6 triangles, 0 textures")) << run.out;
    EXPECT_EQ(pngHeader(dir + "/m.png").width, 48u);
    EXPECT_GT(meanInk(dir + "/m.png"), 0.005) << "the model is drawn";
}

TEST_F(RenderScene, FlagsAfterTheSceneOverrideIt) {
    const std::string dir = hatch::test::scratchDir("render_scene_override");
    writeText(dir + "/scene.json", goodScene(R"(, "animation": {"frames": 2, "orbit": 90})"));
    // Before --scene: overridden by the file (its width and height win); after: override it.
    const RunResult run = runHatchRender(
        {"--width", "20", "--scene", dir + "/scene.json", "--height", "40", "--frames", "1",
         "--light", "dir:0,-1,0", "--mesh", "torus", "--out", dir + "/flags/o.png"});
    ASSERT_EQ(run.exitCode, 0) << run.err;
    EXPECT_TRUE(contains(run.out, "scene: 1 object, 1 mesh,")) << run.out;
    EXPECT_TRUE(contains(run.out, ", 1 light\n")) << run.out;
    EXPECT_EQ(entriesOf(dir + "/flags"), std::set<std::string>{"o_0000.png"});
    EXPECT_FALSE(fs::exists(dir + "/out"));
    const PngHeader header = pngHeader(dir + "/flags/o_0000.png");
    EXPECT_EQ(header.width, 64u);
    EXPECT_EQ(header.height, 40u);
}

TEST_F(RenderScene, SceneAnimationAndTamFile) {
    const std::string dir = hatch::test::scratchDir("render_scene_animation");
    writeText(dir + "/scene.json",
              R"({"width": 32, "height": 24, "output": "anim/a.png",
                  "tam": )" +
                  kTinyTam +
                  R"(, "objects": [{"mesh": "knot", "segments": 64, "tube-segments": 8}],
                  "animation": {"frames": 2, "orbit": 90, "light-orbit": 20, "fps": 5}})");
    const RunResult run = runHatchRender({"--scene", dir + "/scene.json"});
    ASSERT_EQ(run.exitCode, 0) << run.err;
    EXPECT_EQ(entriesOf(dir + "/anim"),
              (std::set<std::string>{"a_0000.png", "a_0001.png", "a.gif"}));
    EXPECT_NE(fileBytes(dir + "/anim/a_0000.png"), fileBytes(dir + "/anim/a_0001.png"));
}

// Objects of different tilings (per DrawItem) hide each other by depth, so the order of the
// objects does not change the image.
TEST_F(RenderScene, ObjectsOfDifferentTilingsShareTheDepthBuffer) {
    const std::string dir = hatch::test::scratchDir("render_scene_depth");
    const std::string front =
        R"({"mesh": "sphere", "tiling": 4, "transform": {"translate": [0, 0, 0.5], "scale": 0.7}})";
    const std::string back =
        R"({"mesh": "plane", "tiling": 2, "transform": {"rotate": [90, 0, 0], "scale": 2}})";
    auto scene = [&](const std::string& first, const std::string& second) {
        return R"({"width": 48, "height": 48, "tam": )" + kTinyTam +
               R"(, "camera": {"elevation": 0}, "objects": [)" + first + ", " + second +
               R"(], "lights": [{"type": "directional", "direction": [0.3, -0.5, -1]}]})";
    };
    writeText(dir + "/front_first.json", scene(front, back));
    writeText(dir + "/back_first.json", scene(back, front));
    for (const char* name : {"front_first", "back_first"}) {
        const RunResult run = runHatchRender(
            {"--scene", dir + "/" + name + ".json", "--out", dir + "/" + name + ".png"});
        ASSERT_EQ(run.exitCode, 0) << run.err;
    }
    EXPECT_EQ(fileBytes(dir + "/front_first.png"), fileBytes(dir + "/back_first.png"));
}

// --- skinned models: a clip played over the frames ---

/// bend.gltf (tests/models/make_models.py: a bar whose child joint turns 0..90 degrees about
/// +Z in its 1 s clip "bend") alone in a small scene, facing the camera and lit at a slant
/// (mid tones); `clip` adds keys to the object.
// Not normalised: a model that plays a clip is framed by its box over the whole clip, the
// rest pose by its rest box; these tests compare poses at one framing.
std::string bendScene(const std::string& clip) {
    return R"({"width": 64, "height": 48, "tam": )" + kTinyTam +
           R"(, "camera": {"distance": 3, "elevation": 0},
              "objects": [{"model": ")" +
           modelsDir() + R"(/bend.gltf", "normalize": false)" + clip + R"(}],
              "lights": [{"type": "directional", "direction": [-1, 0.2, -0.4]}]})";
}

// Frames advance the clip by 1 / fps seconds: with 2 fps, frames 0, 1, 2 are at 0, 0.5 and
// 1 s, which wraps to 0. The clip's start (t = 0) is the bind pose: the same image as the
// model without "animation"; --animation-time 0.5 gives frame 1's.
TEST_F(RenderScene, SkinnedModelPlaysItsClipOverTheFrames) {
    const std::string dir = hatch::test::scratchDir("render_scene_skinned");
    writeText(dir + "/clip.json", bendScene(R"(, "animation": "bend")"));
    writeText(dir + "/rest.json", bendScene(""));
    writeText(dir + "/index.json", bendScene(R"(, "animation": 0, "animation-time": 0.2)"));

    RunResult run = runHatchRender({"--scene", dir + "/clip.json", "--frames", "3", "--fps", "2",
                                    "--out", dir + "/clip/f.png", "--validation"});
    ASSERT_EQ(run.exitCode, 0) << run.err;
    EXPECT_EQ(run.err, "");
    EXPECT_EQ(entriesOf(dir + "/clip"),
              (std::set<std::string>{"f_0000.png", "f_0001.png", "f_0002.png", "f.gif"}));
    run = runHatchRender({"--scene", dir + "/rest.json", "--out", dir + "/rest.png"});
    ASSERT_EQ(run.exitCode, 0) << run.err;
    run = runHatchRender(
        {"--scene", dir + "/index.json", "--animation-time", "0.5", "--out", dir + "/half.png"});
    ASSERT_EQ(run.exitCode, 0) << run.err;

    const auto start = fileBytes(dir + "/clip/f_0000.png");
    const auto half = fileBytes(dir + "/clip/f_0001.png");
    EXPECT_GT(meanInk(dir + "/clip/f_0001.png"), 0.005) << "the model is drawn";
    EXPECT_NE(start, half) << "the child joint has turned by 45 degrees";
    EXPECT_EQ(fileBytes(dir + "/clip/f_0002.png"), start) << "1 s wraps to the start";
    EXPECT_EQ(fileBytes(dir + "/rest.png"), start) << "the clip starts in the bind pose";
    EXPECT_EQ(fileBytes(dir + "/half.png"), half) << "--animation-time replaces the scene's";
}

// The single-model path: --model with --animation (by name) and --animation-time.
TEST_F(RenderScene, ModelFlagPlaysAClip) {
    const std::string dir = hatch::test::scratchDir("render_scene_model_clip");
    auto render = [&](const std::vector<std::string>& clip, const std::string& out) {
        std::vector<std::string> args = {
            "--model",      modelsDir() + "/bend.gltf", "--width", "48", "--height", "48", "--out",
            dir + "/" + out};
        args.insert(args.end(), clip.begin(), clip.end());
        args.insert(args.end(), kTinySpecFlags.begin(), kTinySpecFlags.end());
        const RunResult run = runHatchRender(args);
        EXPECT_EQ(run.exitCode, 0) << run.err;
        return fileBytes(dir + "/" + out);
    };
    const auto rest = render({}, "rest.png");
    const auto turned = render({"--animation", "bend", "--animation-time", "0.75"}, "turned.png");
    const auto start = render({"--animation", "0"}, "start.png");
    const auto wrapped = render({"--animation", "0", "--animation-time", "1"}, "wrapped.png");
    EXPECT_FALSE(rest.empty());
    EXPECT_NE(turned, start);
    EXPECT_EQ(wrapped, start) << "1 s wraps to the clip's start";
    // --model normalises: the clip's frames are framed by the box over the whole clip (the
    // bent strip reaches up), the rest pose by its rest box.
    EXPECT_NE(start, rest);
}

// --- bad input: exit 2, one error line naming the place in the file, nothing written ---

struct BadScene {
    std::string name;
    std::string json;                    ///< the scene file; "@" stands for the scratch folder
    std::string messagePart;             ///< expected in the error line ("@" as in `json`)
    std::vector<std::string> flags = {}; ///< after --scene
};

void PrintTo(const BadScene& c, std::ostream* os) {
    *os << c.name;
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
    for (size_t at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size()))
        text.replace(at, from.size(), to);
    return text;
}

void expectBadScene(const BadScene& c) {
    SCOPED_TRACE(c.name);
    const std::string dir = hatch::test::scratchDir("render_scene_bad_" + c.name);
    fs::create_directory(dir + "/out");
    writeText(dir + "/garbage.obj", std::string(200, '\x01'));
    writeText(dir + "/scene.json", replaced(c.json, "@", dir));
    const std::set<std::string> before = entriesOf(dir);

    std::vector<std::string> args = {"--out", dir + "/out/r.png", "--scene", dir + "/scene.json"};
    for (const std::string& flag : c.flags)
        args.push_back(replaced(flag, "@", dir));
    const RunResult run = runHatchRender(args);

    hatch::test::expectBadInput(run, "hatch-render", replaced(c.messagePart, "@", dir));
    EXPECT_EQ(entriesOf(dir), before);
    EXPECT_TRUE(entriesOf(dir + "/out").empty());
}

class RenderSceneBadInput : public testing::TestWithParam<BadScene> {};

TEST_P(RenderSceneBadInput, ExitsTwoNamingThePlaceInTheFile) {
    ASSERT_TRUE(fs::exists(hatch::test::hatchRenderBinary()));
    expectBadScene(GetParam());
}

const std::string kSphere = R"("objects": [{"mesh": "sphere"}])";

INSTANTIATE_TEST_SUITE_P(
    RenderScene, RenderSceneBadInput,
    testing::Values(
        BadScene{"not_json", "{\"width\": 64,", "not valid JSON: parse error at line 1"},
        BadScene{"not_an_object", "[1, 2]", "the scene: expected an object, got an array"},
        BadScene{"unknown_key", R"({"widht": 64})", "widht: unknown key (expected one of"},
        BadScene{"wrong_type", R"({"width": "64"})", "width: expected an integer, got a string"},
        BadScene{"out_of_range", R"({"width": 0})", "width: expected an integer in 1..8192"},
        BadScene{"negative_clip_speed", R"({"animation": {"clip-speed": -1}})",
                 "animation.clip-speed: expected a number in [0, 1e+06]"},
        BadScene{"clip_playing_not_bool", R"({"animation": {"clip-playing": 1}})",
                 "animation.clip-playing: expected true or false"},
        BadScene{"msaa_three", R"({"msaa": 3})", "expected 1, 2, 4 or 8 samples a pixel"},
        BadScene{"no_objects", R"({"objects": []})",
                 "objects: expected an array of 1..64 objects, got 0"},
        BadScene{"negative_scale",
                 R"({"objects": [{"mesh": "sphere"},
                                 {"mesh": "plane", "transform": {"scale": -1}}]})",
                 "objects[1].transform.scale: expected a number in (0, 1e+06]"},
        BadScene{"scale_of_two",
                 R"({"objects": [{"mesh": "plane", "transform": {"scale": [1, 2]}}]})",
                 "objects[0].transform.scale: expected an array of 3 numbers"},
        BadScene{"unknown_transform_key",
                 R"({"objects": [{"mesh": "plane", "transform": {"rotation": [0, 1, 0]}}]})",
                 "objects[0].transform.rotation: unknown key"},
        BadScene{"mesh_and_model", R"({"objects": [{"mesh": "plane", "model": "a.obj"}]})",
                 "objects[0]: expected exactly one of 'mesh' and 'model'"},
        BadScene{"bad_mesh", R"({"objects": [{"mesh": "cube"}]})",
                 "objects[0].mesh: expected one of sphere|torus|plane|knot"},
        BadScene{"segments_range", R"({"objects": [{"mesh": "knot", "segments": 5000}]})",
                 "objects[0].segments: expected an integer in 3..2048"},
        BadScene{"tube_segments_on_sphere",
                 R"({"objects": [{"mesh": "sphere", "tube-segments": 8}]})",
                 "objects[0].tube-segments: only for a knot or a torus"},
        BadScene{"color_range", R"({"objects": [{"mesh": "sphere", "color": [1, 2, 0]}]})",
                 "objects[0].color: expected an array of 3 (or 4) numbers, each in [0, 1]"},
        BadScene{"bad_texture_mode", R"({"objects": [{"mesh": "sphere", "texture": "on"}]})",
                 "objects[0].texture: expected one of auto|off"},
        BadScene{"missing_model", R"({"objects": [{"mesh": "sphere"}, {"model": "none.obj"}]})",
                 "objects[1]: @/none.obj: no such file"},
        BadScene{"garbage_model", R"({"objects": [{"name": "junk", "model": "garbage.obj"}]})",
                 "objects[0] (junk): @/garbage.obj: cannot read the model"},
        BadScene{"missing_texture_file",
                 R"({"objects": [{"mesh": "sphere", "texture-file": "nothere.png"}]})",
                 "objects[0]: texture '@/nothere.png': no such file"},
        BadScene{"model_texture_missing",
                 R"({"objects": [{"model": ")" + modelsDir() +
                     R"(/missing_texture.obj", "strict-textures": true}]})",
                 "nothere.png': no such file"},
        BadScene{"model_up_axis",
                 R"({"objects": [{"model": ")" + modelsDir() + R"(/quad.obj", "up": "w"}]})",
                 "objects[0].up: expected x, y, z, -x, -y or -z"},
        BadScene{"mesh_up_axis", R"({"objects": [{"mesh": "sphere", "up": "z"}]})",
                 "objects[0].up: only for a model"},
        BadScene{"light_type", R"({"lights": [{"type": "sun", "direction": [0, -1, 0]}]})",
                 "lights[0].type: expected one of directional|point|spot"},
        BadScene{"light_key_of_other_type",
                 R"({"lights": [{"type": "directional", "direction": [0, -1, 0],
                                 "position": [0, 1, 0]}]})",
                 "lights[0].position: unknown key"},
        BadScene{"point_without_position", R"({"lights": [{"type": "point"}]})",
                 "lights[0]: a point light needs \"position\""},
        BadScene{
            "range_below_start",
            R"({"lights": [{"type": "point", "position": [0, 1, 0], "start": 5, "range": 2}]})",
            "lights[0].range: must be greater than start"},
        BadScene{"zero_direction",
                 R"({"lights": [{"type": "directional", "direction": [0, 0, 0]}]})",
                 "lights[0].direction: must not be zero"},
        BadScene{"spot_cones",
                 R"({"lights": [{"type": "spot", "position": [0, 1, 0], "direction": [0, -1, 0],
                                 "inner": 40, "outer": 30}]})",
                 "lights[0].outer: expected 0 <= inner < outer <= 90 degrees"},
        BadScene{"nine_lights",
                 R"({"lights": [{"type": "directional", "direction": [0, -1, 0]},
                    {"type": "directional", "direction": [0, -1, 0]},
                    {"type": "directional", "direction": [0, -1, 0]},
                    {"type": "directional", "direction": [0, -1, 0]},
                    {"type": "directional", "direction": [0, -1, 0]},
                    {"type": "directional", "direction": [0, -1, 0]},
                    {"type": "directional", "direction": [0, -1, 0]},
                    {"type": "directional", "direction": [0, -1, 0]},
                    {"type": "directional", "direction": [0, -1, 0]}]})",
                 "lights: expected an array of 1..8 lights, got 9"},
        BadScene{"camera_elevation", R"({"camera": {"elevation": 90}})",
                 "camera.elevation: expected a number in [-89, 89]"},
        BadScene{"camera_distance_huge", R"({"camera": {"distance": 1e39}})",
                 "camera.distance: expected a number in (0.1, 45]"},
        BadScene{"camera_unknown", R"({"camera": {"zoom": 2}})", "camera.zoom: unknown key"},
        BadScene{"shading_choice", R"({"shading": {"lookup": "diffuse+"}})",
                 "shading.lookup: expected one of diffuse|specular|both"},
        BadScene{"shading_switch_type", R"({"shading": {"phong": "yes"}})",
                 "shading.phong: expected true or false, got a string"},
        BadScene{"shading_object_color", R"({"shading": {"object-color": [1, 0, 0]}})",
                 "shading.object-color: unknown key"},
        BadScene{"outline_width", R"({"shading": {"outline-width": -2}})",
                 "shading.outline-width: expected a number >= 0"},
        BadScene{"surface_choice", R"({"shading": {"surface": "shiny"}})",
                 "shading.surface: expected one of off|as-is|hatched"},
        BadScene{"zoom_one_value", R"({"animation": {"zoom": [3]}})",
                 "animation.zoom: expected an array of 2 numbers"},
        BadScene{"frames_zero", R"({"animation": {"frames": 0}})",
                 "animation.frames: expected an integer in 1..1000"},
        BadScene{"tam_unknown_field", R"({"tam": {"tone-count": 4, "bogus": 1}})",
                 "tam.bogus: unknown key"},
        BadScene{"tam_bad_field", R"({"tam": {"tone-count": 0}})", "tam: tone count 0"},
        BadScene{"tam_field_type", R"({"tam": {"style": 3}})",
                 "tam.style: expected a string, got a number"},
        BadScene{"tam_spec_invalid", R"({"tam": {"finest-size": 100}})", "power of two"},
        BadScene{"tam_missing_file", R"({"tam": "none.ktx2"})", "none.ktx2"},
        BadScene{"output_not_png", R"({"output": "x.jpg"})", "expected a file name ending in .png"},
        BadScene{
            "flag_after_scene", "{" + kSphere + "}", "--surface 'shiny'", {"--surface", "shiny"}},
        BadScene{"model_flag_missing",
                 "{" + kSphere + "}",
                 "--model: @/none.obj: no such file",
                 {"--model", "@/none.obj"}},
        BadScene{"camera_fov_flag", "{" + kSphere + "}", "--camera-fov '5'", {"--camera-fov", "5"}},
        BadScene{"spot_flag_cones",
                 "{" + kSphere + "}",
                 "INNER,OUTER",
                 {"--light", "spot:0,2,0:0,-1,0:30,20"}},
        BadScene{"outline_color_flag",
                 "{" + kSphere + "}",
                 "--outline-color '1,1'",
                 {"--outline-color", "1,1"}},
        BadScene{"animation_on_mesh", R"({"objects": [{"mesh": "sphere", "animation": 0}]})",
                 "objects[0].animation: only for a model"},
        BadScene{"animation_time_on_mesh",
                 R"({"objects": [{"mesh": "torus", "animation-time": 1}]})",
                 "objects[0].animation-time: only for a model"},
        BadScene{"animation_time_without_clip",
                 R"({"objects": [{"model": ")" + modelsDir() +
                     R"(/bend.gltf", "animation-time": 1}]})",
                 "objects[0].animation-time: only with \"animation\""},
        BadScene{"animation_unknown_name",
                 R"({"objects": [{"mesh": "plane"}, {"model": ")" + modelsDir() +
                     R"(/bend.gltf", "animation": "wave"}]})",
                 "objects[1].animation: " + modelsDir() +
                     "/bend.gltf has no animation named 'wave'; it has 'bend'"},
        BadScene{"animation_index_out_of_range",
                 R"({"objects": [{"model": ")" + modelsDir() + R"(/bend.gltf", "animation": 1}]})",
                 "objects[0].animation: " + modelsDir() +
                     "/bend.gltf has no animation 1; it has 1 (0..0): 'bend'"},
        BadScene{"animation_negative_index",
                 R"({"objects": [{"model": ")" + modelsDir() + R"(/bend.gltf", "animation": -1}]})",
                 "objects[0].animation: expected a clip index (an integer >= 0) or a clip name"},
        BadScene{"animation_wrong_type",
                 R"({"objects": [{"model": ")" + modelsDir() +
                     R"(/bend.gltf", "animation": [0]}]})",
                 "objects[0].animation: expected a clip index (an integer >= 0) or a clip name"},
        BadScene{"animation_time_negative",
                 R"({"objects": [{"model": ")" + modelsDir() +
                     R"(/bend.gltf", "animation": 0, "animation-time": -0.5}]})",
                 "objects[0].animation-time: expected a number >= 0"},
        BadScene{"animation_time_not_finite",
                 R"({"objects": [{"model": ")" + modelsDir() +
                     R"(/bend.gltf", "animation": 0, "animation-time": 1e39}]})",
                 "objects[0].animation-time: expected a number >= 0"},
        BadScene{"animation_of_model_without_clips",
                 R"({"objects": [{"model": ")" + modelsDir() + R"(/quad.gltf", "animation": 0}]})",
                 "objects[0].animation: " + modelsDir() + "/quad.gltf has no animations"},
        BadScene{"animation_flag_unknown_name",
                 R"({"objects": [{"model": ")" + modelsDir() + R"(/bend.gltf"}]})",
                 "--animation 'wave': objects[0]: " + modelsDir() +
                     "/bend.gltf has no animation named 'wave'",
                 {"--animation", "wave"}},
        BadScene{"animation_flag_without_model",
                 "{" + kSphere + "}",
                 "--animation '0': only for a model",
                 {"--animation", "0"}},
        BadScene{"animation_time_flag_not_finite",
                 "{" + kSphere + "}",
                 "--animation-time 'nan': expected a number >= 0",
                 {"--animation-time", "nan"}},
        BadScene{"animation_time_flag_without_clip",
                 "{" + kSphere + "}",
                 "--animation-time: no model plays an animation",
                 {"--animation-time", "1"}},
        BadScene{"missing_scene_file",
                 "{}",
                 "--scene '@/none.json': no such file",
                 {"--scene", "@/none.json"}}),
    [](const testing::TestParamInfo<BadScene>& param) { return param.param.name; });

} // namespace
