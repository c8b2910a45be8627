// RenderFailure: why hatch-render stops early, with the exit code that goes with it.
#pragma once

#include <string>
#include <string_view>
#include <utility>

namespace hatch::render_cli {

/// Exit codes of hatch-render.
inline constexpr int kExitOk = 0;
inline constexpr int kExitRuntimeError = 1; ///< no device, bake, render, validation or write
inline constexpr int kExitBadInput = 2;     ///< flags, values, --tam file or output path

struct RenderFailure {
    int exitCode = kExitBadInput;
    std::string message; ///< one line, without the "hatch-render: error: " prefix
};

inline RenderFailure badInput(std::string message) {
    return {kExitBadInput, std::move(message)};
}

inline RenderFailure runtimeError(std::string message) {
    return {kExitRuntimeError, std::move(message)};
}

/// `text` in single quotes, for error messages.
inline std::string inQuotes(std::string_view text) {
    // Built by appending: GCC 12 warns falsely (-Wrestrict, PR 105651) on "'" + string at -O3.
    std::string out;
    out.reserve(text.size() + 2);
    out.push_back('\'');
    out.append(text);
    out.push_back('\'');
    return out;
}

} // namespace hatch::render_cli
