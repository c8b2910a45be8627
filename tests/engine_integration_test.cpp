// hatch-engine-integration end to end: the stand-in host engine (its own instance, device,
// frame images and background pass; hatch draws over it) runs under the validation layers,
// and the frame it writes must show both the host's gradient, unchanged where the mesh is
// not, and hatch's ink and paper where it is.
#include "hatch/bake/baker.hpp"
#include "hatch/bake/ktx2.hpp"

#include "process_runner.hpp"
#include "test_paths.hpp"

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace {

using hatch::test::contains;
using hatch::test::lines;
using hatch::test::RunResult;

constexpr uint32_t kWidth = 160;
constexpr uint32_t kHeight = 120;

/// The host's background (samples/engine-integration/engine_run.cpp, backgroundGradient):
/// this colour at the top of the frame, blending linearly to the bottom one.
constexpr std::array<double, 3> kTop = {0.14, 0.30, 0.66};
constexpr std::array<double, 3> kBottom = {0.25, 0.62, 0.32};

RunResult runHost(const std::vector<std::string>& args) {
#ifdef HATCH_ENGINE_INTEGRATION_EXE
    return hatch::test::runProgram(HATCH_ENGINE_INTEGRATION_EXE, args);
#else
    (void)args;
    return {};
#endif
}

bool hostBuilt() {
#ifdef HATCH_ENGINE_INTEGRATION_EXE
    return true;
#else
    return false;
#endif
}

/// The small, quick frame every run here renders, with validation, on lavapipe.
std::vector<std::string> frameArgs(const std::string& output) {
    return {
        "--validation",          "--device", "cpu", "--width", std::to_string(kWidth), "--height",
        std::to_string(kHeight), "--output", output};
}

struct Rgb8 {
    uint32_t width = 0, height = 0;
    std::vector<uint8_t> pixels; ///< 3 bytes a pixel
    const uint8_t* at(uint32_t x, uint32_t y) const { return &pixels[(size_t(y) * width + x) * 3]; }
};

Rgb8 readRgb(const std::string& path) {
    Rgb8 image;
    auto in = OIIO::ImageInput::open(path);
    if (!in) {
        ADD_FAILURE() << "cannot open " << path << ": " << OIIO::geterror();
        return image;
    }
    const OIIO::ImageSpec& spec = in->spec();
    image.width = uint32_t(spec.width);
    image.height = uint32_t(spec.height);
    image.pixels.resize(size_t(image.width) * image.height * 3);
    // Channels 0…2 as 8-bit, whatever the file stores.
    if (!in->read_image(0, 0, 0, 3, OIIO::TypeDesc::UINT8, image.pixels.data()))
        ADD_FAILURE() << "cannot read " << path << ": " << in->geterror();
    in->close();
    return image;
}

int spread(const uint8_t* p) {
    return std::max({p[0], p[1], p[2]}) - std::min({p[0], p[1], p[2]});
}

/// The host's gradient, exactly, in a band along the frame's edges (which the mesh never
/// reaches): hatch's draw with clear = false kept the host's content.
void expectHostGradientAtEdges(const Rgb8& image) {
    constexpr uint32_t band = 8;
    constexpr int tolerance = 3; // 16-bit float and 8-bit rounding
    uint32_t checked = 0, wrong = 0;
    for (uint32_t y = 0; y < image.height; ++y)
        for (uint32_t x = 0; x < image.width; ++x) {
            const bool edge =
                x < band || y < band || x >= image.width - band || y >= image.height - band;
            if (!edge)
                continue;
            const double t = (y + 0.5) / image.height;
            const uint8_t* p = image.at(x, y);
            bool ok = true;
            for (size_t c = 0; c < 3; ++c) {
                const double expected = 255.0 * (kTop[c] + (kBottom[c] - kTop[c]) * t);
                ok = ok && std::abs(int(p[c]) - int(std::lround(expected))) <= tolerance;
            }
            ++checked;
            wrong += ok ? 0 : 1;
        }
    EXPECT_EQ(wrong, 0u) << "of " << checked << " edge pixels, " << wrong
                         << " are not the host's gradient";
}

/// hatch's strokes: grey pixels (the gradient is saturated everywhere), both dark ink and
/// light paper, covering a plausible part of the frame.
void expectHatching(const Rgb8& image) {
    size_t ink = 0, paper = 0, grey = 0;
    for (uint32_t y = 0; y < image.height; ++y)
        for (uint32_t x = 0; x < image.width; ++x) {
            const uint8_t* p = image.at(x, y);
            if (spread(p) > 12)
                continue; // the host's gradient
            ++grey;
            ink += std::max({p[0], p[1], p[2]}) < 90 ? 1 : 0;
            paper += std::min({p[0], p[1], p[2]}) > 200 ? 1 : 0;
        }
    const double all = double(image.width) * image.height;
    EXPECT_GT(double(grey) / all, 0.1) << "the mesh covers too little of the frame";
    EXPECT_LT(double(grey) / all, 0.75) << "the mesh (or a clear) covers the whole frame";
    ASSERT_GT(grey, 0u) << "hatch drew nothing";
    // On this frame about 10 % of the mesh is ink and over half is paper.
    EXPECT_GT(double(ink) / double(grey), 0.03) << "no ink: hatch drew no strokes";
    EXPECT_GT(double(paper) / double(grey), 0.2) << "no paper between the strokes";
}

void expectHostFrame(const std::string& path) {
    ASSERT_TRUE(std::filesystem::exists(path)) << path;
    const Rgb8 image = readRgb(path);
    ASSERT_EQ(image.width, kWidth);
    ASSERT_EQ(image.height, kHeight);
    expectHostGradientAtEdges(image);
    expectHatching(image);
}

TEST(EngineIntegration, DrawsIntoHostFrame) {
    if (!hostBuilt())
        GTEST_SKIP() << "hatch-engine-integration is not built (HATCH_BUILD_SAMPLES=OFF)";
    const std::string dir = hatch::test::scratchDir("engine_integration_draws");
    const std::string output = dir + "/frame.png";
    std::vector<std::string> args = frameArgs(output);
    for (const char* a : {"--frames", "4", "--tam-tones", "4", "--tam-size", "64"})
        args.push_back(a);
    const RunResult run = runHost(args);
    ASSERT_EQ(run.exitCode, 0) << run.err;
    EXPECT_TRUE(run.err.empty()) << run.err; // no validation message, no hatch warning
    EXPECT_TRUE(contains(run.out, "4 frames of 160x120")) << run.out;
    expectHostFrame(output);
}

/// Pixels of the NDC rectangle [x0, x1] × [y0, y1], shrunk by `margin` pixels on every side.
template <class Visit>
void forRect(const Rgb8& image, std::array<double, 4> ndc, uint32_t margin, Visit visit) {
    const auto px = [&](double v, uint32_t size) { return uint32_t((v + 1.0) * 0.5 * size); };
    for (uint32_t y = px(ndc[1], image.height) + margin; y + margin < px(ndc[3], image.height); ++y)
        for (uint32_t x = px(ndc[0], image.width) + margin; x + margin < px(ndc[2], image.width);
             ++x)
            visit(image.at(x, y));
}

bool near(const uint8_t* p, std::array<double, 3> rgb) {
    for (size_t c = 0; c < 3; ++c)
        if (std::abs(int(p[c]) - int(std::lround(255.0 * rgb[c]))) > 3)
            return false;
    return true;
}

// The host's wall and panel (samples/engine-integration/engine_run.cpp): the red wall, drawn
// before hatch in the same pass and nearer, hides the mesh; the yellow panel, drawn after hatch
// and farther, shows only where the mesh is not in front of it.
constexpr std::array<double, 4> kWall = {-0.75, -0.5, -0.3, 0.5};
constexpr std::array<double, 3> kWallColor = {0.9, 0.1, 0.1};
constexpr std::array<double, 4> kPanel = {0.3, -0.5, 0.75, 0.5};
constexpr std::array<double, 3> kPanelColor = {0.95, 0.8, 0.05};

TEST(EngineIntegration, HostGeometryBeforeAndAfterHatchInOnePass) {
    if (!hostBuilt())
        GTEST_SKIP() << "hatch-engine-integration is not built (HATCH_BUILD_SAMPLES=OFF)";
    const std::string dir = hatch::test::scratchDir("engine_integration_one_pass");
    for (bool separate : {false, true}) {
        const std::string output = dir + (separate ? "/separate.png" : "/shared.png");
        std::vector<std::string> args = frameArgs(output);
        for (const char* a : {"--frames", "2", "--tam-tones", "4", "--tam-size", "64"})
            args.push_back(a);
        if (separate)
            args.push_back("--separate-passes");
        const RunResult run = runHost(args);
        ASSERT_EQ(run.exitCode, 0) << run.err;
        EXPECT_TRUE(run.err.empty()) << run.err;
        const Rgb8 image = readRgb(output);
        ASSERT_EQ(image.width, kWidth);
        size_t wall = 0, wallRed = 0, panel = 0, panelYellow = 0, panelGrey = 0;
        forRect(image, kWall, 2, [&](const uint8_t* p) {
            ++wall;
            wallRed += near(p, kWallColor) ? 1 : 0;
        });
        forRect(image, kPanel, 2, [&](const uint8_t* p) {
            ++panel;
            panelYellow += near(p, kPanelColor) ? 1 : 0;
            panelGrey += spread(p) <= 12 ? 1 : 0;
        });
        ASSERT_GT(wall, 100u);
        ASSERT_GT(panel, 100u);
        if (separate) { // the host's pass had only the gradient
            EXPECT_EQ(wallRed, 0u);
            EXPECT_EQ(panelYellow, 0u);
            continue;
        }
        EXPECT_EQ(wallRed, wall) << "hatch drew over the host's nearer wall";
        // The panel shows around the mesh and the mesh shows in front of it; nothing else.
        EXPECT_GT(panelYellow, panel / 10) << "the panel drawn after hatch is missing";
        EXPECT_GT(panelGrey, panel / 10) << "the panel covered the mesh in front of it";
        EXPECT_EQ(panelYellow + panelGrey, panel) << "the panel region shows something else";
        expectHostGradientAtEdges(image);
        expectHatching(image);
    }
}

TEST(EngineIntegration, Bgra8FrameWithTamFile) {
    if (!hostBuilt())
        GTEST_SKIP() << "hatch-engine-integration is not built (HATCH_BUILD_SAMPLES=OFF)";
    const std::string dir = hatch::test::scratchDir("engine_integration_ktx2");
    hatch::bake::TamSpec spec;
    spec.toneCount = 4;
    spec.finestSize = 64;
    spec.levelCount = 3;
    spec.candidates = 16;
    spec.candidatesDark = 16;
    auto tam = hatch::bake::bakeCpu(spec, hatch::bake::builtinPenProfile());
    ASSERT_TRUE(tam.ok()) << tam.error().message;
    const std::string tamPath = dir + "/tiny.ktx2";
    ASSERT_TRUE(hatch::bake::writeKtx2(*tam, tamPath).ok());

    const std::string output = dir + "/frame.png";
    std::vector<std::string> args = frameArgs(output);
    for (const std::string& a : {std::string("--frames"), std::string("3"), std::string("--tam"),
                                 tamPath, std::string("--format"), std::string("bgra8")})
        args.push_back(a);
    const RunResult run = runHost(args);
    ASSERT_EQ(run.exitCode, 0) << run.err;
    EXPECT_TRUE(run.err.empty()) << run.err;
    EXPECT_TRUE(contains(run.out, "B8G8R8A8_UNORM")) << run.out;
    EXPECT_TRUE(contains(run.out, tamPath)) << run.out;
    expectHostFrame(output);
}

TEST(EngineIntegration, HelpAndBadArguments) {
    if (!hostBuilt())
        GTEST_SKIP() << "hatch-engine-integration is not built (HATCH_BUILD_SAMPLES=OFF)";
    const RunResult help = runHost({"--help"});
    EXPECT_EQ(help.exitCode, 0);
    EXPECT_TRUE(contains(help.out, "usage: hatch-engine-integration")) << help.out;

    const std::string dir = hatch::test::scratchDir("engine_integration_bad");
    const std::string output = dir + "/frame.png";
    const std::vector<std::vector<std::string>> bad = {
        {"--frames", "0"}, {"--format", "rgb565"},           {"--no-such-flag"},
        {"--width"},       {"--tam", dir + "/missing.ktx2"},
    };
    for (const auto& extra : bad) {
        std::vector<std::string> args = {"--output", output};
        args.insert(args.end(), extra.begin(), extra.end());
        const RunResult run = runHost(args);
        EXPECT_EQ(run.exitCode, 2) << extra[0] << ": " << run.err;
        EXPECT_EQ(lines(run.err).size(), 1u) << extra[0] << ": " << run.err;
        EXPECT_FALSE(std::filesystem::exists(output)) << extra[0];
    }
}

} // namespace
