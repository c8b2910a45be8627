// decodeImageFile / decodeImageBytes / decodeEmbedded.
#include "texture_decode.hpp"

#include "hatch/bake/atomic_file.hpp"
#include "hatch/bake/png_read.hpp"

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <memory>

namespace hatch::assets {

namespace {

Error textureError(const std::string& source, const std::string& what) {
    return makeError(std::string("texture '").append(source).append("': ").append(what));
}

/// A texture refused for its size (ErrorCode::OutOfMemory: see texture_decode.hpp).
Error limitError(const std::string& source, const std::string& what) {
    return makeError(ErrorCode::OutOfMemory,
                     std::string("texture '").append(source).append("': ").append(what));
}

std::string oneLine(std::string text) {
    for (char& c : text)
        if (c == '\n' || c == '\r')
            c = ' ';
    return text;
}

/// More than any real texture has (RGBA plus a few extras); a header may claim 1024.
constexpr int kMaxChannels = 16;
/// Files bigger than this are not textures (the model file limit is larger).
constexpr uint64_t kMaxImageFileBytes = uint64_t(512) << 20;

/// `bytesPerPixel`: what decoding takes at its peak, per pixel (the decoded channels and the
/// RGBA copy).
Result<void> checkSize(int64_t width, int64_t height, uint64_t bytesPerPixel,
                       const std::string& source, const TextureBudget& budget) {
    if (width <= 0 || height <= 0)
        return textureError(source, "the image is empty");
    const std::string size = std::to_string(width) + "x" + std::to_string(height);
    if (width > int64_t(budget.maxSide) || height > int64_t(budget.maxSide))
        return limitError(source, size + " is larger than the limit of " +
                                      std::to_string(budget.maxSide) + " pixels a side");
    if (uint64_t(width) * uint64_t(height) * bytesPerPixel > budget.bytesLeft)
        return limitError(source, size + " exceeds what is left of the texture memory limit");
    return {};
}

/// Any channel count to RGBA: grey, grey + alpha, RGB, RGBA (extra channels dropped).
std::vector<uint8_t> toRgba(const std::vector<uint8_t>& pixels, size_t count, size_t channels) {
    std::vector<uint8_t> rgba(count * 4, 255);
    for (size_t i = 0; i < count; ++i) {
        const uint8_t* p = &pixels[i * channels];
        uint8_t* q = &rgba[i * 4];
        if (channels <= 2) {
            q[0] = q[1] = q[2] = p[0];
            if (channels == 2)
                q[3] = p[1];
        } else {
            for (size_t c = 0; c < std::min<size_t>(channels, 4); ++c)
                q[c] = p[c];
        }
    }
    return rgba;
}

/// Reads the first subimage of an opened input.
Result<Texture> readOpened(OIIO::ImageInput& in, const std::string& source,
                           const TextureBudget& budget) {
    const OIIO::ImageSpec& spec = in.spec();
    if (spec.depth > 1)
        return textureError(source, "volume images are not textures");
    if (spec.nchannels <= 0)
        return textureError(source, "the image has no channels");
    if (spec.nchannels > kMaxChannels)
        return textureError(source, std::to_string(spec.nchannels) + " channels are more than " +
                                        std::to_string(kMaxChannels));
    if (auto checked =
            checkSize(spec.width, spec.height, uint64_t(spec.nchannels) + 4, source, budget);
        !checked)
        return checked.error();
    const auto width = uint32_t(spec.width);
    const auto height = uint32_t(spec.height);
    const auto channels = size_t(spec.nchannels);
    const size_t count = size_t(width) * height;
    std::vector<uint8_t> pixels(count * channels);
    if (!in.read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::UINT8, pixels.data()))
        return textureError(source, std::string("cannot decode: ").append(oneLine(in.geterror())));
    return Texture{width, height, toRgba(pixels, count, channels), source};
}

/// A PNG through libpng (bake::decodePng), which reports errors to us instead of stderr.
Result<Texture> decodePngTexture(std::span<const uint8_t> bytes, const std::string& source,
                                 const TextureBudget& budget) {
    bool refused = false;
    const auto check = [&](uint32_t width, uint32_t height, uint32_t channels) -> Result<void> {
        auto checked = checkSize(width, height, uint64_t(channels) + 4, source, budget);
        refused = !checked;
        return checked;
    };
    auto png = bake::decodePng(bytes, check, true);
    if (!png && refused) { // the decoder passes our refusal on: keep it a limit
        Error refusal = png.error();
        refusal.code = ErrorCode::OutOfMemory;
        return refusal;
    }
    if (!png)
        return textureError(source, std::string("cannot decode: ").append(png.error().message));
    const size_t count = size_t(png->width) * png->height;
    return Texture{png->width, png->height, toRgba(png->samples, count, png->channels), source};
}

OIIO::ImageSpec readConfig() {
    OIIO::ImageSpec config;
    config.attribute("oiio:UnassociatedAlpha", 1); // colours as stored, not premultiplied
    return config;
}

/// The file extension OpenImageIO should use for encoded bytes.
std::string formatOf(std::span<const uint8_t> bytes, std::string_view hint) {
    auto starts = [&](std::initializer_list<uint8_t> magic) {
        return bytes.size() >= magic.size() &&
               std::equal(magic.begin(), magic.end(), bytes.begin());
    };
    if (starts({0x89, 'P', 'N', 'G'}))
        return "png";
    if (starts({0xFF, 0xD8, 0xFF}))
        return "jpg";
    if (starts({'B', 'M'}))
        return "bmp";
    std::string format(hint);
    for (char& c : format)
        if (c >= 'A' && c <= 'Z')
            c = char(c - 'A' + 'a');
    return format.empty() ? "png" : format;
}

} // namespace

Result<Texture> decodeImageFile(const std::filesystem::path& path, const TextureBudget& budget) {
    const std::string source = path.string();
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec))
        return textureError(source, std::filesystem::exists(path, ec) ? "not a regular file"
                                                                      : "no such file");
    if (std::filesystem::file_size(path, ec) > kMaxImageFileBytes)
        return textureError(source,
                            "larger than " + std::to_string(kMaxImageFileBytes >> 20) + " MiB");
    try {
        if (auto bytes = bake::readFile(source, kMaxImageFileBytes); !bytes)
            return textureError(source, bytes.error().message);
        else if (bake::isPng(*bytes))
            return decodePngTexture(*bytes, source, budget);
        const OIIO::ImageSpec config = readConfig();
        std::unique_ptr<OIIO::ImageInput> in = OIIO::ImageInput::open(source, &config);
        if (!in)
            return textureError(
                source, std::string("cannot open as an image: ").append(oneLine(OIIO::geterror())));
        return readOpened(*in, source, budget);
    } catch (const std::exception& e) {
        return textureError(source, std::string("cannot decode: ").append(e.what()));
    }
}

Result<Texture> decodeImageBytes(std::span<const uint8_t> bytes, std::string_view formatHint,
                                 const std::string& source, const TextureBudget& budget) {
    if (bytes.empty())
        return textureError(source, "no image data");
    if (bake::isPng(bytes))
        return decodePngTexture(bytes, source, budget);
    try {
        OIIO::Filesystem::IOMemReader reader(bytes.data(), bytes.size());
        const OIIO::ImageSpec config = readConfig();
        const std::string format = formatOf(bytes, formatHint);
        std::unique_ptr<OIIO::ImageInput> in = OIIO::ImageInput::create(format);
        if (!in || !in->supports("ioproxy"))
            return textureError(source, "cannot decode " + format + " images held in memory");
        in->set_ioproxy(&reader);
        OIIO::ImageSpec spec;
        if (!in->open(std::string("embedded.").append(format), spec, config))
            return textureError(source,
                                std::string("cannot decode: ").append(oneLine(in->geterror())));
        return readOpened(*in, source, budget);
    } catch (const std::exception& e) {
        return textureError(source, std::string("cannot decode: ").append(e.what()));
    }
}

Result<Texture> decodeEmbedded(const aiTexture& texture, const std::string& source,
                               const TextureBudget& budget) {
    if (!texture.pcData)
        return textureError(source, "no image data");
    if (texture.mHeight == 0) {
        const auto* bytes = reinterpret_cast<const uint8_t*>(texture.pcData);
        return decodeImageBytes(std::span(bytes, texture.mWidth), texture.achFormatHint, source,
                                budget);
    }
    if (auto checked = checkSize(texture.mWidth, texture.mHeight, 4, source, budget); !checked)
        return checked.error();
    const size_t count = size_t(texture.mWidth) * texture.mHeight;
    Texture out{texture.mWidth, texture.mHeight, std::vector<uint8_t>(count * 4), source};
    for (size_t i = 0; i < count; ++i) {
        const aiTexel& t = texture.pcData[i];
        out.rgba[i * 4 + 0] = t.r;
        out.rgba[i * 4 + 1] = t.g;
        out.rgba[i * 4 + 2] = t.b;
        out.rgba[i * 4 + 3] = t.a;
    }
    return out;
}

} // namespace hatch::assets
