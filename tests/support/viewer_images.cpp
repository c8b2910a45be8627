#include "viewer_images.hpp"

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>

namespace hatch::test {
namespace {

/// Reads `path` as RGB8; on failure returns nothing and, when given, sets `error`.
std::optional<Rgb8> read(const std::string& path, std::string* error) {
    auto in = OIIO::ImageInput::open(path);
    if (!in) {
        const std::string why = OIIO::geterror();
        if (error)
            *error = "cannot open " + path + ": " + why;
        return std::nullopt;
    }
    Rgb8 image;
    image.width = uint32_t(in->spec().width);
    image.height = uint32_t(in->spec().height);
    image.pixels.resize(size_t(image.width) * image.height * 3);
    if (!in->read_image(0, 0, 0, 3, OIIO::TypeDesc::UINT8, image.pixels.data())) {
        const std::string why = in->geterror();
        if (error)
            *error = "cannot read " + path + ": " + why;
        return std::nullopt;
    }
    return image;
}

/// Whether the pixels `p` and `q` differ by more than `threshold` in a channel.
bool differs(const uint8_t* p, const uint8_t* q, int threshold) {
    for (int c = 0; c < 3; ++c)
        if (std::abs(int(p[c]) - int(q[c])) > threshold)
            return true;
    return false;
}

/// Whether `a` and `b` can be compared: equal sizes, not empty (else a test failure).
bool comparable(const Rgb8& a, const Rgb8& b) {
    if (a.pixels.size() != b.pixels.size() || a.pixels.empty()) {
        ADD_FAILURE() << "images of different sizes or empty";
        return false;
    }
    return true;
}

} // namespace

Rgb8 readRgb(const std::string& path) {
    std::string error;
    std::optional<Rgb8> image = read(path, &error);
    if (!image) {
        ADD_FAILURE() << error;
        return {};
    }
    return std::move(*image);
}

std::optional<Rgb8> tryReadRgb(const std::string& path) {
    std::error_code ec;
    if (!std::filesystem::exists(path, ec))
        return std::nullopt;
    return read(path, nullptr);
}

Rgb8 crop(const Rgb8& image, uint32_t x0, uint32_t y0, uint32_t w, uint32_t h) {
    Rgb8 out;
    out.width = w;
    out.height = h;
    out.pixels.reserve(size_t(w) * h * 3);
    for (uint32_t y = y0; y < y0 + h; ++y)
        for (uint32_t x = x0; x < x0 + w; ++x)
            out.pixels.insert(out.pixels.end(), image.at(x, y), image.at(x, y) + 3);
    return out;
}

double changedFraction(const Rgb8& a, const Rgb8& b, int threshold) {
    if (!comparable(a, b))
        return 1;
    size_t changed = 0;
    for (size_t i = 0; i < a.pixels.size(); i += 3)
        if (differs(&a.pixels[i], &b.pixels[i], threshold))
            ++changed;
    return double(changed) / double(a.pixels.size() / 3);
}

double changedFraction(const Rgb8& a, const Rgb8& b, PixelRect rect, int threshold) {
    if (!comparable(a, b))
        return 1;
    size_t changed = 0, count = 0;
    for (uint32_t y = rect.y0; y < rect.y1; ++y)
        for (uint32_t x = rect.x0; x < rect.x1; ++x, ++count)
            if (differs(a.at(x, y), b.at(x, y), threshold))
                ++changed;
    return double(changed) / double(std::max<size_t>(count, 1));
}

double inkOf(const Rgb8& image) {
    size_t ink = 0;
    for (size_t i = 0; i < image.pixels.size(); i += 3)
        if (std::max({image.pixels[i], image.pixels[i + 1], image.pixels[i + 2]}) < 100)
            ++ink;
    return double(ink) / double(std::max<size_t>(image.pixels.size() / 3, 1));
}

double contrastOf(const Rgb8& image, PixelRect rect) {
    double sum = 0;
    size_t count = 0;
    for (uint32_t y = rect.y0; y < rect.y1; ++y)
        for (uint32_t x = rect.x0; x + 1 < rect.x1; ++x, ++count)
            sum += std::abs(int(image.at(x, y)[1]) - int(image.at(x + 1, y)[1]));
    return sum / double(std::max<size_t>(count, 1));
}

double contrastOf(const Rgb8& image) {
    return contrastOf(image, {0, 0, image.width, image.height});
}

} // namespace hatch::test
