// Images for the hatch-viewer tests: 8-bit RGB pictures read from the viewer's screenshots
// (PNG, OpenImageIO) and the statistics the tests check them with.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace hatch::test {

/// An 8-bit RGB image, row-major from the top, 3 bytes a pixel.
struct Rgb8 {
    uint32_t width = 0, height = 0;
    std::vector<uint8_t> pixels; ///< 3 bytes a pixel
    const uint8_t* at(uint32_t x, uint32_t y) const { return &pixels[(size_t(y) * width + x) * 3]; }
};

/// A rectangle of pixels: columns x0 ≤ x < x1, rows y0 ≤ y < y1.
struct PixelRect {
    uint32_t x0 = 0, y0 = 0, x1 = 0, y1 = 0;
};

/// Reads an image file's first three channels as RGB8; a file that cannot be opened or read
/// is a test failure (ADD_FAILURE, naming the file) and gives an empty image.
Rgb8 readRgb(const std::string& path);

/// Reads an image file like readRgb, but quietly: nothing while the file is missing or cannot
/// be read whole (still being written).
std::optional<Rgb8> tryReadRgb(const std::string& path);

/// The rectangle (x0, y0, w, h) of `image` as a picture of its own; it must lie inside.
Rgb8 crop(const Rgb8& image, uint32_t x0, uint32_t y0, uint32_t w, uint32_t h);

/// The fraction of the pixels with a channel that differs by more than `threshold` (0…255)
/// between `a` and `b`. Images of different sizes, or empty ones, are a test failure
/// (ADD_FAILURE) and give 1.
double changedFraction(const Rgb8& a, const Rgb8& b, int threshold = 48);
/// changedFraction over the pixels of `rect` only (fraction of the rectangle's pixels).
double changedFraction(const Rgb8& a, const Rgb8& b, PixelRect rect, int threshold = 48);

/// The fraction of dark pixels (ink): every channel below 100.
double inkOf(const Rgb8& image);

/// Local contrast: the mean absolute difference of horizontally adjacent pixels (green
/// channel) over `rect`, 0…255. Strokes make it high; a continuous tone keeps it low.
double contrastOf(const Rgb8& image, PixelRect rect);
/// contrastOf over the whole image.
double contrastOf(const Rgb8& image);

} // namespace hatch::test
