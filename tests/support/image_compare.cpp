#include "image_compare.hpp"

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string_view>

namespace hatch::test {
namespace {

void setError(std::string* error, std::string message) {
    if (error)
        *error = std::move(message);
}

int channelDiff(const RgbaImage& a, const RgbaImage& b, size_t pixel, int channel) {
    return std::abs(int(a.pixels[pixel * 4 + channel]) - int(b.pixels[pixel * 4 + channel]));
}

int colourDiff(const RgbaImage& a, const RgbaImage& b, size_t pixel) {
    return std::max(
        {channelDiff(a, b, pixel, 0), channelDiff(a, b, pixel, 1), channelDiff(a, b, pixel, 2)});
}

std::string pathIn(const std::string& dir, const std::string& file) {
    std::string path = dir;
    path += '/';
    path += file;
    return path;
}

} // namespace

double RgbaImage::darkness(uint32_t x, uint32_t y) const {
    const double luminance = 0.2126 * at(x, y, 0) + 0.7152 * at(x, y, 1) + 0.0722 * at(x, y, 2);
    return 1.0 - luminance / 255.0;
}

std::optional<RgbaImage> readPng(const std::string& path, std::string* error) {
    auto in = OIIO::ImageInput::open(path);
    if (!in) {
        setError(error, "cannot open " + path + ": " + OIIO::geterror());
        return std::nullopt;
    }
    const OIIO::ImageSpec& spec = in->spec();
    const int channels = spec.nchannels;
    std::vector<uint8_t> raw(size_t(spec.width) * spec.height * channels);
    if (channels < 1 || !in->read_image(0, 0, 0, channels, OIIO::TypeDesc::UINT8, raw.data())) {
        setError(error, "cannot read " + path + ": " + in->geterror());
        return std::nullopt;
    }
    RgbaImage image{uint32_t(spec.width), uint32_t(spec.height), {}};
    image.pixels.resize(size_t(image.width) * image.height * 4);
    for (size_t i = 0; i < size_t(image.width) * image.height; ++i) {
        const uint8_t* src = &raw[i * channels];
        uint8_t* dst = &image.pixels[i * 4];
        const bool grey = channels < 3;
        dst[0] = src[0];
        dst[1] = grey ? src[0] : src[1];
        dst[2] = grey ? src[0] : src[2];
        dst[3] = channels == 2 ? src[1] : (channels >= 4 ? src[3] : 255);
    }
    return image;
}

bool writePng(const RgbaImage& image, const std::string& path, std::string* error) {
    auto out = OIIO::ImageOutput::create(path);
    if (!out) {
        setError(error, "no PNG writer: " + OIIO::geterror());
        return false;
    }
    const OIIO::ImageSpec spec(int(image.width), int(image.height), 4, OIIO::TypeDesc::UINT8);
    if (!out->open(path, spec) || !out->write_image(OIIO::TypeDesc::UINT8, image.pixels.data()) ||
        !out->close()) {
        setError(error, "cannot write " + path + ": " + out->geterror());
        return false;
    }
    return true;
}

std::string Comparison::describe() const {
    if (!sizesMatch)
        return "image sizes differ";
    char text[160];
    std::snprintf(text, sizeof text, "%zu of %zu pixels (%.3f%%) over the tolerance, largest %d",
                  failingPixels, pixelCount, 100.0 * failingFraction(), largestDiff);
    return text;
}

Comparison compareImages(const RgbaImage& expected, const RgbaImage& actual,
                         const Tolerance& tolerance) {
    Comparison c;
    c.sizesMatch = expected.width == actual.width && expected.height == actual.height &&
                   expected.pixels.size() == actual.pixels.size();
    if (!c.sizesMatch)
        return c;
    c.pixelCount = size_t(expected.width) * expected.height;
    for (size_t i = 0; i < c.pixelCount; ++i) {
        const int diff = colourDiff(expected, actual, i);
        c.largestDiff = std::max(c.largestDiff, diff);
        c.failingPixels += diff > tolerance.maxChannelDiff;
    }
    c.passed = c.failingFraction() <= tolerance.maxFailingFraction;
    return c;
}

RgbaImage diffImage(const RgbaImage& expected, const RgbaImage& actual, const Tolerance& tolerance,
                    int gain) {
    RgbaImage out{actual.width, actual.height, std::vector<uint8_t>(actual.pixels.size())};
    for (size_t i = 0; i < out.pixels.size() / 4; ++i) {
        uint8_t* px = &out.pixels[i * 4];
        if (colourDiff(expected, actual, i) > tolerance.maxChannelDiff) {
            px[0] = 255, px[1] = 0, px[2] = 0;
        } else {
            for (int ch = 0; ch < 3; ++ch)
                px[ch] = uint8_t(std::min(255, channelDiff(expected, actual, i, ch) * gain));
        }
        px[3] = 255;
    }
    return out;
}

bool updatingGoldens() {
    const char* value = std::getenv("HATCH_UPDATE_GOLDEN");
    return value && std::string_view(value) == "1";
}

std::optional<std::string> checkGolden(const std::string& name, const RgbaImage& actual,
                                       const std::string& goldenDir, const std::string& failureDir,
                                       const Tolerance& tolerance, bool update) {
    const std::string goldenPath = pathIn(goldenDir, name + ".png");
    std::string error;
    if (update) {
        std::filesystem::create_directories(goldenDir);
        if (!writePng(actual, goldenPath, &error))
            return error;
        std::printf("wrote golden %s\n", goldenPath.c_str());
        return std::nullopt;
    }
    const std::optional<RgbaImage> golden = readPng(goldenPath, &error);
    Comparison comparison;
    if (golden) {
        comparison = compareImages(*golden, actual, tolerance);
        if (comparison.passed)
            return std::nullopt;
    }
    std::filesystem::create_directories(failureDir);
    const std::string actualPath = pathIn(failureDir, name + "-actual.png");
    const std::string diffPath = pathIn(failureDir, name + "-diff.png");
    std::string message = name + ": ";
    message += golden ? comparison.describe() : error + " (set HATCH_UPDATE_GOLDEN=1 to create it)";
    if (writePng(actual, actualPath, &error)) {
        message += "\n  actual: ";
        message += actualPath;
    }
    if (golden && comparison.sizesMatch &&
        writePng(diffImage(*golden, actual, tolerance), diffPath, &error)) {
        message += "\n  diff:   ";
        message += diffPath;
    }
    return message;
}

} // namespace hatch::test
