// An animated GIF of RGB frames, written with OpenImageIO.
#pragma once

#include "hatch/bake/contact_sheet.hpp"
#include "hatch/result.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace hatch::render_cli {

/// Writes `frames` (all RGB and the same size) as one looping GIF at `framesPerSecond`,
/// atomically: into a temporary file beside `path`, renamed over it. On error nothing is left
/// at `path` or beside it.
Result<void> writeGif(const std::string& path, const std::vector<bake::Image8>& frames,
                      uint32_t framesPerSecond);

} // namespace hatch::render_cli
