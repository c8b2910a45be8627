// Determinism across thread counts (docs/baking.md): lavapipe reads LP_NUM_THREADS when the device
// is created, so each GPU bake runs in a child process — this test binary re-executed with
// --gtest_filter=Determinism.ChildBake, HATCH_CHILD_OUT=<file> and LP_NUM_THREADS=<n>. The
// children's bakes must be byte-identical to each other and to the CPU reference bake.
#include "test_paths.hpp"
#include "vulkan_fixture.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <optional>
#include <string>
#include <vector>

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

extern char** environ;

using namespace hatch::bake;

namespace {

constexpr const char* kOutVariable = "HATCH_CHILD_OUT";

TamSpec determinismSpec() {
    TamSpec spec = hatch::test::smallSpec(HatchStyle::Cross45);
    spec.seed = 11;
    return spec;
}

void putWord(std::string& out, uint32_t v) {
    for (int shift = 0; shift < 32; shift += 8)
        out.push_back(static_cast<char>((v >> shift) & 0xFFu));
}

/// Everything a bake decides, as bytes: texels, stroke records and per-cell counts.
std::string serialize(const Tam& tam) {
    std::string out(tam.texels.begin(), tam.texels.end());
    for (const Stroke& s : tam.strokes)
        for (uint32_t v : {s.centerX, s.centerY, s.length, s.angle, s.tone, s.level})
            putWord(out, v);
    for (const CellReport& c : tam.report)
        for (uint32_t v : {c.strokes, c.added, c.steps})
            putWord(out, v);
    return out;
}

std::string readFile(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

/// The header line a child writes before the bake, naming the thread count it ran with.
std::string threadsHeader(const char* threads) {
    return std::string("LP_NUM_THREADS=") + (threads ? threads : "unset") + "\n";
}

struct ChildRun {
    int exitCode = -1;
    std::string log;
};

/// Runs this binary's ChildBake test with LP_NUM_THREADS=threads, writing its bake to `out`.
ChildRun runChild(const std::string& out, int threads, const std::string& logPath) {
    std::vector<std::string> env;
    for (char** e = environ; *e != nullptr; ++e) {
        const std::string entry = *e;
        if (entry.starts_with("LP_NUM_THREADS=") || entry.starts_with("GTEST_") ||
            entry.starts_with(std::string(kOutVariable) + "="))
            continue;
        env.push_back(entry);
    }
    env.push_back("LP_NUM_THREADS=" + std::to_string(threads));
    env.push_back(std::string(kOutVariable) + "=" + out);
    std::vector<char*> envp;
    for (std::string& e : env)
        envp.push_back(e.data());
    envp.push_back(nullptr);

    const std::string exe = std::filesystem::read_symlink("/proc/self/exe").string();
    std::string filter = "--gtest_filter=Determinism.ChildBake";
    std::vector<char*> argv{const_cast<char*>(exe.c_str()), filter.data(), nullptr};

    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, logPath.c_str(),
                                     O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
    pid_t pid = 0;
    const int spawned = posix_spawn(&pid, exe.c_str(), &actions, nullptr, argv.data(), envp.data());
    posix_spawn_file_actions_destroy(&actions);
    ChildRun run;
    if (spawned != 0) {
        run.log = std::string("posix_spawn failed: ") + std::strerror(spawned);
        return run;
    }
    int status = 0;
    if (waitpid(pid, &status, 0) == pid && WIFEXITED(status))
        run.exitCode = WEXITSTATUS(status);
    run.log = readFile(logPath);
    return run;
}

class Determinism : public hatch::test::VulkanTest {};

} // namespace

// The child side: bakes on the GPU and writes the bytes. Skipped when not run as a child.
TEST_F(Determinism, ChildBake) {
    const char* out = std::getenv(kOutVariable);
    if (out == nullptr)
        GTEST_SKIP() << "runs only as the child of Determinism.ThreadCountsGiveIdenticalBakes";
    const std::optional<Tam> tam = hatch::test::bakeOnGpu(determinismSpec());
    ASSERT_TRUE(tam.has_value());
    std::ofstream file(out, std::ios::binary | std::ios::trunc);
    file << threadsHeader(std::getenv("LP_NUM_THREADS")) << serialize(*tam);
    ASSERT_TRUE(file.good()) << "cannot write " << out;
}

TEST_F(Determinism, ThreadCountsGiveIdenticalBakes) {
    const std::optional<Tam> cpu = hatch::test::bakeOnCpu(determinismSpec());
    ASSERT_TRUE(cpu.has_value());
    const std::string expected = serialize(*cpu);
    const std::string dir = hatch::test::scratchDir("bake_determinism");
    for (int threads : {1, 2, 4}) {
        SCOPED_TRACE("LP_NUM_THREADS=" + std::to_string(threads));
        const std::string out = dir + "/bake-" + std::to_string(threads) + ".bin";
        const ChildRun run = runChild(out, threads, out + ".log");
        ASSERT_EQ(run.exitCode, 0) << "child bake failed:\n" << run.log;
        const std::string bytes = readFile(out);
        const std::string header = threadsHeader(std::to_string(threads).c_str());
        ASSERT_TRUE(bytes.starts_with(header)) << "the child did not run with the thread count";
        const std::string body = bytes.substr(header.size());
        EXPECT_EQ(body.size(), expected.size());
        EXPECT_TRUE(body == expected) << "the GPU bake differs from the CPU bake";
    }
}
