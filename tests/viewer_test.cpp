// hatch-viewer end to end: the viewer runs under xvfb-run on lavapipe with the validation
// layers (any warning or error fails the run), renders a few frames at 320×240 with a small
// TAM baked on the fly, and writes the last frame as it was presented. The pictures are checked
// with image statistics: hatching shows grey ink and paper, the UI is drawn over it, and a
// control that changes the shading (no hatching, another tone mode, a scene file's per-object
// material) changes the picture.
#include "process_runner.hpp"
#include "test_paths.hpp"
#include "viewer_images.hpp"

#include <gtest/gtest.h>

#include <sys/stat.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

namespace {

using hatch::test::changedFraction;
using hatch::test::contrastOf;
using hatch::test::readRgb;
using hatch::test::Rgb8;
using hatch::test::RunResult;

constexpr uint32_t kWidth = 320;
constexpr uint32_t kHeight = 240;
constexpr const char* kXvfbRun = "/usr/bin/xvfb-run";

std::string viewerBinary() {
#ifdef HATCH_VIEWER_EXE
    return HATCH_VIEWER_EXE;
#else
    return {};
#endif
}

/// The viewer run directly (for checks that stop before any window is opened).
RunResult runViewer(const std::vector<std::string>& args) {
    return hatch::test::runProgram(viewerBinary(), args);
}

/// A private, 0700 XDG_RUNTIME_DIR, and the test's bake cache (the small TAM is baked once).
void prepareEnvironment(const std::string& scratch) {
    const std::string runtime = scratch + "/xdg";
    std::filesystem::create_directories(runtime);
    ::chmod(runtime.c_str(), 0700);
    ::setenv("XDG_RUNTIME_DIR", runtime.c_str(), 1);
    ::setenv("HATCH_CACHE_DIR", (hatch::test::binaryDir() + "/viewer-test-cache").c_str(), 1);
}

/// The viewer under xvfb-run: validation on, 3 frames at 320×240 of a small baked TAM, the last
/// one written to `screenshot`, then `extra`.
RunResult runWindowed(const std::string& screenshot, const std::vector<std::string>& extra) {
    std::vector<std::string> args = {"-a",
                                     "-s",
                                     "-screen 0 640x480x24",
                                     viewerBinary(),
                                     "--validation",
                                     "--device",
                                     "lavapipe",
                                     "--width",
                                     std::to_string(kWidth),
                                     "--height",
                                     std::to_string(kHeight),
                                     "--tone-count",
                                     "6",
                                     "--finest-size",
                                     "64",
                                     "--level-count",
                                     "3",
                                     "--candidates",
                                     "32",
                                     "--frames",
                                     "3",
                                     "--screenshot",
                                     screenshot};
    args.insert(args.end(), extra.begin(), extra.end());
    return hatch::test::runProgram(kXvfbRun, args);
}

/// Fractions of the pixels of a rectangle: grey ink (dark, r = g = b within 6), grey paper
/// (light), and coloured pixels (channels more than 24 apart: the UI's).
struct PixelStats {
    double ink = 0, paper = 0, colored = 0;
};

PixelStats statsOf(const Rgb8& image, uint32_t x0, uint32_t y0, uint32_t x1, uint32_t y1) {
    PixelStats stats;
    size_t count = 0;
    for (uint32_t y = y0; y < y1; ++y)
        for (uint32_t x = x0; x < x1; ++x, ++count) {
            const uint8_t* p = image.at(x, y);
            const int lo = std::min({p[0], p[1], p[2]}), hi = std::max({p[0], p[1], p[2]});
            if (hi - lo > 24) {
                stats.colored += 1;
            } else if (hi - lo <= 6) {
                if (hi < 80)
                    stats.ink += 1;
                else if (lo > 200)
                    stats.paper += 1;
            }
        }
    const double n = double(std::max<size_t>(count, 1));
    return {stats.ink / n, stats.paper / n, stats.colored / n};
}

PixelStats statsOf(const Rgb8& image) {
    return statsOf(image, 0, 0, image.width, image.height);
}

class Viewer : public ::testing::Test {
protected:
    void SetUp() override {
        if (viewerBinary().empty())
            GTEST_SKIP() << "hatch-viewer is not built (needs libimgui-dev and libglfw3-dev)";
        scratch_ = hatch::test::scratchDir(
            std::string("viewer_") +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
        prepareEnvironment(scratch_);
    }
    void requireXvfb() {
        if (!std::filesystem::exists(kXvfbRun))
            GTEST_SKIP() << "xvfb-run is not installed (apt-get install xvfb xauth)";
    }
    /// Runs the viewer windowed and returns its screenshot; the run must succeed cleanly.
    Rgb8 screenshot(const std::string& name, const std::vector<std::string>& extra) {
        const std::string path = scratch_ + "/" + name + ".png";
        const RunResult run = runWindowed(path, extra);
        EXPECT_EQ(run.exitCode, 0) << run.err;
        EXPECT_EQ(run.err, "");
        EXPECT_TRUE(hatch::test::contains(run.out, "wrote " + path)) << run.out;
        if (!std::filesystem::exists(path)) {
            ADD_FAILURE() << "no screenshot " << path;
            return {};
        }
        Rgb8 image = readRgb(path);
        EXPECT_EQ(image.width, kWidth);
        EXPECT_EQ(image.height, kHeight);
        return image;
    }
    std::string scratch_;
};

TEST_F(Viewer, HatchesWithTheUiOnTopUnderValidation) {
    requireXvfb();
    const Rgb8 image = screenshot("ui", {});
    if (image.pixels.empty())
        return;
    // The control panel (right) and the overlay (top left) are ImGui's coloured widgets.
    EXPECT_GT(statsOf(image).colored, 0.05);
    // Below the overlay, left of the panel: the knot's hatching, grey ink on grey paper.
    const PixelStats scene = statsOf(image, 0, kHeight / 2, kWidth / 2, kHeight);
    EXPECT_GT(scene.ink, 0.01);
    EXPECT_GT(scene.paper, 0.3);
    EXPECT_LT(scene.colored, 0.01);
}

TEST_F(Viewer, ShadingControlsChangeThePicture) {
    requireXvfb();
    const Rgb8 hatched = screenshot("hatched", {"--hide-ui"});
    const Rgb8 phong = screenshot("phong", {"--hide-ui", "--phong"});
    const Rgb8 vertex = screenshot("vertex", {"--hide-ui", "--tone", "vertex"});
    const Rgb8 red = screenshot("red_ink", {"--hide-ui", "--ink", "0.8,0.1,0.1"});
    if (hatched.pixels.empty() || phong.pixels.empty() || vertex.pixels.empty() ||
        red.pixels.empty())
        return;
    // Without the UI the whole frame is the hatching: grey only, with ink and paper.
    const PixelStats h = statsOf(hatched), p = statsOf(phong);
    EXPECT_EQ(h.colored, 0.0);
    EXPECT_GT(h.ink, 0.01);
    EXPECT_GT(h.paper, 0.3);
    EXPECT_EQ(p.colored, 0.0);
    // No hatching: the same lookup as a continuous tone instead of strokes.
    EXPECT_GT(changedFraction(hatched, phong), 0.03);
    // Per-vertex tone (Praun's blend) draws the strokes with other weights than per-fragment
    // tone; red ink makes the strokes red.
    EXPECT_GT(changedFraction(hatched, vertex, 16), 0.002);
    EXPECT_GT(statsOf(red).colored, 0.005);
    EXPECT_EQ(statsOf(red).ink, 0.0);
}

TEST_F(Viewer, SceneFileMaterialsPerObject) {
    requireXvfb();
    const std::string scene = scratch_ + "/two.json";
    hatch::test::writeText(scene, R"({
  "camera": {"distance": 4, "elevation": 0},
  "objects": [
    {"mesh": "sphere", "transform": {"translate": [-1.1, 0, 0]}},
    {"mesh": "sphere", "transform": {"translate": [1.1, 0, 0]}, "shading": {"phong": true}}
  ]
})");
    const Rgb8 image = screenshot("scene", {"--scene", scene, "--hide-ui"});
    if (image.pixels.empty())
        return;
    const PixelStats left = statsOf(image, 0, 0, kWidth / 2, kHeight);
    EXPECT_GT(left.ink, 0.005); // hatched: ink strokes
    // The right sphere's material has no hatching: a continuous tone, far less contrast.
    EXPECT_GT(contrastOf(image, {0, 0, kWidth / 2, kHeight}),
              2 * contrastOf(image, {kWidth / 2, 0, kWidth, kHeight}));
}

TEST_F(Viewer, BadArgumentsExitTwoBeforeAnyWindow) {
    using hatch::test::expectBadInput;
    expectBadInput(runViewer({"--frames", "0"}), "hatch-viewer", "--frames");
    expectBadInput(runViewer({"--frames", "x"}), "hatch-viewer", "--frames");
    expectBadInput(runViewer({"--screenshot", scratch_ + "/a.png"}), "hatch-viewer",
                   "--screenshot needs --frames");
    expectBadInput(runViewer({"--out", "x.png"}), "hatch-viewer", "--out");
    expectBadInput(runViewer({"--no-such-flag"}), "hatch-viewer", "no-such-flag");
    expectBadInput(runViewer({"--frames", "1", "--tam", scratch_ + "/missing.ktx2"}),
                   "hatch-viewer", "--tam");
    EXPECT_FALSE(std::filesystem::exists(scratch_ + "/a.png"));
    const RunResult help = runViewer({"--help"});
    EXPECT_EQ(help.exitCode, 0);
    EXPECT_TRUE(hatch::test::contains(help.out, "--screenshot FILE.png"));
    EXPECT_TRUE(hatch::test::contains(help.out, "--scene FILE.json"));
}

} // namespace
