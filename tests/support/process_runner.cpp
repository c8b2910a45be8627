#include "process_runner.hpp"

#include "hatch/bake/atomic_file.hpp"

#include <cstdlib>
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>

#include <fcntl.h>
#include <poll.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

extern char** environ;

namespace hatch::test {

namespace {

/// Reads both pipes to their end without letting either fill up; kills the child at the
/// deadline. A negative descriptor is skipped.
void drain(int outFd, int errFd, pid_t child, double timeoutSeconds, RunResult& result) {
    pollfd fds[2] = {{outFd, POLLIN, 0}, {errFd, POLLIN, 0}};
    std::string* sinks[2] = {&result.out, &result.err};
    int open = (outFd >= 0) + (errFd >= 0);
    const auto deadline = std::chrono::steady_clock::now() +
                          std::chrono::milliseconds(int64_t(timeoutSeconds * 1000));
    while (open > 0) {
        const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
                              deadline - std::chrono::steady_clock::now())
                              .count();
        if (left <= 0) {
            ::kill(child, SIGKILL);
            result.timedOut = true;
            for (pollfd& fd : fds)
                if (fd.fd >= 0)
                    ::close(fd.fd);
            break;
        }
        if (::poll(fds, 2, int(std::min<int64_t>(left, 1000))) < 0)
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

} // namespace

RunResult runProgram(const std::string& path, const std::vector<std::string>& args,
                     const RunOptions& options) {
    RunResult result;
    int outPipe[2];
    int errPipe[2];
    if (::pipe2(outPipe, O_CLOEXEC) != 0 || ::pipe2(errPipe, O_CLOEXEC) != 0) {
        ADD_FAILURE() << "pipe2 failed";
        return result;
    }
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    switch (options.stdoutMode) {
    case StdoutMode::Pipe:
        posix_spawn_file_actions_adddup2(&actions, outPipe[1], STDOUT_FILENO);
        break;
    case StdoutMode::Closed:
        posix_spawn_file_actions_addclose(&actions, STDOUT_FILENO);
        break;
    case StdoutMode::DevFull:
        posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/full", O_WRONLY, 0);
        break;
    }
    posix_spawn_file_actions_adddup2(&actions, errPipe[1], STDERR_FILENO);

    std::vector<std::string> storage = {path};
    storage.insert(storage.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (std::string& arg : storage)
        argv.push_back(arg.data());
    argv.push_back(nullptr);

    pid_t pid = 0;
    const int spawned = posix_spawn(&pid, path.c_str(), &actions, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    ::close(outPipe[1]);
    ::close(errPipe[1]);
    if (spawned != 0) {
        ::close(outPipe[0]);
        ::close(errPipe[0]);
        ADD_FAILURE() << "cannot start " << path;
        return result;
    }
    drain(outPipe[0], errPipe[0], pid, options.timeoutSeconds, result);
    int status = 0;
    ::waitpid(pid, &status, 0);
    result.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    EXPECT_FALSE(result.timedOut) << path << " ran longer than " << options.timeoutSeconds
                                  << " s and was killed";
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

std::set<std::string> entriesOf(const std::string& dir) {
    std::set<std::string> names;
    for (const auto& entry : std::filesystem::directory_iterator(dir))
        names.insert(entry.path().filename().string());
    return names;
}

std::vector<uint8_t> fileBytes(const std::string& path) {
    auto bytes = bake::readFile(path);
    EXPECT_TRUE(bytes.ok()) << bytes.error().message;
    return bytes.ok() ? *bytes : std::vector<uint8_t>{};
}

void writeText(const std::string& path, const std::string& text) {
    std::ofstream(path, std::ios::binary) << text;
}

std::string hatchRenderBinary() {
    return HATCH_BINARY_DIR "/samples/hatch-render/hatch-render";
}

RunResult runHatchRender(const std::vector<std::string>& args, const RunOptions& options) {
    // Hermetic runs: no TAM cache shared between tests (or with the user's), unless a test
    // sets one on purpose.
    ::setenv("HATCH_CACHE_DIR", "off", 0);
    return runProgram(hatchRenderBinary(), args, options);
}

void expectBadInput(const RunResult& run, const std::string& program,
                    const std::string& messagePart) {
    EXPECT_EQ(run.exitCode, 2);
    const std::vector<std::string> errLines = lines(run.err);
    ASSERT_EQ(errLines.size(), 1u) << run.err;
    EXPECT_TRUE(errLines[0].starts_with(program + ": error: ")) << errLines[0];
    EXPECT_TRUE(contains(errLines[0], messagePart)) << errLines[0];
    EXPECT_EQ(run.out, "");
}

} // namespace hatch::test
