// The colour table and indices of one GIF frame: up to 256 colours for an RGB image.
#pragma once

#include "hatch/bake/contact_sheet.hpp"

#include <array>
#include <cstdint>
#include <vector>

namespace hatch::render_cli {

struct IndexedFrame {
    std::array<uint8_t, 256 * 3> palette{}; ///< RGB; entries past the used ones are black
    std::vector<uint8_t> indices;           ///< one per pixel, row-major
};

/// Colours are counted in bins of 6 bits a channel. With at most 256 bins in use each is one
/// entry, the mean of its pixels (so an image of at most 256 colours that no bin shares is
/// kept exactly; hatching is mostly ink, paper and their mixes: few bins); with more, median
/// cut over the bins, weighted by their pixels, makes 256 boxes, each entry its box's mean.
IndexedFrame indexFrame(const bake::Image8& rgb);

} // namespace hatch::render_cli
