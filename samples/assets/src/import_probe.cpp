// probeImport on fork, setrlimit and waitpid.
#include "import_probe.hpp"

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <new>
#include <string>
#include <thread>

#include <fcntl.h>
#include <poll.h>
#include <sys/resource.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <unistd.h>

#if defined(__SANITIZE_ADDRESS__)
#define HATCH_UNDER_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define HATCH_UNDER_ASAN 1
#endif
#endif

namespace hatch::assets {

namespace {

constexpr int kImported = 0;
constexpr int kFailed = 1;
constexpr int kOutOfMemory = 3;

[[noreturn]] void runChild(const std::function<bool()>& import, const ProbeLimits& limits) {
#ifndef HATCH_UNDER_ASAN // ASan reserves terabytes of address space for its shadow
    const rlimit memory{limits.addressSpaceBytes, limits.addressSpaceBytes};
    ::setrlimit(RLIMIT_AS, &memory);
#else
    (void)limits;
#endif
    const rlimit noCore{0, 0};
    ::setrlimit(RLIMIT_CORE, &noCore);
    // A crash must end the child by its signal, also where a sanitizer's handler would turn
    // it into an ordinary exit.
    for (int signal : {SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT})
        std::signal(signal, SIG_DFL);
    // Silent: what assimp's asserts or glibc's abort messages print goes nowhere (glibc
    // writes those to the terminal unless LIBC_FATAL_STDERR_ is set; setsid drops it).
    ::setsid();
    ::setenv("LIBC_FATAL_STDERR_", "1", 1);
    if (const int null = ::open("/dev/null", O_RDWR | O_CLOEXEC); null >= 0) {
        ::dup2(null, STDOUT_FILENO);
        ::dup2(null, STDERR_FILENO);
    }
    int code = kFailed;
    try {
        code = import() ? kImported : kFailed;
    } catch (const std::bad_alloc&) {
        code = kOutOfMemory;
    } catch (...) {
        code = kFailed;
    }
    ::_exit(code); // no atexit handlers, no stdio flush: the parent owns those
}

} // namespace

Result<void> probeImport(const std::function<bool()>& import, const ProbeLimits& limits) {
    const pid_t child = ::fork();
    if (child < 0)
        return makeError(std::string("cannot start the import check: ") + std::strerror(errno));
    if (child == 0)
        runChild(import, limits);

    const auto deadline = std::chrono::steady_clock::now() +
                          std::chrono::milliseconds(int64_t(limits.seconds * 1000));
    // A pidfd turns readable when the child ends: no polling delay on the common, quick path.
    const int pidfd = int(::syscall(SYS_pidfd_open, child, 0));
    int status = 0;
    auto pause = std::chrono::microseconds(200);
    for (;;) {
        const pid_t done = ::waitpid(child, &status, WNOHANG);
        if (done == child)
            break;
        if (done < 0 && errno != EINTR) {
            if (pidfd >= 0)
                ::close(pidfd);
            return makeError(std::string("the import check failed: ") + std::strerror(errno));
        }
        const auto left = deadline - std::chrono::steady_clock::now();
        if (left <= std::chrono::steady_clock::duration::zero()) {
            ::kill(child, SIGKILL);
            ::waitpid(child, &status, 0);
            if (pidfd >= 0)
                ::close(pidfd);
            return makeError("assimp's import took longer than " +
                             std::to_string(int(limits.seconds)) + " s");
        }
        if (pidfd >= 0) {
            pollfd wait{pidfd, POLLIN, 0};
            const auto ms = std::chrono::duration_cast<std::chrono::milliseconds>(left).count();
            ::poll(&wait, 1, int(std::clamp<int64_t>(ms, 1, 1000)));
        } else {
            std::this_thread::sleep_for(pause);
            pause = std::min(pause * 2, std::chrono::microseconds(20000));
        }
    }
    if (pidfd >= 0)
        ::close(pidfd);
    if (WIFSIGNALED(status))
        return makeError("assimp crashed on this file (signal " + std::to_string(WTERMSIG(status)) +
                         ")");
    if (WIFEXITED(status) && WEXITSTATUS(status) == kOutOfMemory)
        return makeError("assimp's import needs more than " +
                         std::to_string(limits.addressSpaceBytes >> 30) + " GiB");
    return {}; // imported, or failed with an error the program's own import will give
}

} // namespace hatch::assets
