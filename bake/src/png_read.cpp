// decodePng on libpng's read API: png_set_error_fn-style handlers given at creation (an error
// longjmps back here with its message kept), a memory reader, and the transforms to plain
// 8- or 16-bit grey, grey + alpha, RGB or RGBA.
#include "hatch/bake/png_read.hpp"

#include <png.h>

#include <csetjmp>
#include <cstring>
#include <string>
#include <vector>

namespace hatch::bake {

namespace {

/// What the handlers and the reader share with decodePng.
struct ReadState {
    std::span<const uint8_t> bytes;
    size_t at = 0;
    std::string error;           ///< libpng's message
    std::string limit;           ///< ours, when a limit stopped the read
    std::vector<png_bytep> rows; ///< here, not in readInto: a longjmp skips destructors
};

[[noreturn]] void onError(png_structp png, png_const_charp message) {
    auto* state = static_cast<ReadState*>(png_get_error_ptr(png));
    state->error = message ? message : "unknown libpng error";
    png_longjmp(png, 1);
}

void onWarning(png_structp, png_const_charp) {} // recoverable: the image still decodes

void readBytes(png_structp png, png_bytep out, png_size_t count) {
    auto* state = static_cast<ReadState*>(png_get_io_ptr(png));
    if (count > state->bytes.size() - state->at)
        png_error(png, "the file ends early");
    std::memcpy(out, state->bytes.data() + state->at, count);
    state->at += count;
}

/// png_create_read_struct's pair, destroyed on every path out (a longjmp included: the
/// objects that own memory live outside the setjmp frame).
struct PngRead {
    png_structp png = nullptr;
    png_infop info = nullptr;
    ~PngRead() { png_destroy_read_struct(&png, info ? &info : nullptr, nullptr); }
};

} // namespace

bool isPng(std::span<const uint8_t> bytes) {
    return bytes.size() >= 8 && png_sig_cmp(bytes.data(), 0, 8) == 0;
}

namespace {

/// Everything that may longjmp, outside decodePng's frame (no local of that frame changes
/// between setjmp and a longjmp). No object with a destructor may be alive here when libpng
/// longjmps: whatever must be freed lives in `state` or `pixels`.
void readInto(PngRead& read, ReadState& state, PngPixels& pixels, const PngSizeCheck& check,
              bool eightBit) {
    png_set_read_fn(read.png, &state, readBytes);
    png_read_info(read.png, read.info);
    const png_uint_32 width = png_get_image_width(read.png, read.info);
    const png_uint_32 height = png_get_image_height(read.png, read.info);
    const int colorType = png_get_color_type(read.png, read.info);
    const int depth = png_get_bit_depth(read.png, read.info);
    if (colorType == PNG_COLOR_TYPE_PALETTE)
        png_set_palette_to_rgb(read.png);
    if (colorType == PNG_COLOR_TYPE_GRAY && depth < 8)
        png_set_expand_gray_1_2_4_to_8(read.png);
    if (png_get_valid(read.png, read.info, PNG_INFO_tRNS))
        png_set_tRNS_to_alpha(read.png);
    if (depth == 16) {
        if (eightBit)
            png_set_scale_16(read.png);
        else
            png_set_swap(read.png); // PNG is big-endian; samples are native (little-endian)
    }
    png_set_interlace_handling(read.png);
    png_read_update_info(read.png, read.info);
    bool refused = false;
    {
        auto checked = check(width, height, png_get_channels(read.png, read.info));
        refused = !checked;
        if (refused)
            state.limit = checked.error().message;
    } // destroyed before the longjmp
    if (refused)
        png_error(read.png, "refused");

    pixels.width = width;
    pixels.height = height;
    pixels.channels = png_get_channels(read.png, read.info);
    pixels.bitDepth = png_get_bit_depth(read.png, read.info);
    pixels.alphaChannel =
        (pixels.channels == 2 || pixels.channels == 4) ? int(pixels.channels) - 1 : -1;
    const size_t rowBytes = png_get_rowbytes(read.png, read.info);
    pixels.samples.resize(rowBytes * height);
    state.rows.resize(height);
    for (png_uint_32 y = 0; y < height; ++y)
        state.rows[y] = pixels.samples.data() + rowBytes * y;
    png_read_image(read.png, state.rows.data());
    png_read_end(read.png, nullptr);
}

} // namespace

Result<PngPixels> decodePng(std::span<const uint8_t> bytes, const PngSizeCheck& check,
                            bool eightBit) {
    if (!isPng(bytes))
        return makeError("not a PNG file");
    ReadState state{bytes, 0, {}, {}, {}};
    PngRead read;
    read.png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &state, onError, onWarning);
    if (!read.png)
        return makeError("cannot start libpng");
    read.info = png_create_info_struct(read.png);
    if (!read.info)
        return makeError("cannot start libpng");
    png_set_user_limits(read.png, 1u << 20, 1u << 20); // the check gives the real limits
    PngPixels pixels;
    if (setjmp(png_jmpbuf(read.png)))
        return makeError(state.limit.empty() ? "PNG: " + state.error : state.limit);
    readInto(read, state, pixels, check, eightBit);
    return pixels;
}

} // namespace hatch::bake
