// On-screen stroke width of a hatched image (docs/quality.md: the width must stay nearly constant
// over a wide zoom range with a TAM, and does not with a plain mipmapped texture).
//
// The measure: threshold the region at its mean darkness (ink = darker than the mean), then
// scan it perpendicular to the strokes and take the mean length of the ink runs, in pixels.
// Why this and not, say, the half-width of the autocorrelation:
//  - it is literally "how many pixels across is a stroke", and at a mid tone, where ink and
//    paper are both present, the mean threshold cuts each anti-aliased stroke edge near half
//    its contrast, so a run is the stroke's width at half maximum;
//  - the threshold follows the image, so a greyer (blurred) rendering still splits into ink
//    and paper, and the measure reports how wide its dark features are, not how dark;
//  - it averages thousands of runs, so the one-pixel quantisation of each run averages out;
//  - the autocorrelation of hatching mixes the stroke width with the stroke spacing (at mid
//    tones neighbouring strokes are a width or two apart and correlate), which makes its
//    half-width depend on the tone as well as on the width.
// Runs that touch the region's border are left out: their true length is unknown. Strokes
// that overlap count as one wider run; at one fixed tone that happens equally at every zoom.
// A stroke thinner than a pixel cannot measure below one pixel: the measure saturates there.
#pragma once

#include "image_compare.hpp"

#include <cstddef>
#include <cstdint>

namespace hatch::test {

/// Direction of the strokes on screen: along image rows (runs are measured down the
/// columns) or along image columns (runs measured along the rows).
enum class StrokeDirection { Horizontal, Vertical };

/// A rectangle of pixels: [x, x + width) × [y, y + height).
struct PixelRect {
    uint32_t x = 0;
    uint32_t y = 0;
    uint32_t width = 0;
    uint32_t height = 0;
};

struct StrokeWidth {
    double meanWidth = 0; ///< pixels; 0 when no complete run was found
    size_t runs = 0;      ///< complete ink runs measured
    double threshold = 0; ///< the mean darkness of the region
};

/// Measures the stroke width in `region` (clamped to the image) of `image`.
StrokeWidth measureStrokeWidth(const RgbaImage& image, StrokeDirection strokes, PixelRect region);

} // namespace hatch::test
