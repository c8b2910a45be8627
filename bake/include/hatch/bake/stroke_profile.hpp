// Stroke profile: the darkness of ink across one stroke's footprint (length × width).
#pragma once

#include "hatch/result.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace hatch::bake {

/// Darkness samples (0 = no ink, 255 = full ink) over a stroke's footprint: `width` samples
/// along the stroke (u = 0 … 1 from tail to head), `height` across it (v = 0 … 1).
struct StrokeProfile {
    uint32_t width = 0;
    uint32_t height = 0;
    std::vector<uint8_t> darkness; ///< row-major, height rows of width samples
    bool operator==(const StrokeProfile&) const = default;
};

inline constexpr uint32_t kMaxProfileSide = 1024;

/// The built-in anti-aliasing-friendly pen stroke: full ink in the middle, a pressure taper
/// over the first and last sixth of the length, a slightly lighter rim across the width.
StrokeProfile builtinPenProfile();

/// A uniform profile (used for stippling dots).
StrokeProfile uniformProfile();

/// Loads a grayscale (or colour, converted to luminance) image: dark pixels are ink.
/// Errors: unreadable file, not an image, empty, larger than kMaxProfileSide, or no ink.
Result<StrokeProfile> loadStrokeProfile(const std::string& path);

} // namespace hatch::bake
