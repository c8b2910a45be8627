// Quality metrics of a TAM (docs/quality.md). Darkness d = 1 - intensity/255 throughout.
#pragma once

#include "hatch/bake/tam.hpp"

#include <cstdint>
#include <span>

namespace hatch::bake {

/// Mean darkness of an image (0 = white paper … 1 = black); 0 for an empty image.
double meanDarkness(std::span<const uint8_t> img);

/// Fraction of pixels with intensity < 255 (the thesis's tone measure); 0 for an empty image.
double nonWhiteFraction(std::span<const uint8_t> img);

/// Coefficient of variation (stddev / mean) of local darkness after a wrap-around (toroidal)
/// separable Gaussian blur of `sigma` pixels (kernel radius ceil(3 sigma), at most 4·size,
/// normalised).
/// `img` is size×size row-major. Returns 0 when the mean darkness is 0, or when `img` does
/// not hold size×size pixels. sigma <= 0 means no blur.
double uniformityCv(std::span<const uint8_t> img, uint32_t size, double sigma);

/// Pearson correlation of the darkness of `coarse` (coarseSize²) with `fine` (fineSize²)
/// box-filtered down to coarseSize. fineSize must be a multiple of coarseSize. Returns 0 if
/// either image has zero variance or the sizes do not fit.
double levelCoherence(std::span<const uint8_t> coarse, uint32_t coarseSize,
                      std::span<const uint8_t> fine, uint32_t fineSize);

struct TamQuality {
    double maxErrorLarge = 0;      ///< max |measured - target| over cells >= 64 px
    double maxErrorSmall = 0;      ///< max |measured - target| over cells < 64 px
    double meanUniformityCv = 0;   ///< mean uniformityCv over the cells below
    uint32_t uniformityCells = 0;  ///< cells >= 64 px whose target darkness is < 0.5
    double meanLevelCoherence = 0; ///< mean over all adjacent level pairs of all tones
};

/// Measures a baked TAM. Tones are recomputed from the texels with spec.toneMeasure and
/// compared with the report's targets; uniformity uses sigma = size / 16.
TamQuality measureQuality(const Tam& tam);

} // namespace hatch::bake
