// main's error reporting: "PROGRAM: error: MESSAGE" on stderr, and the exit code.
#pragma once

#include "hatch/samples/failure.hpp"

#include <functional>
#include <string_view>
#include <vector>

namespace hatch::samples {

/// Prints "PROGRAM: error: MESSAGE" on stderr (newlines in the message become spaces, other
/// control bytes and invalid UTF-8 are escaped, the line is cut to kMaxMessageBytes:
/// message_text.hpp) and returns the failure's exit code.
int reportFailure(const char* program, const Failure& failure);

/// Runs `run` on argv[1..argc); an escaping exception is reported as an internal error. A
/// closed standard output is refused first (exit 2); a run that succeeded but whose standard
/// output cannot be written (a full disk, /dev/full) exits 1 with an error line on stderr.
int runMain(const char* program, int argc, char** argv,
            const std::function<int(const std::vector<std::string_view>& args)>& run);

} // namespace hatch::samples
