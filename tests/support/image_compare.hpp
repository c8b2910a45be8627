// Images for rendering tests: RGBA8 images, PNG reading and writing (OpenImageIO), a
// tolerance-based comparison and golden-image checks with -actual/-diff output (docs/testing.md).
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace hatch::test {

/// An 8-bit RGBA image, row-major, 4 bytes per pixel (the layout Offscreen::render returns).
struct RgbaImage {
    uint32_t width = 0;
    uint32_t height = 0;
    std::vector<uint8_t> pixels;

    uint8_t at(uint32_t x, uint32_t y, uint32_t channel) const {
        return pixels[(size_t(y) * width + x) * 4 + channel];
    }
    /// Darkness of the pixel, 1 - luminance (Rec. 709 weights of the 8-bit values), 0…1.
    double darkness(uint32_t x, uint32_t y) const;
};

/// Reads a PNG (any channel count: grey is replicated, a missing alpha is opaque). On failure
/// returns nullopt and sets `error`.
std::optional<RgbaImage> readPng(const std::string& path, std::string* error = nullptr);
/// Writes an RGBA PNG. Returns false and sets `error` on failure.
bool writePng(const RgbaImage& image, const std::string& path, std::string* error = nullptr);

/// A pixel fails when any of its R, G, B channels differs by more than `maxChannelDiff`
/// (0…255); an image passes when at most `maxFailingFraction` of its pixels fail.
struct Tolerance {
    int maxChannelDiff = 8;
    double maxFailingFraction = 0.005;
};

struct Comparison {
    bool sizesMatch = false;
    size_t failingPixels = 0;
    size_t pixelCount = 0;
    int largestDiff = 0; ///< largest channel difference anywhere
    bool passed = false;

    double failingFraction() const {
        return pixelCount ? double(failingPixels) / double(pixelCount) : 1.0;
    }
    std::string describe() const; ///< one line for test output
};

Comparison compareImages(const RgbaImage& expected, const RgbaImage& actual,
                         const Tolerance& tolerance);

/// |expected − actual| per channel times `gain` (clamped), pixels over the tolerance marked
/// in pure red; opaque. Sizes must match.
RgbaImage diffImage(const RgbaImage& expected, const RgbaImage& actual, const Tolerance& tolerance,
                    int gain = 8);

/// True when HATCH_UPDATE_GOLDEN=1 is set in the environment.
bool updatingGoldens();

/// Compares `actual` with the golden PNG `goldenDir/name.png`. On a mismatch (or a missing
/// golden) writes name-actual.png and name-diff.png into `failureDir` and returns a message
/// with their paths; on success returns nullopt. With HATCH_UPDATE_GOLDEN=1 writes the golden
/// instead, prints its path and returns nullopt (or a message if writing failed). `update`
/// defaults to updatingGoldens().
std::optional<std::string> checkGolden(const std::string& name, const RgbaImage& actual,
                                       const std::string& goldenDir, const std::string& failureDir,
                                       const Tolerance& tolerance, bool update = updatingGoldens());

} // namespace hatch::test
