// reportFailure and runMain.
#include "hatch/samples/main_guard.hpp"

#include "hatch/samples/message_text.hpp"

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <exception>
#include <string>
#include <system_error>

#include <fcntl.h>
#include <unistd.h>

namespace hatch::samples {

int reportFailure(const char* program, const Failure& failure) {
    std::string message = failure.message;
    std::replace(message.begin(), message.end(), '\n', ' ');
    // Library messages quote paths and values as they are: escaped here, once for all.
    std::fprintf(stderr, "%s: error: %s\n", program, escapedText(message).c_str());
    return failure.exitCode;
}

namespace {

/// A closed standard output is bad input, found before any work: the first file the program
/// opened would otherwise become its standard output.
bool standardOutputIsOpen() {
    return ::fcntl(STDOUT_FILENO, F_GETFD) != -1;
}

/// After a successful run: the summary on standard output must have been written (a full
/// disk or /dev/full fails the run loudly, never silently).
int flushStandardOutput(const char* program, int exitCode) {
    errno = 0;
    const bool failed = std::fflush(stdout) != 0 || std::ferror(stdout);
    if (!failed || exitCode != kExitOk)
        return exitCode;
    const int error = errno ? errno : EIO;
    return reportFailure(program, runtimeError("cannot write to standard output: " +
                                               std::generic_category().message(error) +
                                               " (any output files were written)"));
}

} // namespace

int runMain(const char* program, int argc, char** argv,
            const std::function<int(const std::vector<std::string_view>& args)>& run) {
    if (!standardOutputIsOpen())
        return reportFailure(program, badInput("standard output is closed"));
    try {
        return flushStandardOutput(program,
                                   run(std::vector<std::string_view>(argv + 1, argv + argc)));
    } catch (const std::exception& e) {
        return reportFailure(program, runtimeError(std::string("internal error: ") + e.what()));
    } catch (...) {
        return reportFailure(program, runtimeError("internal error"));
    }
}

} // namespace hatch::samples
