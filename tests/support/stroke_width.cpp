#include "stroke_width.hpp"

#include <algorithm>
#include <vector>

namespace hatch::test {

StrokeWidth measureStrokeWidth(const RgbaImage& image, StrokeDirection strokes, PixelRect region) {
    const uint32_t x0 = std::min(region.x, image.width);
    const uint32_t y0 = std::min(region.y, image.height);
    const uint32_t w = std::min(region.width, image.width - x0);
    const uint32_t h = std::min(region.height, image.height - y0);
    StrokeWidth result;
    if (w == 0 || h == 0)
        return result;

    std::vector<double> darkness(size_t(w) * h);
    double sum = 0;
    for (uint32_t y = 0; y < h; ++y)
        for (uint32_t x = 0; x < w; ++x)
            sum += darkness[size_t(y) * w + x] = image.darkness(x0 + x, y0 + y);
    result.threshold = sum / double(darkness.size());

    // Scan lines perpendicular to the strokes: down each column for horizontal strokes.
    const bool downColumns = strokes == StrokeDirection::Horizontal;
    const uint32_t lines = downColumns ? w : h;
    const uint32_t length = downColumns ? h : w;
    size_t inkPixels = 0;
    for (uint32_t line = 0; line < lines; ++line) {
        auto ink = [&](uint32_t i) {
            const size_t index = downColumns ? size_t(i) * w + line : size_t(line) * w + i;
            return darkness[index] > result.threshold;
        };
        uint32_t i = 0;
        while (i < length) {
            if (!ink(i)) {
                ++i;
                continue;
            }
            const uint32_t start = i;
            while (i < length && ink(i))
                ++i;
            if (start > 0 && i < length) { // complete: paper on both sides
                inkPixels += i - start;
                ++result.runs;
            }
        }
    }
    if (result.runs > 0)
        result.meanWidth = double(inkPixels) / double(result.runs);
    return result;
}

} // namespace hatch::test
