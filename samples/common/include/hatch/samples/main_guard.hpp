// main's error reporting: "PROGRAM: error: MESSAGE" on stderr, and the exit code.
#pragma once

#include "hatch/samples/failure.hpp"

#include <functional>
#include <string_view>
#include <vector>

namespace hatch::samples {

/// Prints "PROGRAM: error: MESSAGE" (newlines in the message become spaces) on stderr and
/// returns the failure's exit code.
int reportFailure(const char* program, const Failure& failure);

/// Runs `run` on argv[1..argc); an escaping exception is reported as an internal error.
int runMain(const char* program, int argc, char** argv,
            const std::function<int(const std::vector<std::string_view>& args)>& run);

} // namespace hatch::samples
