// CliFailure: why hatch-bake stops early, with the exit code that goes with it.
#pragma once

#include <string>
#include <utility>

namespace hatch::cli {

/// Exit codes of hatch-bake.
inline constexpr int kExitOk = 0;
inline constexpr int kExitRuntimeError = 1; ///< no device, bake or write failure
inline constexpr int kExitBadInput = 2;     ///< flags, spec, stroke image or output path

struct CliFailure {
    int exitCode = kExitBadInput;
    std::string message; ///< one line, without the "hatch-bake: error: " prefix
};

inline CliFailure badInput(std::string message) {
    return {kExitBadInput, std::move(message)};
}

inline CliFailure runtimeError(std::string message) {
    return {kExitRuntimeError, std::move(message)};
}

} // namespace hatch::cli
