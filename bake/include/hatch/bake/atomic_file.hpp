// Whole-file I/O for bake outputs: writes replace the target atomically, so a reader (or a
// crash) never sees a half-written KTX2 or PNG.
#pragma once

#include "hatch/result.hpp"

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace hatch::bake {

/// Writes `bytes` to "<path>.tmp-<pid>-<counter>" in the same directory, then renames it over
/// `path`. On failure the temporary file is removed and the error names the path and the
/// reason. Not fsync'ed: atomic against readers and crashes of this process, not power loss.
Result<void> writeFileAtomically(const std::string& path, std::span<const uint8_t> bytes);

/// The same for text.
Result<void> writeFileAtomically(const std::string& path, std::string_view text);

/// The whole content of a file.
Result<std::vector<uint8_t>> readFile(const std::string& path);

} // namespace hatch::bake
