// hatch-render end to end: runs the built binary and checks its exit codes, stdout/stderr and
// the files it writes. A render writes a PNG (and, with --frames, numbered PNGs and a GIF);
// bad input fails with exit code 2, one error line and no output files.
#include "hatch/bake/atomic_file.hpp"
#include "hatch/bake/baker.hpp"
#include "hatch/bake/ktx2.hpp"
#include "hatch/bake/stroke_profile.hpp"

#include "process_runner.hpp"
#include "test_paths.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <numeric>
#include <set>
#include <string>
#include <vector>

using namespace hatch::bake;
namespace fs = std::filesystem;

namespace {

using hatch::test::contains;
using hatch::test::entriesOf;
using hatch::test::fileBytes;
using hatch::test::lines;
using hatch::test::runHatchRender;
using hatch::test::RunResult;
using hatch::test::writeText;

uint32_t bigEndian32(const std::vector<uint8_t>& bytes, size_t at) {
    return uint32_t(bytes[at]) << 24 | uint32_t(bytes[at + 1]) << 16 |
           uint32_t(bytes[at + 2]) << 8 | uint32_t(bytes[at + 3]);
}

uint32_t littleEndian16(const std::vector<uint8_t>& bytes, size_t at) {
    return uint32_t(bytes[at]) | uint32_t(bytes[at + 1]) << 8;
}

constexpr uint32_t kWidth = 160;
constexpr uint32_t kHeight = 120;

/// A PNG of kWidth x kHeight RGB (its signature and IHDR chunk), of a plausible size.
void expectRgbPng(const std::string& path) {
    const std::vector<uint8_t> png = fileBytes(path);
    ASSERT_GT(png.size(), 1000u) << path; // a hatched mesh, not an empty page
    const std::vector<uint8_t> signature = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
    EXPECT_TRUE(std::equal(signature.begin(), signature.end(), png.begin())) << path;
    EXPECT_EQ(std::string(png.begin() + 12, png.begin() + 16), "IHDR") << path;
    EXPECT_EQ(bigEndian32(png, 16), kWidth) << path;
    EXPECT_EQ(bigEndian32(png, 20), kHeight) << path;
    EXPECT_EQ(png[24], 8) << path; // bit depth
    EXPECT_EQ(png[25], 2) << path; // colour type RGB
}

/// The image decoded as ink (the library's stroke-image reader: dark = ink) has some ink
/// and mostly white paper around the mesh.
void expectInkOnPaper(const std::string& path) {
    auto image = loadStrokeProfile(path);
    ASSERT_TRUE(image.ok()) << image.error().message;
    EXPECT_EQ(image->width, kWidth);
    EXPECT_EQ(image->height, kHeight);
    const double ink = std::accumulate(image->darkness.begin(), image->darkness.end(), 0.0) /
                       255.0 / double(image->darkness.size());
    EXPECT_GT(ink, 0.01) << path;
    EXPECT_LT(ink, 0.6) << path;
}

/// A tiny TAM bake, as flags: quick on lavapipe.
const std::vector<std::string> kTinySpecFlags = {"--tone-count",      "4",  "--candidates",  "16",
                                                 "--candidates-dark", "16", "--finest-size", "64",
                                                 "--level-count",     "2"};

std::vector<std::string> smallRender(std::vector<std::string> args) {
    std::vector<std::string> all = {"--width", std::to_string(kWidth), "--height",
                                    std::to_string(kHeight)};
    all.insert(all.end(), args.begin(), args.end());
    return all;
}

std::vector<std::string> withTinySpec(std::vector<std::string> args) {
    args.insert(args.end(), kTinySpecFlags.begin(), kTinySpecFlags.end());
    return smallRender(args);
}

class RenderCli : public testing::Test {
protected:
    void SetUp() override {
        ASSERT_TRUE(fs::exists(hatch::test::hatchRenderBinary()))
            << hatch::test::hatchRenderBinary()
            << " does not exist: build the hatch-render target first";
    }
};

TEST_F(RenderCli, HelpListsEveryFlag) {
    const RunResult run = runHatchRender({"--help"});
    EXPECT_EQ(run.exitCode, 0);
    EXPECT_EQ(run.err, "");
    for (const char* flag : {"--scene FILE.json",
                             "--mesh sphere|torus|plane|knot",
                             "--model FILE",
                             "--camera-fov DEG",
                             "--light spot:X,Y,Z:DX,DY,DZ:INNER,OUTER",
                             "--surface off|as-is|hatched",
                             "--mapping auto|uv|triplanar",
                             "--outline-width PX",
                             "--outline-color R,G,B",
                             "--tam FILE.ktx2",
                             "--width N",
                             "--height N",
                             "--camera-distance D",
                             "--camera-azimuth DEG",
                             "--camera-elevation DEG",
                             "--light dir:X,Y,Z",
                             "--light point:X,Y,Z",
                             "--ambient F",
                             "--ambient-color R,G,B",
                             "--diffuse F",
                             "--specular F",
                             "--spec-index F",
                             "--lookup diffuse|specular|both",
                             "--combine max|sum",
                             "--tone vertex|fragment|filtered",
                             "--object-color R,G,B",
                             "--object-color-in-lookup",
                             "--show-object-color",
                             "--show-light-colors",
                             "--phong",
                             "--ink R,G,B",
                             "--paper R,G,B",
                             "--tiling F",
                             "--lod-bias F",
                             "--box-cell PX",
                             "--box-switch crossfade|hard",
                             "--device",
                             "--validation",
                             "--out FILE.png",
                             "--frames N",
                             "--orbit DEG",
                             "--zoom A,B",
                             "--light-orbit DEG",
                             "--fps N",
                             "--animation CLIP",
                             "--animation-time S",
                             "--style",
                             "--tone-count N",
                             "--seed N",
                             "--candidates N",
                             "--help"})
        EXPECT_TRUE(contains(run.out, flag)) << flag;
}

TEST_F(RenderCli, SmallRenderWritesOnePng) {
    const std::string dir = hatch::test::scratchDir("render_cli_small");
    const std::string png = dir + "/out/r.png"; // out/ does not exist yet
    const RunResult run = runHatchRender(withTinySpec({"--validation", "--out", png}));
    ASSERT_EQ(run.exitCode, 0) << run.err;
    EXPECT_EQ(run.err, ""); // no validation message, no progress noise
    EXPECT_TRUE(contains(run.out, "\nframe time: ")) << run.out;
    EXPECT_TRUE(contains(run.out, "wrote " + png + "\n")) << run.out;
    EXPECT_EQ(entriesOf(dir + "/out"), std::set<std::string>{"r.png"});
    expectRgbPng(png);
    expectInkOnPaper(png);
}

// --msaa takes 1, 2, 4 or 8, as the device allows: lavapipe's framebuffers allow 1 and 4, so
// 2 and 8 are a runtime error (exit 1) that names what it allows, and nothing is written.
TEST_F(RenderCli, MsaaTheDeviceDoesNotAllowIsAnErrorThatSaysWhatItAllows) {
    const std::string dir = hatch::test::scratchDir("render_cli_msaa");
    for (const char* samples : {"2", "8"}) {
        const std::string png = dir + "/r" + samples + ".png";
        const RunResult run = runHatchRender(withTinySpec(
            {"--validation", "--device", "lavapipe", "--msaa", samples, "--out", png}));
        EXPECT_EQ(run.exitCode, 1) << run.err;
        EXPECT_TRUE(contains(run.err, std::string("RendererDesc::samples ") + samples +
                                          " is not a sample count the device supports for "
                                          "colour and depth (1, 4)"))
            << run.err;
        EXPECT_EQ(entriesOf(dir), std::set<std::string>{});
    }
}

// The on-the-fly bake is cached by its spec: the second run reads it back instead of baking,
// and draws the same picture; a damaged cache file is baked over.
std::vector<uint8_t> readFile(const std::string& path) {
    auto bytes = hatch::bake::readFile(path);
    EXPECT_TRUE(bytes.ok()) << path;
    return bytes.valueOr({});
}

TEST_F(RenderCli, OnTheFlyBakeIsCachedBySpec) {
    const std::string dir = hatch::test::scratchDir("render_cli_cache");
    const std::string cache = dir + "/cache";
    ::setenv("HATCH_CACHE_DIR", cache.c_str(), 1);
    const RunResult first = runHatchRender(withTinySpec({"--out", dir + "/a.png"}));
    const RunResult second = runHatchRender(withTinySpec({"--out", dir + "/b.png"}));
    ::setenv("HATCH_CACHE_DIR", "off", 1);
    ASSERT_EQ(first.exitCode, 0) << first.err;
    ASSERT_EQ(second.exitCode, 0) << second.err;
    EXPECT_TRUE(contains(first.out, "tam: baked in")) << first.out;
    EXPECT_TRUE(contains(second.out, "tam: cached bake " + cache + "/tam-")) << second.out;
    EXPECT_EQ(readFile(dir + "/a.png"), readFile(dir + "/b.png"));
    // A damaged file under the spec's name is not trusted: the third run bakes again.
    for (const auto& entry : std::filesystem::directory_iterator(cache))
        std::ofstream(entry.path(), std::ios::binary | std::ios::trunc) << "not a KTX2 file";
    ::setenv("HATCH_CACHE_DIR", cache.c_str(), 1);
    const RunResult third = runHatchRender(withTinySpec({"--out", dir + "/c.png"}));
    ::setenv("HATCH_CACHE_DIR", "off", 1);
    ASSERT_EQ(third.exitCode, 0) << third.err;
    EXPECT_TRUE(contains(third.out, "tam: baked in")) << third.out;
    EXPECT_EQ(readFile(dir + "/a.png"), readFile(dir + "/c.png"));
}

TEST_F(RenderCli, FramesWriteNumberedPngsAndAGif) {
    const std::string dir = hatch::test::scratchDir("render_cli_frames");
    const RunResult run = runHatchRender(withTinySpec(
        {"--frames", "3", "--orbit", "120", "--light-orbit", "30", "--out", dir + "/a.png"}));
    ASSERT_EQ(run.exitCode, 0) << run.err;
    const std::set<std::string> expected = {"a_0000.png", "a_0001.png", "a_0002.png", "a.gif"};
    EXPECT_EQ(entriesOf(dir), expected);
    for (const std::string& name : expected)
        EXPECT_TRUE(contains(run.out, "wrote " + dir + "/" + name + "\n")) << name;
    for (const char* name : {"/a_0000.png", "/a_0001.png", "/a_0002.png"})
        expectRgbPng(dir + name);
    // The camera orbits: every frame differs.
    EXPECT_NE(fileBytes(dir + "/a_0000.png"), fileBytes(dir + "/a_0001.png"));
    EXPECT_NE(fileBytes(dir + "/a_0001.png"), fileBytes(dir + "/a_0002.png"));

    const std::vector<uint8_t> gif = fileBytes(dir + "/a.gif");
    ASSERT_GT(gif.size(), 13u);
    EXPECT_EQ(std::string(gif.begin(), gif.begin() + 6), "GIF89a");
    EXPECT_EQ(littleEndian16(gif, 6), kWidth);
    EXPECT_EQ(littleEndian16(gif, 8), kHeight);
    const std::string netscape = "NETSCAPE2.0"; // the looping extension of an animation
    EXPECT_NE(std::search(gif.begin(), gif.end(), netscape.begin(), netscape.end()), gif.end());
    expectInkOnPaper(dir + "/a.gif");
}

TEST_F(RenderCli, RendersATamFile) {
    const std::string dir = hatch::test::scratchDir("render_cli_tam_file");
    TamSpec spec;
    spec.finestSize = 32;
    spec.levelCount = 2;
    spec.toneCount = 3;
    spec.candidates = spec.candidatesDark = 16;
    auto tam = bakeCpu(spec, builtinPenProfile());
    ASSERT_TRUE(tam.ok()) << tam.error().message;
    ASSERT_TRUE(writeKtx2(*tam, dir + "/tam.ktx2").ok());

    // One explicit frame: numbered, and no GIF.
    const RunResult run =
        runHatchRender(smallRender({"--tam", dir + "/tam.ktx2", "--mesh", "sphere", "--frames", "1",
                                    "--tone", "filtered", "--out", dir + "/out/s.png"}));
    ASSERT_EQ(run.exitCode, 0) << run.err;
    EXPECT_TRUE(contains(run.out, "tam: " + dir + "/tam.ktx2 (3 tones, 32 px, 2 levels)"))
        << run.out;
    EXPECT_EQ(entriesOf(dir + "/out"), std::set<std::string>{"s_0000.png"});
    expectRgbPng(dir + "/out/s_0000.png");
}

// --- bad input: exit 2, one error line, nothing written ---

struct BadInputCase {
    std::string name;
    std::vector<std::string> args; ///< "@" at the start of an argument = the scratch folder
    std::string messagePart;       ///< expected somewhere in the error line
};

void PrintTo(const BadInputCase& c, std::ostream* os) {
    *os << c.name;
}

class RenderCliBadInput : public testing::TestWithParam<BadInputCase> {
protected:
    void SetUp() override {
        ASSERT_TRUE(fs::exists(hatch::test::hatchRenderBinary()))
            << hatch::test::hatchRenderBinary()
            << " does not exist: build the hatch-render target first";
    }
};

/// Runs `c` in a fresh scratch folder and expects exit code 2, one error line that starts
/// with the program's prefix and names the problem, nothing on stdout and no new files.
void expectBadInput(const BadInputCase& c) {
    SCOPED_TRACE(c.name);
    const std::string dir = hatch::test::scratchDir("render_cli_bad_" + c.name);
    fs::create_directory(dir + "/out");
    writeText(dir + "/file", "a regular file\n");
    writeText(dir + "/bad.ktx2", "this is text, not a KTX2 file\n");
    fs::create_directory(dir + "/out.png"); // a directory where a file would go
    const std::set<std::string> before = entriesOf(dir);

    // The tiny spec keeps a run that wrongly gets as far as baking short; a --tam run takes
    // no spec flags.
    const bool usesTam = std::find(c.args.begin(), c.args.end(), "--tam") != c.args.end();
    std::vector<std::string> args = usesTam ? smallRender({"--out", dir + "/out/r.png"})
                                            : withTinySpec({"--out", dir + "/out/r.png"});
    for (const std::string& arg : c.args)
        args.push_back(arg.starts_with("@") ? dir + arg.substr(1) : arg);
    const RunResult run = runHatchRender(args);

    hatch::test::expectBadInput(run, "hatch-render", c.messagePart);
    EXPECT_EQ(entriesOf(dir), before);
    EXPECT_TRUE(entriesOf(dir + "/out").empty());
}

TEST_P(RenderCliBadInput, ExitsTwoWithOneErrorLineAndNoFiles) {
    expectBadInput(GetParam());
}

// Range checks, in one test: each run costs a process start, not a test binary start too.
TEST_F(RenderCli, OutOfRangeValuesAreBadInput) {
    for (const BadInputCase& c : std::vector<BadInputCase>{
             {"width_zero", {"--width", "0"}, "--width '0': expected an integer in 1..8192"},
             {"negative_diffuse", {"--diffuse", "-1"}, "--diffuse '-1'"},
             {"elevation_90", {"--camera-elevation", "90"}, "--camera-elevation '90'"},
             {"frames_zero", {"--frames", "0"}, "--frames '0'"},
             {"zoom_one_value", {"--zoom", "3"}, "--zoom '3'"},
             {"zero_light_direction", {"--light", "dir:0,0,0"}, "zero"},
             {"bad_point_range", {"--light", "point:0,2,0:1:5,2"}, "RANGE"},
             {"tone_count_0", {"--tone-count", "0"}, "tone count 0"},
         })
        expectBadInput(c);
}

std::vector<std::string> nineLights() {
    std::vector<std::string> args;
    for (int i = 0; i < 9; ++i)
        args.insert(args.end(), {"--light", "dir:0,-1,0"});
    return args;
}

INSTANTIATE_TEST_SUITE_P(
    RenderCli, RenderCliBadInput,
    testing::Values(BadInputCase{"unknown_flag", {"--bogus", "1"}, "unknown flag '--bogus'"},
                    BadInputCase{"missing_value", {"--tiling"}, "missing value for --tiling"},
                    BadInputCase{"not_a_number", {"--tiling", "lots"}, "--tiling 'lots'"},
                    BadInputCase{"trailing_garbage", {"--width", "160px"}, "--width '160px'"},
                    BadInputCase{"not_finite", {"--lod-bias", "nan"}, "--lod-bias 'nan'"},
                    BadInputCase{"bad_choice", {"--tone", "smooth"}, "vertex|fragment|filtered"},
                    BadInputCase{"bad_colour", {"--ink", "1,0"}, "--ink '1,0'"},
                    BadInputCase{"specular_trap",
                                 {"--lookup", "specular", "--specular", "0"},
                                 "would draw every pixel at the darkest tone"},
                    BadInputCase{"bad_msaa", {"--msaa", "3"}, "expected 1, 2, 4 or 8"},
                    BadInputCase{"bad_box_cell", {"--box-cell", "24"}, "power of two"},
                    BadInputCase{"nine_lights", nineLights(), "at most 8 lights"},
                    BadInputCase{"bad_light_type", {"--light", "sun:0,1,0"}, "--light 'sun:0,1,0'"},
                    BadInputCase{"bad_spec_value", {"--tone-count", "many"}, "tone-count"},
                    BadInputCase{"bad_spec", {"--finest-size", "100"}, "power of two"},
                    BadInputCase{"missing_tam", {"--tam", "@/none.ktx2"}, "none.ktx2"},
                    BadInputCase{"malformed_tam", {"--tam", "@/bad.ktx2"}, "bad.ktx2"},
                    BadInputCase{"tam_with_spec_flags",
                                 {"--tam", "@/bad.ktx2", "--seed", "3"},
                                 "cannot be combined with --tam"},
                    BadInputCase{"out_not_png", {"--out", "@/out/r.jpg"}, ".png"},
                    BadInputCase{
                        "out_parent_is_file", {"--out", "@/file/r.png"}, "not a directory"},
                    BadInputCase{"out_is_directory", {"--out", "@/out.png"}, "out.png"},
                    BadInputCase{"stray_argument", {"extra"}, "unexpected argument 'extra'"}),
    [](const testing::TestParamInfo<BadInputCase>& param) { return param.param.name; });

} // namespace

namespace {

// --mapping field: the stroke mapping is computed once and cached in a folder next to the
// model; the second run reads it and draws the same picture; a damaged cache is recomputed
// with a warning, not trusted.
TEST_F(RenderCli, FieldMappingIsCachedNextToTheModel) {
    const std::string dir = hatch::test::scratchDir("render_cli_field");
    const std::string model = dir + "/box.obj";
    writeText(model, "v -1 -1 -1\nv 1 -1 -1\nv 1 1 -1\nv -1 1 -1\n"
                     "v -1 -1 1\nv 1 -1 1\nv 1 1 1\nv -1 1 1\n"
                     "f 1 4 3\nf 1 3 2\nf 5 6 7\nf 5 7 8\nf 1 2 6\nf 1 6 5\n"
                     "f 4 8 7\nf 4 7 3\nf 1 5 8\nf 1 8 4\nf 2 3 7\nf 2 7 6\n");
    auto render = [&](const std::string& out) {
        return runHatchRender(
            withTinySpec({"--model", model, "--mapping", "field", "--out", dir + "/" + out}));
    };
    const RunResult first = render("a.png");
    ASSERT_EQ(first.exitCode, 0) << first.err;
    EXPECT_TRUE(contains(first.out, "field mapping of --model mesh 0: 12 triangles")) << first.out;
    const std::string folder = model + ".hatch-field";
    ASSERT_TRUE(fs::is_directory(folder)) << folder;
    const std::set<std::string> cached = entriesOf(folder);
    ASSERT_EQ(cached.size(), 1u) << "one cache file for the model's one mesh";
    const RunResult second = render("b.png");
    ASSERT_EQ(second.exitCode, 0) << second.err;
    EXPECT_TRUE(contains(second.out, "field mapping of --model mesh 0: read " + folder))
        << second.out;
    EXPECT_EQ(readFile(dir + "/a.png"), readFile(dir + "/b.png"));
    std::ofstream(folder + "/" + *cached.begin(), std::ios::binary | std::ios::trunc) << "damaged";
    const RunResult third = render("c.png");
    ASSERT_EQ(third.exitCode, 0) << third.err;
    EXPECT_TRUE(contains(third.err, "recomputing")) << third.err;
    EXPECT_TRUE(contains(third.out, "computed in")) << third.out;
    EXPECT_EQ(readFile(dir + "/a.png"), readFile(dir + "/c.png"));
}

} // namespace
