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

/// Writes `bytes` to an unpredictable temporary file in the same directory (O_EXCL |
/// O_NOFOLLOW, see file_set.hpp), then renames it over `path`. The directory must exist. On
/// failure the temporary file is removed and the error names the path and the reason. Not
/// fsync'ed: atomic against readers and crashes of this process, not power loss.
Result<void> writeFileAtomically(const std::string& path, std::span<const uint8_t> bytes);

/// The same for text.
Result<void> writeFileAtomically(const std::string& path, std::string_view text);

/// The size of a regular file of at most `maxBytes` bytes, for readers that open the file by
/// name themselves (image and model libraries): a FIFO, a device, a socket or a directory is
/// an error, found without opening it for reading, and so is a larger file.
Result<uint64_t> regularFileSize(const std::string& path, uint64_t maxBytes);

/// What readFile reads at most unless told otherwise.
inline constexpr uint64_t kDefaultMaxReadBytes = uint64_t(1) << 30;

/// The whole content of a regular file of at most `maxBytes` bytes. A FIFO, a device, a
/// socket or a directory is refused without reading (a FIFO is not waited on), and so is a
/// larger file, before any byte is read.
Result<std::vector<uint8_t>> readFile(const std::string& path,
                                      uint64_t maxBytes = kDefaultMaxReadBytes);

} // namespace hatch::bake
