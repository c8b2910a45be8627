// loadStrokeProfile: a user's stroke image (dark = ink) read with OpenImageIO.
#include "hatch/bake/stroke_profile.hpp"

#include "hatch/bake/atomic_file.hpp"
#include "hatch/bake/png_read.hpp"

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <exception>
#include <vector>

namespace hatch::bake {
namespace {

constexpr int kMaxChannels = 16;
/// More than any kMaxProfileSide² image needs, even uncompressed with 16 float channels.
constexpr uint64_t kMaxProfileFileBytes = uint64_t(64) << 20;

std::string oneLine(std::string text) {
    std::replace(text.begin(), text.end(), '\n', ' ');
    std::replace(text.begin(), text.end(), '\r', ' ');
    const auto begin = text.find_first_not_of(' ');
    const auto end = text.find_last_not_of(' ');
    if (begin == std::string::npos)
        return "unknown error";
    return text.substr(begin, end - begin + 1);
}

Error profileError(const std::string& path, const std::string& why) {
    return makeError("stroke image '" + path + "': " + why);
}

/// Which channels hold colour and which (if any) alpha.
struct ChannelRoles {
    std::vector<int> colour; ///< 3+ = RGB from the first three, 1-2 = grey, 0 = ink only
    int alpha = -1;
};

ChannelRoles channelRoles(const OIIO::ImageSpec& spec) {
    ChannelRoles roles;
    roles.alpha =
        spec.alpha_channel >= 0 && spec.alpha_channel < spec.nchannels ? spec.alpha_channel : -1;
    for (int c = 0; c < spec.nchannels; ++c)
        if (c != roles.alpha)
            roles.colour.push_back(c);
    return roles;
}

/// Ink in 0…1 of one pixel: (1 - luminance) * alpha, NaN and out-of-range values clamped.
double inkOf(const float* px, const ChannelRoles& roles) {
    double luminance = 0;
    if (roles.colour.size() >= 3)
        luminance = 0.2126 * px[roles.colour[0]] + 0.7152 * px[roles.colour[1]] +
                    0.0722 * px[roles.colour[2]];
    else if (!roles.colour.empty())
        luminance = px[roles.colour[0]];
    const double alpha = roles.alpha >= 0 ? std::clamp(double(px[roles.alpha]), 0.0, 1.0) : 1.0;
    const double ink = (1.0 - std::clamp(luminance, 0.0, 1.0)) * alpha;
    return ink > 0 ? std::min(ink, 1.0) : 0.0; // also maps NaN to 0
}

/// The ink of every pixel, from samples in 0..1, and the check that there is some.
Result<StrokeProfile> profileFrom(const std::string& path, uint32_t width, uint32_t height,
                                  const std::vector<float>& pixels, const ChannelRoles& roles,
                                  size_t channels) {
    StrokeProfile profile{width, height, std::vector<uint8_t>(size_t(width) * height)};
    bool anyInk = false;
    for (size_t i = 0; i < profile.darkness.size(); ++i) {
        const auto d =
            static_cast<uint8_t>(std::lround(255.0 * inkOf(&pixels[i * channels], roles)));
        profile.darkness[i] = d;
        anyInk = anyInk || d > 0;
    }
    if (!anyInk)
        return profileError(path, "the image has no ink (every pixel is white or transparent)");
    return profile;
}

/// A PNG through libpng (decodePng), which reports errors to us instead of stderr.
Result<StrokeProfile> readPngProfile(const std::string& path, std::span<const uint8_t> bytes) {
    bool refused = false;
    const auto check = [&](uint32_t width, uint32_t height, uint32_t) -> Result<void> {
        refused = width > kMaxProfileSide || height > kMaxProfileSide;
        if (refused)
            return profileError(path, std::to_string(width) + "x" + std::to_string(height) +
                                          " is larger than " + std::to_string(kMaxProfileSide) +
                                          "x" + std::to_string(kMaxProfileSide));
        return {};
    };
    auto png = decodePng(bytes, check, false);
    if (!png && refused)
        return png.error();
    if (!png)
        return profileError(path, "cannot read pixels: " + png.error().message);
    const size_t channels = png->channels;
    const size_t count = size_t(png->width) * png->height * channels;
    std::vector<float> pixels(count);
    const bool wide = png->bitDepth == 16;
    for (size_t i = 0; i < count; ++i) {
        uint16_t wideSample = 0;
        if (wide)
            std::memcpy(&wideSample, &png->samples[i * 2], 2);
        pixels[i] = wide ? float(wideSample) / 65535.0f : float(png->samples[i]) / 255.0f;
    }
    ChannelRoles roles;
    roles.alpha = png->alphaChannel;
    for (int c = 0; c < int(channels); ++c)
        if (c != roles.alpha)
            roles.colour.push_back(c);
    return profileFrom(path, png->width, png->height, pixels, roles, channels);
}

Result<StrokeProfile> readProfile(const std::string& path) {
    // Checked before any decoder opens it: a FIFO would block it, /dev/zero feed it forever.
    auto bytes = readFile(path, kMaxProfileFileBytes);
    if (!bytes) {
        // readFile says "cannot read 'PATH': WHY"; profileError names the path already.
        const std::string& message = bytes.error().message;
        const size_t why = message.find("': ");
        return profileError(
            path, "cannot open: " + (why == std::string::npos ? message : message.substr(why + 3)));
    }
    if (isPng(*bytes))
        return readPngProfile(path, *bytes);
    OIIO::ImageSpec config;
    config.attribute("oiio:UnassociatedAlpha", 1); // colour as stored, not premultiplied
    auto in = OIIO::ImageInput::open(path, &config);
    if (!in)
        return profileError(path, "cannot open as an image: " + oneLine(OIIO::geterror()));
    const OIIO::ImageSpec& spec = in->spec();
    if (spec.width <= 0 || spec.height <= 0 || spec.depth <= 0 || spec.nchannels <= 0)
        return profileError(path, "the image is empty");
    if (spec.width > int(kMaxProfileSide) || spec.height > int(kMaxProfileSide) || spec.depth > 1)
        return profileError(path, std::to_string(spec.width) + "x" + std::to_string(spec.height) +
                                      " is larger than " + std::to_string(kMaxProfileSide) + "x" +
                                      std::to_string(kMaxProfileSide));
    if (spec.nchannels > kMaxChannels)
        return profileError(path, std::to_string(spec.nchannels) + " channels are too many");

    const auto width = static_cast<uint32_t>(spec.width);
    const auto height = static_cast<uint32_t>(spec.height);
    const auto channels = static_cast<size_t>(spec.nchannels);
    std::vector<float> pixels(size_t(width) * height * channels);
    if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, pixels.data()))
        return profileError(path, "cannot read pixels: " + oneLine(in->geterror()));
    in->close();

    return profileFrom(path, width, height, pixels, channelRoles(spec), channels);
}

} // namespace

Result<StrokeProfile> loadStrokeProfile(const std::string& path) {
    try {
        return readProfile(path);
    } catch (const std::exception& e) {
        return profileError(path, "cannot read: " + oneLine(e.what()));
    } catch (...) {
        return profileError(path, "cannot read: unknown failure");
    }
}

} // namespace hatch::bake
