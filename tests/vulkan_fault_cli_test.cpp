// Vulkan faults in the middle of a whole bake or render, end to end. The fault-injection layer
// (tests/fault_layer) fails the Nth resource creation with VK_ERROR_OUT_OF_DEVICE_MEMORY, or
// loses the device from the Nth queue submission or wait on, for every N the run has. Each
// run must then end with exit 1 and one error line, leave the earlier run's outputs
// byte-identical and add no file; past the last N, the run succeeds.
//
// The layer fails calls before the driver sees them, so these runs test hatch and the
// programs, not lavapipe (which crashes when its own allocations fail during recording).
#include "process_runner.hpp"
#include "test_paths.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

using hatch::test::fileBytes;
using hatch::test::lines;
using hatch::test::RunOptions;
using hatch::test::RunResult;

const std::vector<std::string> kTinySpec = {"--finest-size",     "16", "--level-count", "2",
                                            "--tone-count",      "2",  "--candidates",  "8",
                                            "--candidates-dark", "8"};

struct FaultCounts {
    uint64_t creations = 0;
    uint64_t submissions = 0;
    uint64_t injected = 0;
    bool read = false; ///< the file had a line: the program destroyed its device
};

/// No fault layer and no fault planned for the programs this test process starts next.
void disableFaultLayer() {
    ::unsetenv("VK_INSTANCE_LAYERS");
    ::unsetenv("HATCH_FAULT_OOM_AT");
    ::unsetenv("HATCH_FAULT_LOST_AT");
    ::unsetenv("HATCH_FAULT_COUNTS");
    // Every run must make the same calls: no TAM cache (a cached TAM skips the bake).
    ::setenv("HATCH_CACHE_DIR", "off", 1);
}

/// Every later program this test process starts runs with the fault layer.
void enableFaultLayer() {
    disableFaultLayer();
    ::setenv("VK_LAYER_PATH", HATCH_FAULT_LAYER_DIR, 1);
    ::setenv("VK_INSTANCE_LAYERS", "VK_LAYER_HATCH_fault_injection", 1);
}

struct FaultLayerScope {
    FaultLayerScope() { enableFaultLayer(); }
    ~FaultLayerScope() { disableFaultLayer(); }
    FaultLayerScope(const FaultLayerScope&) = delete;
    FaultLayerScope& operator=(const FaultLayerScope&) = delete;
};

std::map<std::string, std::vector<uint8_t>> snapshot(const std::string& dir) {
    std::map<std::string, std::vector<uint8_t>> files;
    for (const auto& entry : fs::recursive_directory_iterator(dir))
        if (entry.is_regular_file())
            files[entry.path().string()] = fileBytes(entry.path().string());
    return files;
}

/// `files` less the reports (hatch-bake's tam_report.*), which hold the run's timings
/// ("bakeSeconds"): a run that rewrites a set writes the same TAM and sheet, not the same report.
std::map<std::string, std::vector<uint8_t>>
withoutReports(std::map<std::string, std::vector<uint8_t>> files) {
    std::erase_if(files, [](const auto& file) {
        return fs::path(file.first).filename().string().rfind("tam_report", 0) == 0;
    });
    return files;
}

/// The sums over the devices of one run, from the layer's counts file.
FaultCounts readCounts(const std::string& path) {
    FaultCounts counts;
    std::ifstream in(path);
    std::string line;
    while (std::getline(in, line)) {
        unsigned long long creations = 0, submissions = 0, injected = 0;
        if (std::sscanf(line.c_str(), "creations=%llu submissions=%llu injected=%llu", &creations,
                        &submissions, &injected) == 3) {
            counts.creations += creations;
            counts.submissions += submissions;
            counts.injected += injected;
            counts.read = true;
        }
    }
    return counts;
}

/// A program run and the folder its outputs go to.
struct FaultTarget {
    std::string program;
    std::string name; ///< as in its error lines
    std::vector<std::string> args;
    std::string outputDir;
};

RunResult runWith(const FaultTarget& target) {
    RunOptions options;
    options.timeoutSeconds = 120;
    return hatch::test::runProgram(target.program, target.args, options);
}

/// A faulted run: exit 1 with one error line (the last one; a bake's progress lines may come
/// before it), the earlier outputs untouched. A run that made fewer calls than the planned N
/// (the layer injected nothing: a bake's fence waits while it polls its progress depend on
/// timing) must instead succeed, and then rewrites the same TAM and sheet (its reports hold its
/// own timings); that rewritten set is then the earlier set the next runs must keep, so it
/// replaces `before`. Returns whether the fault was injected.
bool expectCleanFailure(const FaultTarget& target,
                        std::map<std::string, std::vector<uint8_t>>& before,
                        const std::string& countsFile, const std::string& fault) {
    SCOPED_TRACE(fault);
    fs::remove(countsFile);
    ::setenv("HATCH_FAULT_COUNTS", countsFile.c_str(), 1);
    const RunResult run = runWith(target);
    ::unsetenv("HATCH_FAULT_COUNTS");
    const FaultCounts counts = readCounts(countsFile);
    EXPECT_FALSE(run.timedOut);
    // A program that did not destroy its device wrote no counts: count that as injected.
    const bool injected = !counts.read || counts.injected > 0;
    if (!injected) {
        EXPECT_EQ(run.exitCode, 0) << run.err;
        auto rewritten = snapshot(target.outputDir);
        EXPECT_EQ(withoutReports(rewritten), withoutReports(before));
        before = std::move(rewritten);
        return false;
    }
    EXPECT_EQ(run.exitCode, 1) << run.err;
    const std::string errorStart = target.name + ": error: ";
    const auto errLines = lines(run.err);
    EXPECT_FALSE(errLines.empty());
    if (errLines.empty())
        return true;
    size_t errorLines = 0;
    for (const std::string& line : errLines)
        errorLines += line.rfind(errorStart, 0) == 0 ? 1 : 0;
    EXPECT_EQ(errorLines, 1u) << run.err;
    EXPECT_EQ(errLines.back().rfind(errorStart, 0), 0u) << run.err;
    EXPECT_EQ(snapshot(target.outputDir), before);
    return true;
}

/// Runs `target` once to count its calls and make the earlier outputs, then with each
/// creation failing and the device lost at each submission, then past the last N.
void faultEveryCall(const FaultTarget& target) {
    const FaultLayerScope layer;
    const std::string countsFile = fs::path(target.outputDir).parent_path() / "counts.txt";
    fs::remove(countsFile);
    ::setenv("HATCH_FAULT_COUNTS", countsFile.c_str(), 1);
    const RunResult first = runWith(target);
    ::unsetenv("HATCH_FAULT_COUNTS");
    ASSERT_EQ(first.exitCode, 0) << first.err;
    const FaultCounts counts = readCounts(countsFile);
    ASSERT_GT(counts.creations, 0u) << "the layer saw no resource creation: was it loaded?";
    ASSERT_GT(counts.submissions, 0u);
    auto before = snapshot(target.outputDir);
    ASSERT_FALSE(before.empty());

    // Resource creations do not depend on timing: every one of them must be injected.
    for (uint64_t n = 1; n <= counts.creations; ++n) {
        ::setenv("HATCH_FAULT_OOM_AT", std::to_string(n).c_str(), 1);
        const bool injected =
            expectCleanFailure(target, before, countsFile,
                               "creation " + std::to_string(n) + " of " +
                                   std::to_string(counts.creations) + " out of device memory");
        EXPECT_TRUE(injected) << "creation " << n << " was not reached";
        if (::testing::Test::HasFailure())
            return;
    }
    ::unsetenv("HATCH_FAULT_OOM_AT");
    // The first submission always comes; later waits may be fewer in a faster run.
    uint64_t injectedLosses = 0;
    for (uint64_t n = 1; n <= counts.submissions; ++n) {
        ::setenv("HATCH_FAULT_LOST_AT", std::to_string(n).c_str(), 1);
        injectedLosses +=
            expectCleanFailure(target, before, countsFile,
                               "device lost at submission or wait " + std::to_string(n) + " of " +
                                   std::to_string(counts.submissions))
                ? 1
                : 0;
        if (::testing::Test::HasFailure())
            return;
    }
    EXPECT_GE(injectedLosses, 1u);
    ::unsetenv("HATCH_FAULT_LOST_AT");
    ::setenv("HATCH_FAULT_OOM_AT", std::to_string(counts.creations + 1).c_str(), 1);
    const RunResult pastTheEnd = runWith(target);
    EXPECT_EQ(pastTheEnd.exitCode, 0) << pastTheEnd.err;
    ::unsetenv("HATCH_FAULT_OOM_AT");
}

} // namespace

TEST(VulkanFaultCli, EveryFaultOfABakeIsExitOneAndKeepsTheEarlierSet) {
    const std::string dir = hatch::test::scratchDir("fault_bake");
    FaultTarget target{HATCH_BAKE_EXE, "hatch-bake", kTinySpec, dir + "/out"};
    target.args.insert(target.args.end(), {"--device", "lavapipe", "--out", target.outputDir});
    faultEveryCall(target);
}

TEST(VulkanFaultCli, EveryFaultOfARenderIsExitOneAndKeepsTheEarlierFrames) {
    const std::string dir = hatch::test::scratchDir("fault_render");
    fs::create_directories(dir + "/out");
    // The TAM comes from a file, baked without faults: the bake's own faults are the test
    // above, and the render's calls are then the renderer's alone.
    std::vector<std::string> bakeArgs = kTinySpec;
    bakeArgs.insert(bakeArgs.end(), {"--device", "lavapipe", "--out", dir + "/tam"});
    disableFaultLayer();
    ASSERT_EQ(hatch::test::runProgram(HATCH_BAKE_EXE, bakeArgs).exitCode, 0);
    FaultTarget target{hatch::test::hatchRenderBinary(), "hatch-render", {}, dir + "/out"};
    target.args = {"--device", "lavapipe", "--tam",           dir + "/tam/tam.ktx2",
                   "--mesh",   "torus",    "--width",         "48",
                   "--height", "32",       "--outline-width", "1",
                   "--frames", "2",        "--out",           target.outputDir + "/frame.png"};
    faultEveryCall(target);
}
