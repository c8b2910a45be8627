// An animated GIF of RGB frames (GIF89a, encoded by the project: gif_palette, gif_lzw).
#pragma once

#include "hatch/bake/contact_sheet.hpp"
#include "hatch/result.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace hatch::render_cli {

/// The bytes of one looping GIF of `frames` (all RGB and the same size) at
/// `framesPerSecond`, encoded in memory; errors name `path`, where it is to be written.
Result<std::vector<uint8_t>> encodeGif(const std::string& path,
                                       const std::vector<bake::Image8>& frames,
                                       uint32_t framesPerSecond);

} // namespace hatch::render_cli
