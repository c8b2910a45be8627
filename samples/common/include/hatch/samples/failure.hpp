// Failure: why a sample program stops early, with the exit code that goes with it.
#pragma once

#include <string>
#include <string_view>
#include <utility>

namespace hatch::samples {

/// Exit codes of the sample programs.
inline constexpr int kExitOk = 0;
inline constexpr int kExitRuntimeError = 1; ///< no device, bake, render, validation or write
inline constexpr int kExitBadInput = 2;     ///< flags, values, input files or output path

struct Failure {
    int exitCode = kExitBadInput;
    std::string message; ///< one line, without the "PROGRAM: error: " prefix
};

inline Failure badInput(std::string message) {
    return {kExitBadInput, std::move(message)};
}

inline Failure runtimeError(std::string message) {
    return {kExitRuntimeError, std::move(message)};
}

/// `text` in single quotes, for error messages: escaped and cut to kMaxQuotedBytes
/// (message_text.hpp).
std::string quoted(std::string_view text);

/// The exact match for a std::string, so an unqualified call does not pick std::quoted (ADL).
inline std::string quoted(const std::string& text) {
    return quoted(std::string_view(text));
}

} // namespace hatch::samples
