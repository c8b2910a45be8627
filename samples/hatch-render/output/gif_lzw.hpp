// GIF's LZW compression of a frame's colour indices (GIF89a, appendix F).
#pragma once

#include <cstdint>
#include <span>
#include <vector>

namespace hatch::render_cli {

/// Appends the table-based image data of `indices` (8-bit indices): the minimum code size
/// (8), the variable-length LZW codes (9 to 12 bits, a clear code whenever the code table is
/// full) packed least significant bit first into data sub-blocks of at most 255 bytes, and
/// the block terminator.
void appendLzwImageData(std::vector<uint8_t>& out, std::span<const uint8_t> indices);

} // namespace hatch::render_cli
