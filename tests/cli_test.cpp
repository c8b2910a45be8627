// hatch-bake end to end: runs the built binary (HATCH_BAKE_EXE) and checks its exit codes,
// stdout/stderr and the files it writes. Bad input must fail with exit code 2, one error line
// and no output files; a good bake writes the four outputs, identically on the GPU and CPU.
#include "hatch/bake/atomic_file.hpp"
#include "hatch/bake/ktx2.hpp"
#include "hatch/bake/spec_text.hpp"

#include "test_paths.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>
#include <vector>

#include <fcntl.h>
#include <poll.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

extern char** environ;

using namespace hatch::bake;
namespace fs = std::filesystem;

namespace {

struct RunResult {
    int exitCode = -1; ///< 128 + signal when killed
    std::string out;
    std::string err;
};

/// Reads both pipes to their end without letting either fill up.
void drain(int outFd, int errFd, RunResult& result) {
    pollfd fds[2] = {{outFd, POLLIN, 0}, {errFd, POLLIN, 0}};
    std::string* sinks[2] = {&result.out, &result.err};
    int open = 2;
    while (open > 0) {
        if (::poll(fds, 2, -1) < 0)
            break;
        for (int i = 0; i < 2; ++i) {
            if (fds[i].fd < 0 || fds[i].revents == 0)
                continue;
            char buffer[4096];
            const ssize_t n = ::read(fds[i].fd, buffer, sizeof buffer);
            if (n > 0) {
                sinks[i]->append(buffer, size_t(n));
            } else {
                ::close(fds[i].fd);
                fds[i].fd = -1;
                --open;
            }
        }
    }
}

/// Runs hatch-bake with `args`, in the test's environment (VK_ICD_FILENAMES from ctest).
RunResult runHatchBake(const std::vector<std::string>& args) {
    RunResult result;
    int outPipe[2];
    int errPipe[2];
    if (::pipe2(outPipe, O_CLOEXEC) != 0 || ::pipe2(errPipe, O_CLOEXEC) != 0) {
        ADD_FAILURE() << "pipe2 failed";
        return result;
    }
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_adddup2(&actions, outPipe[1], STDOUT_FILENO);
    posix_spawn_file_actions_adddup2(&actions, errPipe[1], STDERR_FILENO);

    std::vector<std::string> storage = {HATCH_BAKE_EXE};
    storage.insert(storage.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (std::string& arg : storage)
        argv.push_back(arg.data());
    argv.push_back(nullptr);

    pid_t pid = 0;
    const int spawned = posix_spawn(&pid, HATCH_BAKE_EXE, &actions, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    ::close(outPipe[1]);
    ::close(errPipe[1]);
    if (spawned != 0) {
        ::close(outPipe[0]);
        ::close(errPipe[0]);
        ADD_FAILURE() << "cannot start " << HATCH_BAKE_EXE;
        return result;
    }
    drain(outPipe[0], errPipe[0], result);
    int status = 0;
    ::waitpid(pid, &status, 0);
    result.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    return result;
}

std::vector<std::string> lines(const std::string& text) {
    std::vector<std::string> result;
    size_t start = 0;
    while (start < text.size()) {
        size_t end = text.find('\n', start);
        if (end == std::string::npos)
            end = text.size();
        result.push_back(text.substr(start, end - start));
        start = end + 1;
    }
    return result;
}

bool contains(const std::string& text, const std::string& part) {
    return text.find(part) != std::string::npos;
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

std::set<std::string> entriesOf(const std::string& dir) {
    std::set<std::string> names;
    for (const auto& entry : fs::directory_iterator(dir))
        names.insert(entry.path().filename().string());
    return names;
}

std::vector<uint8_t> fileBytes(const std::string& path) {
    auto bytes = readFile(path);
    EXPECT_TRUE(bytes.ok()) << bytes.error().message;
    return bytes.ok() ? *bytes : std::vector<uint8_t>{};
}

void writeText(const std::string& path, const std::string& text) {
    std::ofstream(path, std::ios::binary) << text;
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

    EXPECT_EQ(run.exitCode, 2);
    const std::vector<std::string> errLines = lines(run.err);
    ASSERT_EQ(errLines.size(), 1u) << run.err;
    EXPECT_TRUE(errLines[0].starts_with("hatch-bake: error: ")) << errLines[0];
    EXPECT_TRUE(contains(errLines[0], c.messagePart)) << errLines[0];
    EXPECT_EQ(run.out, "");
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
