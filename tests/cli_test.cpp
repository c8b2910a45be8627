// hatch-bake end to end: runs the built binary (HATCH_BAKE_EXE) and checks its exit codes,
// stdout/stderr and the files it writes. Bad input must fail with exit code 2, one error line
// and no output files; a good bake writes the four outputs, identically on the GPU and CPU.
#include "hatch/bake/ktx2.hpp"
#include "hatch/bake/spec_text.hpp"

#include "process_runner.hpp"
#include "test_paths.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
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
using hatch::test::RunResult;
using hatch::test::writeText;

/// Runs hatch-bake with `args`, in the test's environment (VK_ICD_FILENAMES from ctest).
RunResult runHatchBake(const std::vector<std::string>& args) {
    return hatch::test::runProgram(HATCH_BAKE_EXE, args);
}

/// The small spec every bake here uses, as flags and as the TamSpec it must produce.
const std::vector<std::string> kSmallSpecFlags = {"--finest-size",     "32", "--level-count", "2",
                                                  "--tone-count",      "3",  "--candidates",  "20",
                                                  "--candidates-dark", "20"};

TamSpec smallSpec() {
    TamSpec spec;
    spec.finestSize = 32;
    spec.levelCount = 2;
    spec.toneCount = 3;
    spec.candidates = 20;
    spec.candidatesDark = 20;
    return spec;
}

std::vector<std::string> withSmallSpec(std::vector<std::string> args) {
    args.insert(args.begin(), kSmallSpecFlags.begin(), kSmallSpecFlags.end());
    return args;
}

const std::vector<std::string> kOutputFiles = {"tam.ktx2", "tam_sheet.png", "tam_report.txt",
                                               "tam_report.json"};

} // namespace

TEST(Cli, HelpListsEveryFlag) {
    const RunResult run = runHatchBake({"--help"});
    EXPECT_EQ(run.exitCode, 0);
    EXPECT_EQ(run.err, "");
    for (const SpecField& field : specFields()) {
        EXPECT_TRUE(contains(run.out, "--" + field.key + " " + field.valueHint)) << field.key;
        EXPECT_TRUE(contains(run.out, field.help.substr(0, 20))) << field.key;
    }
    for (const char* flag :
         {"--out DIR", "--name NAME", "--device", "--cpu", "--cells", "--sheet-tile N",
          "--spec FILE", "--validation", "--quiet", "--help", "--version"})
        EXPECT_TRUE(contains(run.out, flag)) << flag;
}

TEST(Cli, Version) {
    const RunResult run = runHatchBake({"--version"});
    EXPECT_EQ(run.exitCode, 0);
    EXPECT_TRUE(run.out.starts_with("hatch-bake ")) << run.out;
}

TEST(Cli, GpuBakeWritesEveryOutput) {
    const std::string dir = hatch::test::scratchDir("cli_gpu_bake") + "/out";
    const RunResult run = runHatchBake(withSmallSpec({"--validation", "--out", dir}));
    ASSERT_EQ(run.exitCode, 0) << run.err;
    EXPECT_FALSE(contains(run.err, "validation")) << run.err;
    for (const std::string& line : lines(run.err))
        EXPECT_TRUE(line.starts_with("progress: ")) << line;
    EXPECT_LE(lines(run.err).size(), 11u);

    EXPECT_TRUE(contains(run.out, "tone level")) << run.out;
    EXPECT_TRUE(contains(run.out, "\ndevice: ")) << run.out;
    EXPECT_TRUE(contains(run.out, "\nbake time: ")) << run.out;
    const std::set<std::string> files = entriesOf(dir);
    for (const std::string& name : kOutputFiles) {
        EXPECT_TRUE(files.count(name)) << name;
        EXPECT_TRUE(contains(run.out, "wrote " + (fs::path(dir) / name).string())) << name;
    }
    EXPECT_EQ(files.size(), kOutputFiles.size());

    auto image = readKtx2(dir + "/tam.ktx2");
    ASSERT_TRUE(image.ok()) << image.error().message;
    EXPECT_EQ(ktx2Value(*image, kKtx2SpecKey), specToText(smallSpec()));
    EXPECT_EQ(image->layerCount, 3u);
    EXPECT_EQ(image->width, 32u);
}

TEST(Cli, CpuBakeMatchesGpuBake) {
    const std::string dir = hatch::test::scratchDir("cli_cpu_vs_gpu");
    const RunResult gpu = runHatchBake(withSmallSpec({"--quiet", "--out", dir + "/gpu"}));
    ASSERT_EQ(gpu.exitCode, 0) << gpu.err;
    const RunResult cpu = runHatchBake(withSmallSpec({"--quiet", "--cpu", "--out", dir + "/cpu"}));
    ASSERT_EQ(cpu.exitCode, 0) << cpu.err;
    EXPECT_EQ(gpu.err, "");
    EXPECT_EQ(cpu.err, "");
    EXPECT_TRUE(contains(cpu.out, "device: CPU reference")) << cpu.out;

    const std::vector<uint8_t> gpuKtx2 = fileBytes(dir + "/gpu/tam.ktx2");
    EXPECT_FALSE(gpuKtx2.empty());
    EXPECT_EQ(gpuKtx2, fileBytes(dir + "/cpu/tam.ktx2"));
    EXPECT_EQ(fileBytes(dir + "/gpu/tam_sheet.png"), fileBytes(dir + "/cpu/tam_sheet.png"));
}

TEST(Cli, SpecFileLoadsBeforeOtherFlags) {
    const std::string dir = hatch::test::scratchDir("cli_spec_file");
    TamSpec fromFile = smallSpec();
    fromFile.seed = 5;
    fromFile.style = HatchStyle::Parallel;
    writeText(dir + "/spec.txt", specToText(fromFile));

    // --seed comes first on the line but still overrides the file's seed.
    const RunResult run = runHatchBake({"--seed", "9", "--spec", dir + "/spec.txt", "--cpu",
                                        "--cells", "--name", "s", "--out", dir + "/out"});
    ASSERT_EQ(run.exitCode, 0) << run.err;
    TamSpec expected = fromFile;
    expected.seed = 9;
    auto image = readKtx2(dir + "/out/s.ktx2");
    ASSERT_TRUE(image.ok()) << image.error().message;
    EXPECT_EQ(ktx2Value(*image, kKtx2SpecKey), specToText(expected));
    EXPECT_EQ(entriesOf(dir + "/out/s_cells").size(), 6u); // 3 tones x 2 levels
}

TEST(Cli, KtxFileAsSpecRebakesTheSameTam) {
    const std::string dir = hatch::test::scratchDir("cli_rebake");
    TamSpec spec = smallSpec();
    spec.seed = 77;
    spec.style = HatchStyle::Cross45;
    writeText(dir + "/spec.txt", specToText(spec));
    const RunResult first =
        runHatchBake({"--spec", dir + "/spec.txt", "--cpu", "--quiet", "--out", dir + "/a"});
    ASSERT_EQ(first.exitCode, 0) << first.err;
    // The KTX2 records its spec: baking from the file alone reproduces it byte for byte.
    const RunResult again =
        runHatchBake({"--spec", dir + "/a/tam.ktx2", "--cpu", "--quiet", "--out", dir + "/b"});
    ASSERT_EQ(again.exitCode, 0) << again.err;
    const std::vector<uint8_t> original = fileBytes(dir + "/a/tam.ktx2");
    EXPECT_FALSE(original.empty());
    EXPECT_EQ(original, fileBytes(dir + "/b/tam.ktx2"));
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

class CliBadInput : public testing::TestWithParam<BadInputCase> {};

TEST_P(CliBadInput, ExitsTwoWithOneErrorLineAndNoFiles) {
    const BadInputCase& c = GetParam();
    const std::string dir = hatch::test::scratchDir("cli_bad_" + c.name);
    fs::create_directory(dir + "/out");
    writeText(dir + "/file", "a regular file\n");
    writeText(dir + "/x.png", "this is text, not a PNG\n");
    const std::set<std::string> before = entriesOf(dir);

    std::vector<std::string> args = kSmallSpecFlags;
    args.insert(args.end(), {"--out", dir + "/out"});
    for (const std::string& arg : c.args)
        args.push_back(arg.starts_with("@") ? dir + arg.substr(1) : arg);
    const RunResult run = runHatchBake(args);

    hatch::test::expectBadInput(run, "hatch-bake", c.messagePart);
    EXPECT_EQ(entriesOf(dir), before);
    EXPECT_TRUE(entriesOf(dir + "/out").empty());
}

INSTANTIATE_TEST_SUITE_P(
    Cli, CliBadInput,
    testing::Values(
        BadInputCase{"unknown_flag", {"--bogus", "1"}, "unknown flag '--bogus'"},
        BadInputCase{"missing_value", {"--tone-count"}, "missing value for --tone-count"},
        BadInputCase{"not_a_number", {"--tone-count=many"}, "tone-count"},
        BadInputCase{"finest_size_100", {"--finest-size", "100"}, "power of two"},
        BadInputCase{"tone_count_0", {"--tone-count", "0"}, "tone count 0"},
        BadInputCase{"tone_count_999", {"--tone-count", "999"}, "tone count 999"},
        BadInputCase{"targets_not_increasing",
                     {"--tone-count", "2", "--tone-curve", "explicit", "--tone-targets", "0.5,0.2"},
                     "increase"},
        BadInputCase{"target_above_one",
                     {"--tone-curve", "explicit", "--tone-targets", "0.2,0.5,1.5"},
                     "1.5"},
        BadInputCase{
            "missing_stroke_image", {"--stroke-image", "/nonexistent.png"}, "/nonexistent.png"},
        BadInputCase{"malformed_stroke_image", {"--stroke-image", "@/x.png"}, "x.png"},
        BadInputCase{"spec_not_created", {"--finest-size", "100", "--out", "@/fresh"}, "power"},
        BadInputCase{"out_is_file", {"--out", "@/file"}, "not a directory"},
        BadInputCase{"out_parent_is_file", {"--out", "@/file/sub"}, "file/sub"},
        BadInputCase{"sheet_tile_5", {"--sheet-tile", "5"}, "--sheet-tile"},
        BadInputCase{"stray_argument", {"extra"}, "unexpected argument 'extra'"}),
    [](const testing::TestParamInfo<BadInputCase>& param) { return param.param.name; });
