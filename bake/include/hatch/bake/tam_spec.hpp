// TamSpec: every parameter of a Tonal Art Map bake (docs/baking.md).
//
// The same struct is what `hatch-bake` parses from flags, what the KTX2 file records in its
// key/value data (see spec_text.hpp) and what the bakers consume, so a TAM can always be
// re-baked from its file.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace hatch::bake {

/// How the per-column tone targets are derived.
enum class ToneCurve {
    Linear,   ///< darkness_i = (i+1)/(T+1)
    Gamma,    ///< darkness_i = 1 - (1 - (i+1)/(T+1))^(1/gamma): evenly spaced in display light
    Explicit, ///< `TamSpec::toneTargets` as given (strictly increasing, each in (0,1))
};

/// Stroke direction layers (docs/baking.md). Angles in degrees, 0 = along +x, counter-clockwise.
enum class HatchStyle {
    Parallel, ///< one layer at `baseAngle`
    Cross90,  ///< second layer at baseAngle + 90°
    Cross45,  ///< second layer at baseAngle + 45°
    Cross25,  ///< second layer at baseAngle + 25°
    Custom,   ///< `layerAngles` as given (1..8 layers)
    Stipple,  ///< round dots of diameter `strokeWidth`; orientation is irrelevant
};

/// What "tone of an image" means for the stop criterion and the report.
enum class ToneMeasure {
    Darkness,         ///< mean ink darkness, 0 white … 1 black (default)
    NonWhiteFraction, ///< the thesis's fraction of non-white pixels
};

struct TamSpec {
    // --- tones (columns) ---
    uint32_t toneCount = 16;
    ToneCurve toneCurve = ToneCurve::Gamma;
    double gamma = 2.2;
    std::vector<double> toneTargets; ///< only for ToneCurve::Explicit; size == toneCount

    // --- levels (rows) ---
    uint32_t finestSize = 256; ///< power of two, 16..1024
    uint32_t levelCount = 5;   ///< TAM levels finest…finest>>(levelCount-1); smaller mips
                               ///< down to 1×1 are box-filtered from the coarsest TAM level

    // --- strokes ---
    double strokeWidth = 1.5;   ///< pixels, identical at every level
    double lengthMin = 0.3;     ///< fraction of the image width
    double lengthMax = 1.0;     ///< fraction of the image width (at most 1)
    double jitterDegrees = 2.0; ///< uniform orientation perturbation ±jitter
    std::string strokeImage;    ///< grayscale stroke image (dark = ink); empty = built-in pen

    // --- style ---
    HatchStyle style = HatchStyle::Cross90;
    double baseAngle = 0.0;          ///< first layer direction, degrees
    std::vector<double> layerAngles; ///< only for HatchStyle::Custom
    /// Per-column bit mask of the layers a stroke may come from (bit k = layer k). Empty =
    /// the thesis schedule: first 7/16 of the columns layer 0 only, up to 11/16 the other
    /// layers in turn, the rest any layer with equal probability.
    std::vector<uint32_t> columnLayers;

    // --- search ---
    uint32_t candidates = 1000;        ///< candidates per step for the lightest tone
    uint32_t candidatesDark = 1000;    ///< for the darkest tone; linear in between (Praun: 100)
    double toneTolerance = 0.01;       ///< accepted |measured-target| for cells ≥ 64 px
    double coarseToneTolerance = 0.02; ///< for cells smaller than 64 px
    ToneMeasure toneMeasure = ToneMeasure::Darkness;
    uint64_t seed = 1;

    bool operator==(const TamSpec&) const = default;
};

/// Limits enforced by validate().
inline constexpr uint32_t kMaxToneCount = 64;
inline constexpr uint32_t kMinFinestSize = 16;
inline constexpr uint32_t kMaxFinestSize = 1024;
inline constexpr uint32_t kMinLevelSize = 8; ///< coarsest TAM level at least 8×8
inline constexpr uint32_t kMaxCandidates = 4096;
inline constexpr uint32_t kMaxLayers = 8;

/// Returns an empty string when the spec is bakeable, else a one-line description of the
/// first problem found (e.g. "finest size 100 is not a power of two").
std::string validate(const TamSpec& spec);

/// Darkness targets of the columns, lightest first (size toneCount).
std::vector<double> toneTargets(const TamSpec& spec);

/// Layer directions in degrees (size 1..kMaxLayers). Stipple has one layer.
std::vector<double> layerAngles(const TamSpec& spec);

/// Per-column layer masks (size toneCount): `columnLayers` if given, else the thesis schedule.
std::vector<uint32_t> columnLayerMasks(const TamSpec& spec);

/// Candidates per step for column `tone` (linear from `candidates` to `candidatesDark`).
uint32_t candidatesForTone(const TamSpec& spec, uint32_t tone);

/// Size in pixels of TAM level `level` (0 = coarsest … levelCount-1 = finest).
inline uint32_t levelSize(const TamSpec& spec, uint32_t level) {
    return spec.finestSize >> (spec.levelCount - 1 - level);
}

/// Mip count of the full chain finest…1×1.
uint32_t mipCount(const TamSpec& spec);

/// Tolerance that applies to a cell of `size` pixels.
inline double toleranceForSize(const TamSpec& spec, uint32_t size) {
    return size >= 64 ? spec.toneTolerance : spec.coarseToneTolerance;
}

const char* toString(ToneCurve v);
const char* toString(HatchStyle v);
const char* toString(ToneMeasure v);

} // namespace hatch::bake
