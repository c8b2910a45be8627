// hatch-viewer's controls end to end: lights, material fields, TAMs loaded at run time and a
// live re-bake, driven by --action (the same functions as the control panel) under xvfb-run on
// lavapipe with the validation layers, at 320×240 with a small TAM. Each change is checked on
// the screenshots with image statistics against the picture without it; the re-bake's picture
// is also compared with hatch-render's image of the re-baked spec.
#include "image_compare.hpp"
#include "process_runner.hpp"
#include "test_models.hpp"
#include "test_paths.hpp"
#include "viewer_images.hpp"

#include "hatch/bake/baker.hpp"
#include "hatch/bake/contact_sheet.hpp"
#include "hatch/bake/ktx2.hpp"
#include "hatch/bake/tam_file.hpp"

#include <gtest/gtest.h>

#include <sys/stat.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

namespace {

using hatch::test::changedFraction;
using hatch::test::contrastOf;
using hatch::test::readRgb;
using hatch::test::Rgb8;
using Rect = hatch::test::PixelRect;
using hatch::test::contains;
using hatch::test::RunResult;

constexpr uint32_t kWidth = 320;
constexpr uint32_t kHeight = 240;
constexpr const char* kXvfbRun = "/usr/bin/xvfb-run";
/// The small TAM every run bakes (cached after the first).
const std::vector<std::string> kSmallSpec = {"--tone-count",  "6", "--finest-size", "64",
                                             "--level-count", "3", "--candidates",  "32"};

std::string viewerBinary() {
#ifdef HATCH_VIEWER_EXE
    return HATCH_VIEWER_EXE;
#else
    return {};
#endif
}

/// The screenshots' rectangle.
constexpr Rect kFrame{0, 0, kWidth, kHeight};

/// Fractions of a rectangle's pixels: dark grey ink, and coloured (channels > 24 apart).
struct PixelStats {
    double ink = 0, colored = 0, meanGrey = 0;
};

PixelStats statsOf(const Rgb8& image, Rect r = kFrame) {
    PixelStats s;
    size_t count = 0;
    for (uint32_t y = r.y0; y < r.y1; ++y)
        for (uint32_t x = r.x0; x < r.x1; ++x, ++count) {
            const uint8_t* p = image.at(x, y);
            const int lo = std::min({p[0], p[1], p[2]}), hi = std::max({p[0], p[1], p[2]});
            if (hi - lo > 24)
                s.colored += 1;
            else if (hi < 80)
                s.ink += 1;
            s.meanGrey += (p[0] + p[1] + p[2]) / 3.0;
        }
    const double n = double(std::max<size_t>(count, 1));
    return {s.ink / n, s.colored / n, s.meanGrey / n};
}

class ViewerControls : public ::testing::Test {
protected:
    void SetUp() override {
        if (viewerBinary().empty())
            GTEST_SKIP() << "hatch-viewer is not built (needs libimgui-dev and libglfw3-dev)";
        if (!std::filesystem::exists(kXvfbRun))
            GTEST_SKIP() << "xvfb-run is not installed (apt-get install xvfb xauth)";
        scratch_ = hatch::test::scratchDir(
            std::string("viewer_controls_") +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
        const std::string runtime = scratch_ + "/xdg";
        std::filesystem::create_directories(runtime);
        ::chmod(runtime.c_str(), 0700);
        ::setenv("XDG_RUNTIME_DIR", runtime.c_str(), 1);
        ::setenv("HATCH_CACHE_DIR", (hatch::test::binaryDir() + "/viewer-test-cache").c_str(), 1);
    }

    /// The viewer windowed with --validation, the small TAM, 3 frames (more while a re-bake
    /// runs), the UI hidden, then `extra`; the last frame is returned. The run must exit 0;
    /// stderr must be empty unless `stderrPart` is given, then contain it.
    Rgb8 screenshot(const std::string& name, const std::vector<std::string>& extra,
                    const std::string& stderrPart = "", std::string* out = nullptr,
                    bool hideUi = true) {
        const std::string path = scratch_ + "/" + name + ".png";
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
                                         "--frames",
                                         "3",
                                         "--screenshot",
                                         path};
        if (hideUi)
            args.push_back("--hide-ui");
        args.insert(args.end(), kSmallSpec.begin(), kSmallSpec.end());
        args.insert(args.end(), extra.begin(), extra.end());
        const RunResult run = hatch::test::runProgram(kXvfbRun, args);
        EXPECT_EQ(run.exitCode, 0) << run.err;
        if (stderrPart.empty())
            EXPECT_EQ(run.err, "");
        else
            EXPECT_TRUE(contains(run.err, stderrPart)) << run.err;
        EXPECT_TRUE(contains(run.out, "wrote " + path)) << run.out;
        if (out)
            *out = run.out;
        if (!std::filesystem::exists(path)) {
            ADD_FAILURE() << "no screenshot " << path;
            return {};
        }
        Rgb8 image = readRgb(path);
        EXPECT_EQ(image.width, kWidth);
        EXPECT_EQ(image.height, kHeight);
        return image;
    }

    std::string twoSpheres() {
        const std::string scene = scratch_ + "/two.json";
        hatch::test::writeText(scene, R"({
  "camera": {"distance": 4, "elevation": 0},
  "objects": [
    {"mesh": "sphere", "transform": {"translate": [-1.1, 0, 0]}},
    {"mesh": "sphere", "transform": {"translate": [1.1, 0, 0]}}
  ]
})");
        return scene;
    }

    std::string scratch_;
};

std::vector<std::string> actions(std::initializer_list<const char*> list) {
    std::vector<std::string> args;
    for (const char* a : list) {
        args.push_back("--action");
        args.push_back(a);
    }
    return args;
}

TEST_F(ViewerControls, LightsAddedRemovedAndRetypedChangeThePicture) {
    const Rgb8 base = screenshot("base", {});
    const Rgb8 added = screenshot(
        "added", actions({"add-light point", "light 1 position 0,0,2.5", "light 1 intensity 2"}));
    const Rgb8 removed = screenshot("removed", actions({"remove-light 0"}));
    const Rgb8 spot =
        screenshot("spot", actions({"light 0 type spot", "light 0 inner 4", "light 0 outer 8"}));
    if (base.pixels.empty() || added.pixels.empty() || removed.pixels.empty() ||
        spot.pixels.empty())
        return;
    const PixelStats b = statsOf(base), a = statsOf(added), r = statsOf(removed), s = statsOf(spot);
    EXPECT_GT(b.ink, 0.01);
    // A second, bright light in front: lighter tones, fewer strokes.
    EXPECT_GT(changedFraction(base, added), 0.02);
    EXPECT_GT(a.meanGrey, b.meanGrey + 2);
    // No light at all: the darkest tone everywhere on the knot.
    EXPECT_GT(changedFraction(base, removed), 0.05);
    EXPECT_GT(r.ink, b.ink + 0.05);
    // A narrow spot light where the sun was: most of the knot falls dark.
    EXPECT_GT(changedFraction(base, spot), 0.02);
    EXPECT_LT(s.meanGrey, b.meanGrey - 2);
}

TEST_F(ViewerControls, MaterialFieldsChangeThePicture) {
    const Rgb8 base = screenshot("base", {});
    const Rgb8 red = screenshot(
        "red", actions({"object 0 color 0.9,0.1,0.1", "object 0 show-object-color true"}));
    const Rgb8 box = screenshot("box", actions({"object 0 box-filter 64"}));
    const Rgb8 ambient = screenshot("ambient", {"--ambient", "0.5"});
    const Rgb8 unscaled =
        screenshot("unscaled", {"--ambient", "0.5", "--action", "object 0 ambient-scale 0"});
    const Rgb8 triplanar = screenshot("triplanar", actions({"object 0 mapping triplanar"}));
    const Rgb8 refused = screenshot("refused", actions({"object 0 mapping sideways"}),
                                    "action 'object 0 mapping sideways': mapping: expected one of");
    if (base.pixels.empty() || red.pixels.empty() || box.pixels.empty() || ambient.pixels.empty() ||
        unscaled.pixels.empty() || triplanar.pixels.empty() || refused.pixels.empty())
        return;
    EXPECT_EQ(statsOf(base).colored, 0.0);
    EXPECT_GT(statsOf(red).colored, 0.05) << "the object colour shows";
    // Every TAM level (cells of 64 px and less) replaced by box-filtered mips of the finest.
    EXPECT_GT(changedFraction(base, box, 16), 0.015);
    // The frame's ambient light lightens the tones; an ambient scale of 0 takes it away again.
    EXPECT_GT(statsOf(ambient).meanGrey, statsOf(base).meanGrey + 2);
    EXPECT_LT(statsOf(unscaled).meanGrey, statsOf(ambient).meanGrey - 2);
    EXPECT_GT(changedFraction(base, triplanar), 0.02) << "triplanar strokes lie elsewhere";
    EXPECT_EQ(changedFraction(base, refused), 0.0) << "a refused action changed the picture";
}

TEST_F(ViewerControls, RuntimeLoadedTamAppliesToOneObject) {
    // A TAM unlike the viewer's (parallel strokes at 45° instead of 90° cross-hatching).
    hatch::bake::TamSpec spec;
    spec.toneCount = 6;
    spec.finestSize = 64;
    spec.levelCount = 3;
    spec.candidates = spec.candidatesDark = 32;
    spec.style = hatch::bake::HatchStyle::Parallel;
    spec.baseAngle = 45;
    auto profile = hatch::bake::resolveProfile(spec);
    ASSERT_TRUE(profile.ok());
    auto tam = hatch::bake::bakeCpu(spec, *profile);
    ASSERT_TRUE(tam.ok()) << tam.error().message;
    const std::string file = scratch_ + "/parallel45.ktx2";
    ASSERT_TRUE(hatch::bake::writeKtx2(*tam, file).ok());

    const std::string scene = twoSpheres();
    const Rgb8 base = screenshot("base", {"--scene", scene});
    const Rgb8 loaded = screenshot(
        "loaded", {"--scene", scene, "--action", "load-tam " + file, "--action", "object 1 tam 1"});
    const std::string missing = scratch_ + "/missing.ktx2";
    const Rgb8 failed = screenshot(
        "failed",
        {"--scene", scene, "--action", "load-tam " + missing, "--action", "object 1 tam 1"},
        "missing.ktx2");
    if (base.pixels.empty() || loaded.pixels.empty() || failed.pixels.empty())
        return;
    const Rect left{0, 0, kWidth / 2, kHeight}, right{kWidth / 2, 0, kWidth, kHeight};
    EXPECT_EQ(changedFraction(base, loaded, left), 0.0) << "the other object changed";
    EXPECT_GT(changedFraction(base, loaded, right), 0.02) << "the loaded TAM does not show";
    EXPECT_EQ(changedFraction(base, failed), 0.0) << "a failed load changed the picture";
}

TEST_F(ViewerControls, RebakeSwapsTheTamAndMatchesHatchRender) {
    const Rgb8 before = screenshot("before", {});
    std::string out;
    // The TAM packed on the device in the frame (updateTam(cmd, ...)), and uploaded from the
    // job's read-back: the same texels.
    const Rgb8 after = screenshot(
        "after",
        {"--stats", "--rebake-swap", "device", "--action", "rebake style=parallel base-angle=45"},
        "", &out);
    std::string uploadedOut;
    const Rgb8 uploaded = screenshot(
        "uploaded",
        {"--stats", "--rebake-swap", "upload", "--action", "rebake style=parallel base-angle=45"},
        "", &uploadedOut);
    EXPECT_TRUE(contains(uploadedOut, "stats: re-bakes: 1;")) << uploadedOut;
    EXPECT_TRUE(contains(out, "stats: re-bakes: 1;")) << out;
    // Cancelled on the next frame: the old TAM stays.
    std::string cancelledOut;
    const Rgb8 cancelled = screenshot("cancelled",
                                      {"--stats", "--action", "rebake style=parallel base-angle=45",
                                       "--action", "@1 cancel-rebake"},
                                      "", &cancelledOut);
    EXPECT_FALSE(contains(cancelledOut, "stats: re-bakes:")) << cancelledOut;

    const std::string rendered = scratch_ + "/render.png";
    std::vector<std::string> args = {"--validation",
                                     "--device",
                                     "lavapipe",
                                     "--width",
                                     std::to_string(kWidth),
                                     "--height",
                                     std::to_string(kHeight),
                                     "--out",
                                     rendered,
                                     "--style",
                                     "parallel",
                                     "--base-angle",
                                     "45"};
    args.insert(args.end(), kSmallSpec.begin(), kSmallSpec.end());
    const RunResult render = hatch::test::runHatchRender(args);
    ASSERT_EQ(render.exitCode, 0) << render.err;
    const Rgb8 reference = readRgb(rendered);
    if (before.pixels.empty() || after.pixels.empty() || uploaded.pixels.empty() ||
        cancelled.pixels.empty() || reference.pixels.empty())
        return;
    EXPECT_EQ(changedFraction(after, uploaded, 0), 0.0) << "the two swap paths differ";
    const double swapped = changedFraction(before, after);
    EXPECT_GT(swapped, 0.02) << "the re-baked TAM does not show";
    EXPECT_EQ(changedFraction(before, cancelled), 0.0) << "a cancelled re-bake changed the TAM";
    // The viewer after the re-bake draws what hatch-render draws with the new spec.
    EXPECT_LT(changedFraction(after, reference), 0.2 * swapped);
    EXPECT_NEAR(statsOf(after).ink, statsOf(reference).ink, 0.01);
    EXPECT_NEAR(contrastOf(after, kFrame), contrastOf(reference, kFrame),
                0.1 * contrastOf(reference, kFrame));
}

// A cutout model (an alpha-masked leaf whose texture is transparent on its left half): the
// viewer draws its parts with the same double-sided and cutout material copies as hatch-render
// (render_cli::drawWithPartMaterials), so the leaf has its hole, and the picture is
// hatch-render's.
// --stats-trace: one CSV line a frame, in order; the frames of a live re-bake with auto slicing
// record at least one sub-step each, at a level of the spec, with their own GPU time, and
// together at least the sub-steps of the bake steps the summary reports.
TEST_F(ViewerControls, StatsTraceRecordsEachRebakeSlice) {
    const std::string trace = scratch_ + "/trace.csv";
    std::string out;
    screenshot(
        "traced",
        {"--stats", "--stats-trace", trace, "--action", "rebake style=parallel base-angle=45"}, "",
        &out);
    EXPECT_TRUE(contains(out, "wrote " + trace)) << out;
    unsigned steps = 0, perStep = 0;
    const size_t at = out.find("stats: re-bakes: 1;");
    ASSERT_NE(at, std::string::npos) << out;
    ASSERT_EQ(std::sscanf(out.c_str() + out.find(" frames, ", at), " frames, %u bake steps of %u",
                          &steps, &perStep),
              2)
        << out;
    EXPECT_GT(steps, 0u);
    EXPECT_GT(perStep, 1u);

    const std::vector<uint8_t> bytes = hatch::test::fileBytes(trace);
    const std::vector<std::string> rows =
        hatch::test::lines(std::string(bytes.begin(), bytes.end()));
    ASSERT_GT(rows.size(), 4u);
    EXPECT_EQ(rows[0], "frame,frame_ms,gpu_ms,ui_cpu_ms,rebaking,slice_sub_steps,slice_steps,"
                       "tam_level,slice_gpu_ms");
    size_t rebakeFrames = 0, timedSlices = 0, subSteps = 0;
    for (size_t i = 1; i < rows.size(); ++i) {
        std::vector<std::string> cells;
        std::string cell;
        for (char c : rows[i] + ",") {
            if (c == ',') {
                cells.push_back(cell);
                cell.clear();
            } else {
                cell += c;
            }
        }
        ASSERT_EQ(cells.size(), 9u) << rows[i];
        EXPECT_EQ(cells[0], std::to_string(i - 1)) << "one line a frame, in order";
        if (cells[4] != "1")
            continue;
        ++rebakeFrames;
        const int slice = std::atoi(cells[5].c_str()), level = std::atoi(cells[7].c_str());
        EXPECT_GE(slice, 1) << rows[i];
        EXPECT_EQ(cells[6], "0") << "auto slicing records sub-steps, not whole steps";
        EXPECT_GE(level, 0);
        EXPECT_LT(level, 3) << "the small spec has 3 levels";
        subSteps += size_t(std::max(slice, 0));
        if (!cells[8].empty() && std::atof(cells[8].c_str()) > 0)
            ++timedSlices;
    }
    EXPECT_GT(rebakeFrames, 2u);
    EXPECT_GE(subSteps, size_t(steps) * perStep) << "the slices cover every step's sub-steps";
    // The last frames' timestamps are not read before the viewer exits; the others are.
    EXPECT_GE(timedSlices + 2, rebakeFrames);
}

TEST_F(ViewerControls, CutoutModelHasHolesAsInHatchRender) {
    hatch::test::RgbaImage leaf{2, 1, {128, 128, 128, 0, 128, 128, 128, 255}};
    ASSERT_TRUE(hatch::test::writePng(leaf, scratch_ + "/leaf.png"));
    for (const char* mode : {"MASK", "OPAQUE"})
        hatch::test::writeText(scratch_ + "/" + mode + ".gltf",
                               hatch::test::texturedLeafGltf("leaf.png", mode));
    const std::vector<std::string> view = {"--camera-elevation", "0"};
    auto model = [&](const char* mode) {
        std::vector<std::string> args = {"--model", scratch_ + "/" + mode + ".gltf"};
        args.insert(args.end(), view.begin(), view.end());
        return args;
    };
    const Rgb8 opaque = screenshot("opaque", model("OPAQUE"));
    const Rgb8 masked = screenshot("masked", model("MASK"));

    const std::string rendered = scratch_ + "/render.png";
    std::vector<std::string> args = {"--validation",
                                     "--device",
                                     "lavapipe",
                                     "--width",
                                     std::to_string(kWidth),
                                     "--height",
                                     std::to_string(kHeight),
                                     "--out",
                                     rendered};
    args.insert(args.end(), kSmallSpec.begin(), kSmallSpec.end());
    const std::vector<std::string> maskedArgs = model("MASK");
    args.insert(args.end(), maskedArgs.begin(), maskedArgs.end());
    const RunResult render = hatch::test::runHatchRender(args);
    ASSERT_EQ(render.exitCode, 0) << render.err;
    const Rgb8 reference = readRgb(rendered);
    if (opaque.pixels.empty() || masked.pixels.empty() || reference.pixels.empty())
        return;
    const double hole = changedFraction(opaque, masked);
    EXPECT_GT(hole, 0.05) << "the masked half of the leaf is not cut away";
    EXPECT_LT(changedFraction(masked, reference), 0.2 * hole) << "hatch-render cuts elsewhere";
}

TEST_F(ViewerControls, ExportsTheTamAsKtx2AndContactSheet) {
    const std::string ktx2 = scratch_ + "/exported.ktx2", sheet = scratch_ + "/sheet.png";
    const std::string nowhere = scratch_ + "/no-such-folder/tam.ktx2";
    screenshot("exported",
               {"--action", "export-tam 0 ktx2 " + ktx2, "--action", "export-tam 0 sheet " + sheet,
                "--action", "export-tam 0 ktx2 " + nowhere},
               "no-such-folder");
    auto tam = hatch::bake::loadTamKtx2(ktx2);
    ASSERT_TRUE(tam.ok()) << tam.error().message;
    EXPECT_EQ(tam->spec.toneCount, 6u); // the small spec the viewer baked
    EXPECT_EQ(tam->spec.finestSize, 64u);
    EXPECT_EQ(tam->spec.candidates, 32u);
    const Rgb8 png = readRgb(sheet);
    const hatch::bake::SheetRect size = hatch::bake::contactSheetSize(tam->spec, {});
    EXPECT_EQ(png.width, size.width);
    EXPECT_EQ(png.height, size.height);
    EXPECT_GT(statsOf(png, Rect{0, 0, png.width, png.height}).ink, 0.01)
        << "the sheet shows no strokes";
    // A failed export leaves nothing behind.
    EXPECT_FALSE(std::filesystem::exists(scratch_ + "/no-such-folder"));
}

TEST_F(ViewerControls, TamCellsShowInThePanel) {
    // The cell view copies the contact sheet into the swapchain image after the pass (under
    // synchronization validation): a block of white paper with strokes in the panel.
    const Rgb8 plain = screenshot("plain", {}, "", nullptr, false);
    const Rgb8 cells = screenshot("cells", {"--action", "show-tam-cells 0"}, "", nullptr, false);
    if (plain.pixels.empty() || cells.pixels.empty())
        return;
    // Below the overlay, in the panel: is there a 32×8 block of pure grey, mostly paper, with
    // ink in it? ImGui's widgets are coloured or small; the contact sheet is such a block.
    auto hasSheet = [](const Rgb8& image) {
        for (uint32_t y0 = 90; y0 + 8 <= kHeight; y0 += 2)
            for (uint32_t x0 = kWidth * 55 / 100 + 2; x0 + 32 <= kWidth; x0 += 2) {
                uint32_t paper = 0, ink = 0;
                bool grey = true;
                for (uint32_t y = y0; y < y0 + 8 && grey; ++y)
                    for (uint32_t x = x0; x < x0 + 32; ++x) {
                        const uint8_t* p = image.at(x, y);
                        grey = grey && p[0] == p[1] && p[1] == p[2];
                        paper += p[0] > 200;
                        ink += p[0] < 128;
                    }
                if (grey && paper >= 32 * 8 / 2 && ink > 0)
                    return true;
            }
        return false;
    };
    EXPECT_FALSE(hasSheet(plain));
    EXPECT_TRUE(hasSheet(cells)) << "no TAM cells in the panel";
}

TEST_F(ViewerControls, BadActionFlagsExitTwoBeforeAnyWindow) {
    using hatch::test::expectBadInput;
    const auto run = [](const std::vector<std::string>& args) {
        return hatch::test::runProgram(viewerBinary(), args);
    };
    expectBadInput(run({"--frames", "1", "--action", "fly away"}), "hatch-viewer",
                   "unknown action 'fly'");
    expectBadInput(run({"--frames", "1", "--action", "@x rebake"}), "hatch-viewer", "@FRAME");
    expectBadInput(run({"--frames", "1", "--action", "@3"}), "hatch-viewer", "empty action");
    expectBadInput(run({"--frames", "1", "--rebake-swap", "sideways"}), "hatch-viewer",
                   "--rebake-swap");
}

} // namespace
