// Text from the user (paths, flag values, file contents) made safe for a one-line message on a
// terminal: no raw binary, no terminal escapes, no NUL, and a bounded length.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace hatch::samples {

/// The longest quoted piece of user text in a message, and the longest message line.
inline constexpr size_t kMaxQuotedBytes = 200;
inline constexpr size_t kMaxMessageBytes = 1000;

/// `text` with every byte that is not printable ASCII or part of a valid, printable UTF-8
/// sequence (no C0 or C1 control, no DEL) written as \xHH, tab, CR and LF as \t \r \n, and
/// cut at a character boundary once about `maxBytes` bytes are written (an escape is not
/// split: at most 3 more), followed by "...(N bytes)" giving the original size when cut.
/// Backslashes stay as they are.
std::string escapedText(std::string_view text, size_t maxBytes = kMaxMessageBytes);

} // namespace hatch::samples
