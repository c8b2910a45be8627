// Hostile input against hatch-bake and hatch-render end to end: each case generates its small
// hostile file here and checks that the program stops quickly with exit 2 and one escaped
// error line before any work (or, for faults at write time, exit 1), and that the user's
// earlier files are left byte-identical.
#include "hatch/bake/ktx2.hpp"

#include "process_runner.hpp"
#include "test_paths.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <sys/stat.h>
#include <unistd.h>

namespace fs = std::filesystem;

namespace {

using hatch::test::contains;
using hatch::test::entriesOf;
using hatch::test::expectBadInput;
using hatch::test::fileBytes;
using hatch::test::lines;
using hatch::test::RunOptions;
using hatch::test::RunResult;
using hatch::test::StdoutMode;
using hatch::test::writeText;

/// Every hostile run must end on its own well within this.
constexpr double kQuick = 60;

const std::vector<std::string> kSmallSpec = {"--finest-size",     "32", "--level-count", "2",
                                             "--tone-count",      "3",  "--candidates",  "20",
                                             "--candidates-dark", "20"};

std::vector<std::string> small(std::vector<std::string> args) {
    args.insert(args.begin(), kSmallSpec.begin(), kSmallSpec.end());
    return args;
}

RunResult bake(const std::vector<std::string>& args, RunOptions options = {}) {
    options.timeoutSeconds = std::min(options.timeoutSeconds, kQuick);
    return hatch::test::runProgram(HATCH_BAKE_EXE, args, options);
}

RunResult render(const std::vector<std::string>& args, RunOptions options = {}) {
    options.timeoutSeconds = std::min(options.timeoutSeconds, kQuick);
    return hatch::test::runHatchRender(args, options);
}

/// Every file below `dir` with its bytes.
std::map<std::string, std::vector<uint8_t>> snapshot(const std::string& dir) {
    std::map<std::string, std::vector<uint8_t>> files;
    for (const auto& entry : fs::recursive_directory_iterator(dir))
        if (entry.is_regular_file())
            files[entry.path().string()] = fileBytes(entry.path().string());
    return files;
}

std::string fifoIn(const std::string& dir) {
    const std::string path = dir + "/fifo";
    EXPECT_EQ(::mkfifo(path.c_str(), 0600), 0);
    return path;
}

} // namespace

TEST(HostileBake, LevelCountOf33OrMoreIsBadInputFromFlagAndSpecFile) {
    const std::string dir = hatch::test::scratchDir("hostile_level_count");
    for (const char* count : {"33", "40", "4294967295"})
        expectBadInput(bake({"--level-count", count, "--out", dir + "/out"}), "hatch-bake",
                       std::string("level count ") + count);
    writeText(dir + "/spec.txt", "level-count=64\n");
    expectBadInput(bake({"--spec", dir + "/spec.txt", "--out", dir + "/out"}), "hatch-bake",
                   "level count 64");
    expectBadInput(render({"--level-count", "33", "--out", dir + "/out/r.png"}), "hatch-render",
                   "level count 33");
    EXPECT_FALSE(fs::exists(dir + "/out"));
}

TEST(HostileBake, FifoAndDeviceInputsAreRefusedWithoutReading) {
    const std::string dir = hatch::test::scratchDir("hostile_fifo");
    const std::string fifo = fifoIn(dir);
    for (const std::string& source : {fifo, std::string("/dev/zero")}) {
        SCOPED_TRACE(source);
        expectBadInput(bake({"--spec", source, "--out", dir + "/out"}), "hatch-bake",
                       "not a regular file");
        expectBadInput(bake(small({"--stroke-image", source, "--out", dir + "/out"})), "hatch-bake",
                       "not a regular file");
        expectBadInput(render({"--tam", source, "--out", dir + "/out/r.png"}), "hatch-render",
                       "not a regular file");
        expectBadInput(render(small({"--stroke-image", source, "--out", dir + "/out/r.png"})),
                       "hatch-render", "not a regular file");
    }
    EXPECT_FALSE(fs::exists(dir + "/out"));
}

TEST(HostileBake, DamagedKtx2AsSpecIsReportedAsAKtx2Error) {
    const std::string dir = hatch::test::scratchDir("hostile_spec_ktx2");
    std::string bytes(hatch::bake::kKtx2Identifier.begin(), hatch::bake::kKtx2Identifier.end());
    bytes += std::string(200, '\x07');
    writeText(dir + "/damaged.ktx2", bytes);
    const RunResult run = bake({"--spec", dir + "/damaged.ktx2", "--out", dir + "/out"});
    expectBadInput(run, "hatch-bake", "not a valid KTX2 file");
    EXPECT_FALSE(contains(run.err, "key=value")) << run.err;
}

TEST(HostileBake, ErrorLinesQuoteUserBytesEscapedAndCut) {
    const std::string dir = hatch::test::scratchDir("hostile_messages");
    // Terminal escapes, a bell, invalid UTF-8 and a C1 control in a flag value.
    const RunResult run = bake({"--tone-curve", "a\x1b[31mred\x07\xff\xc2\x9b", "--out", dir});
    expectBadInput(run, "hatch-bake", "a\\x1b[31mred\\x07\\xff\\xc2\\x9b");
    // A spec file of one 4 MB line of binary, NUL bytes included.
    std::string line = "seed=";
    for (size_t i = 0; i < (4u << 20); ++i)
        line.push_back(char(i * 7 % 256));
    writeText(dir + "/spec.txt", line);
    const RunResult big = bake({"--spec", dir + "/spec.txt", "--out", dir + "/out"});
    expectBadInput(big, "hatch-bake", "spec.txt");
    for (const RunResult* r : {&run, &big}) {
        EXPECT_LT(r->err.size(), 1200u);
        for (size_t i = 0; i + 1 < r->err.size(); ++i) {
            const auto c = static_cast<unsigned char>(r->err[i]);
            EXPECT_TRUE(c >= 0x20 && c != 0x7f) << "byte " << int(c) << " at " << i;
        }
    }
}

TEST(HostileBake, DamagedPngStrokeImageGivesOneLineAndNoLibpngOutput) {
    const std::string dir = hatch::test::scratchDir("hostile_png");
    // A PNG signature and an IHDR chunk whose CRC is wrong, then nothing.
    const std::string png = std::string("\x89PNG\r\n\x1a\n", 8) +
                            std::string("\0\0\0\x0dIHDR\0\0\0\x04\0\0\0\x04\x08\0\0\0\0", 21) +
                            std::string("\x01\x02\x03\x04", 4);
    writeText(dir + "/bad.png", png);
    const RunResult run = bake(small({"--stroke-image", dir + "/bad.png", "--out", dir + "/o"}));
    expectBadInput(run, "hatch-bake", "bad.png");
    EXPECT_FALSE(contains(run.err, "libpng")) << run.err;
}

TEST(HostileBake, OutputOnKernelFileSystemsIsBadInput) {
    expectBadInput(bake(small({"--out", "/proc/hatch-test"})), "hatch-bake", "kernel file system");
    expectBadInput(bake(small({"--out", "/sys/hatch-test"})), "hatch-bake", "kernel file system");
    expectBadInput(render(small({"--out", "/proc/hatch-test.png"})), "hatch-render",
                   "kernel file system");
}

TEST(HostileBake, OutputNamesBeyondNameMaxAreBadInput) {
    const std::string dir = hatch::test::scratchDir("hostile_name_max");
    expectBadInput(bake(small({"--name", std::string(250, 'n'), "--out", dir})), "hatch-bake",
                   "longer than 255 bytes");
    expectBadInput(render(small({"--out", dir + "/" + std::string(300, 'r') + ".png"})),
                   "hatch-render", "longer than 255 bytes");
    // --out's own name fits; its frame names (STEM_0000.png) do not: every name is checked
    // before any work.
    expectBadInput(render(small({"--width", "1", "--height", "1", "--frames", "11", "--out",
                                 dir + "/" + std::string(247, 'f') + ".png"})),
                   "hatch-render", "longer than 255 bytes");
    EXPECT_TRUE(entriesOf(dir).empty());
}

TEST(HostileBake, ClosedStdoutIsBadInputAndFullStdoutIsReported) {
    const std::string dir = hatch::test::scratchDir("hostile_stdout");
    RunOptions closed;
    closed.stdoutMode = StdoutMode::Closed;
    const RunResult a = bake(small({"--cpu", "--quiet", "--out", dir + "/a"}), closed);
    EXPECT_EQ(a.exitCode, 2);
    EXPECT_TRUE(contains(a.err, "standard output is closed")) << a.err;
    EXPECT_FALSE(fs::exists(dir + "/a"));

    RunOptions full;
    full.stdoutMode = StdoutMode::DevFull;
    const RunResult b = bake(small({"--cpu", "--quiet", "--out", dir + "/b"}), full);
    EXPECT_EQ(b.exitCode, 1);
    ASSERT_EQ(lines(b.err).size(), 1u) << b.err;
    EXPECT_TRUE(contains(b.err, "cannot write to standard output")) << b.err;
}

TEST(HostileBake, NoOutputFolderIsCreatedWhenTheRunFails) {
    const std::string dir = hatch::test::scratchDir("hostile_no_folder");
    const RunResult run =
        bake(small({"--device", "no-such-device-anywhere", "--out", dir + "/new/out"}));
    EXPECT_EQ(run.exitCode, 1) << run.err;
    EXPECT_TRUE(entriesOf(dir).empty());
}

TEST(HostileBake, WriteFailureKeepsTheEarlierSetByteIdentical) {
    const std::string dir = hatch::test::scratchDir("hostile_mixed_set");
    const std::string out = dir + "/out";
    ASSERT_EQ(bake(small({"--cpu", "--quiet", "--cells", "--seed", "1", "--out", out})).exitCode,
              0);
    // One cell's name is now taken by a directory that cannot be replaced: the commit fails
    // after the other files were written to their temporaries.
    const std::string cell = out + "/tam_cells/tone02_level1_32.png";
    fs::remove(cell);
    fs::create_directories(cell + "/child");
    const auto before = snapshot(out);
    const RunResult run = bake(small({"--cpu", "--quiet", "--cells", "--seed", "2", "--out", out}));
    EXPECT_EQ(run.exitCode, 1) << run.err;
    EXPECT_EQ(lines(run.err).size(), 1u) << run.err;
    EXPECT_EQ(snapshot(out), before);
    for (const auto& entry : fs::recursive_directory_iterator(out))
        EXPECT_FALSE(contains(entry.path().filename().string(), ".hatch-")) << entry.path();
}

TEST(HostileBake, PlantedSymlinkIsReplacedNotFollowed) {
    const std::string dir = hatch::test::scratchDir("hostile_symlink");
    fs::create_directories(dir + "/out");
    writeText(dir + "/victim", "precious\n");
    fs::create_symlink(dir + "/victim", dir + "/out/tam_report.txt");
    ASSERT_EQ(bake(small({"--cpu", "--quiet", "--out", dir + "/out"})).exitCode, 0);
    const std::vector<uint8_t> victim = fileBytes(dir + "/victim");
    EXPECT_EQ(std::string(victim.begin(), victim.end()), "precious\n");
    EXPECT_FALSE(fs::is_symlink(dir + "/out/tam_report.txt"));
}

TEST(HostileRender, LightAndCoordinateOverflows) {
    const std::string dir = hatch::test::scratchDir("hostile_light");
    // The length of this direction overflows a float; it is still a valid direction.
    const RunResult run = render(small({"--light", "dir:3e38,3e38,3e38", "--width", "16",
                                        "--height", "16", "--out", dir + "/l.png"}));
    EXPECT_EQ(run.exitCode, 0) << run.err;
    expectBadInput(render(small({"--light", "point:1e30,0,0", "--out", dir + "/p.png"})),
                   "hatch-render", "position");
    writeText(dir + "/scene.json",
              R"({"objects": [{"mesh": "sphere", "transform": {"translate": [3e38, 0, 0]}}]})");
    expectBadInput(render(small({"--scene", dir + "/scene.json", "--out", dir + "/s.png"})),
                   "hatch-render", "translate");
    writeText(dir + "/scale.json",
              R"({"objects": [{"mesh": "sphere", "transform": {"scale": 1e30}}]})");
    expectBadInput(render(small({"--scene", dir + "/scale.json", "--out", dir + "/s.png"})),
                   "hatch-render", "scale");
}

TEST(HostileRender, EarlierFramesSurviveARefusedRun) {
    const std::string dir = hatch::test::scratchDir("hostile_frames");
    const std::vector<std::string> frames = {"--width",  "8", "--height", "8",
                                             "--frames", "3", "--out",    dir + "/a.png"};
    ASSERT_EQ(render(small(frames)).exitCode, 0);
    const auto before = snapshot(dir);
    fs::remove(dir + "/a.gif");
    fs::create_directories(dir + "/a.gif/child");
    std::vector<std::string> again = frames;
    again.insert(again.end(), {"--orbit", "90"});
    const RunResult run = render(small(again));
    EXPECT_EQ(run.exitCode, 2) << run.err;
    auto after = snapshot(dir);
    auto expected = before;
    expected.erase(dir + "/a.gif");
    EXPECT_EQ(after, expected);
}

TEST(HostileRender, BaseDirKeepsEveryPathInside) {
    const std::string dir = hatch::test::scratchDir("hostile_base_dir");
    const std::string base = dir + "/base";
    fs::create_directories(base);
    fs::create_directories(dir + "/outside");
    fs::copy_file(hatch::test::dataDir() + "/models/quad.obj", dir + "/outside/quad.obj");
    fs::copy_file(hatch::test::dataDir() + "/models/quad.obj", base + "/quad.obj");
    fs::create_symlink(dir + "/outside/quad.obj", base + "/link.obj");
    const auto scene = [&](const std::string& name, const std::string& model,
                           const std::string& output) {
        writeText(base + "/" + name,
                  R"({"objects": [{"model": ")" + model + R"("}], "output": ")" + output + "\"}");
        return base + "/" + name;
    };
    const std::vector<std::string> tiny = {"--width", "8", "--height", "8", "--base-dir", base};
    const auto with = [&](const std::string& sceneFile) {
        std::vector<std::string> args = small(tiny);
        args.insert(args.end(), {"--scene", sceneFile});
        return args;
    };
    expectBadInput(render(with(scene("up.json", "../outside/quad.obj", "r.png"))), "hatch-render",
                   "outside the base folder");
    expectBadInput(render(with(scene("abs.json", dir + "/outside/quad.obj", "r.png"))),
                   "hatch-render", "outside the base folder");
    expectBadInput(render(with(scene("link.json", "link.obj", "r.png"))), "hatch-render",
                   "outside the base folder");
    expectBadInput(render(with(scene("out.json", "quad.obj", "../r.png"))), "hatch-render",
                   "outside the base folder");
    // A model inside that names a material library outside: assimp cannot open it.
    writeText(base + "/escape.obj", "mtllib ../outside/secret.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\n"
                                    "usemtl m\nf 1 2 3\n");
    writeText(dir + "/outside/secret.mtl", "newmtl m\nKd 1 0 0\nmap_Kd secret.png\n");
    const RunResult escape = render(with(scene("mtl.json", "escape.obj", "e.png")));
    EXPECT_FALSE(contains(escape.err, "secret.png")) << escape.err;
    EXPECT_TRUE(entriesOf(dir + "/outside").size() == 2u);

    const RunResult inside = render(with(scene("ok.json", "quad.obj", "ok.png")));
    EXPECT_EQ(inside.exitCode, 0) << inside.err;
    EXPECT_TRUE(fs::exists(base + "/ok.png"));
}
