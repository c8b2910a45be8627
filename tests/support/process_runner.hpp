// For end-to-end tests of the command-line programs: runs a built binary as a child process
// and captures its exit code, stdout and stderr; small text and file helpers for the checks.
#pragma once

#include <cstdint>
#include <set>
#include <string>
#include <vector>

namespace hatch::test {

struct RunResult {
    int exitCode = -1; ///< 128 + signal when killed
    std::string out;
    std::string err;
    bool timedOut = false; ///< killed (SIGKILL) after RunOptions::timeoutSeconds
};

/// Where the child's standard output goes.
enum class StdoutMode { Pipe, Closed, DevFull };

struct RunOptions {
    double timeoutSeconds = 600; ///< then the child is killed and the run fails the test
    StdoutMode stdoutMode = StdoutMode::Pipe;
};

/// Runs the program at `path` with `args` (argv[0] is `path`), in the test's environment
/// (VK_ICD_FILENAMES from ctest), and waits for it. stdout and stderr are read separately and
/// concurrently, so neither pipe can fill up and stall the child. A failure to start it is a
/// test failure, and leaves exitCode at -1.
RunResult runProgram(const std::string& path, const std::vector<std::string>& args,
                     const RunOptions& options = {});

/// The hatch-render of this build tree.
std::string hatchRenderBinary();
/// Runs it with `args` (in the test's environment).
RunResult runHatchRender(const std::vector<std::string>& args, const RunOptions& options = {});

/// Checks a run that must reject its input: exit code 2, nothing on stdout, and exactly one
/// stderr line, "PROGRAM: error: …", that contains `messagePart`.
void expectBadInput(const RunResult& run, const std::string& program,
                    const std::string& messagePart);

/// `text` split at '\n'; a final newline does not add an empty line.
std::vector<std::string> lines(const std::string& text);
bool contains(const std::string& text, const std::string& part);
/// The names of the entries of the folder `dir`.
std::set<std::string> entriesOf(const std::string& dir);
/// The file's bytes; a read failure is a test failure, and returns nothing.
std::vector<uint8_t> fileBytes(const std::string& path);
void writeText(const std::string& path, const std::string& text);

} // namespace hatch::test
