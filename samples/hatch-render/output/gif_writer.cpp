// encodeGif: GIF89a assembled here: a looping animation (the NETSCAPE2.0 extension), each frame
// with its own 256-colour table (gif_palette) and LZW data (gif_lzw).
#include "gif_writer.hpp"

#include "gif_lzw.hpp"
#include "gif_palette.hpp"

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <string>
#include <string_view>

namespace hatch::render_cli {

namespace {

void put16(std::vector<uint8_t>& out, uint32_t value) {
    out.push_back(uint8_t(value & 0xffu));
    out.push_back(uint8_t(value >> 8 & 0xffu));
}

void putText(std::vector<uint8_t>& out, std::string_view text) {
    for (const char c : text)
        out.push_back(uint8_t(c));
}

void putBytes(std::vector<uint8_t>& out, std::initializer_list<uint8_t> bytes) {
    for (const uint8_t b : bytes)
        out.push_back(b);
}

void appendFrame(std::vector<uint8_t>& out, const bake::Image8& rgb, uint32_t delayCentiseconds) {
    // Graphic control extension: the frame's delay; disposal 1 (left in place), no transparency.
    putBytes(out, {0x21, 0xf9, 0x04, 0x04});
    put16(out, delayCentiseconds);
    putBytes(out, {0x00, 0x00});
    // Image descriptor: the whole screen, a local colour table of 2^(7+1) entries.
    out.push_back(0x2c);
    put16(out, 0);
    put16(out, 0);
    put16(out, rgb.width);
    put16(out, rgb.height);
    out.push_back(0x87);
    const IndexedFrame indexed = indexFrame(rgb);
    out.insert(out.end(), indexed.palette.begin(), indexed.palette.end());
    appendLzwImageData(out, indexed.indices);
}

} // namespace

Result<std::vector<uint8_t>> encodeGif(const std::string& path,
                                       const std::vector<bake::Image8>& frames,
                                       uint32_t framesPerSecond) {
    if (frames.empty())
        return makeError("no frames for '" + path + "'");
    for (const bake::Image8& frame : frames)
        if (frame.channels != 3 || frame.width != frames[0].width ||
            frame.height != frames[0].height ||
            frame.pixels.size() != size_t(frame.width) * frame.height * 3)
            return makeError("the frames for '" + path + "' are not RGB images of one size");
    if (frames[0].width == 0 || frames[0].height == 0 || frames[0].width > 65535 ||
        frames[0].height > 65535)
        return makeError("cannot write '" + path + "': a GIF is 1 to 65535 pixels a side, not " +
                         std::to_string(frames[0].width) + "x" + std::to_string(frames[0].height));
    if (framesPerSecond == 0)
        return makeError("cannot write '" + path + "': 0 frames a second");
    // GIF delays are in hundredths of a second: 100 / fps, rounded (at least 1).
    const uint32_t delay =
        std::max<uint32_t>(1, uint32_t(std::lround(100.0 / double(framesPerSecond))));

    std::vector<uint8_t> out;
    out.reserve(1024 + frames.size() * (size_t(frames[0].width) * frames[0].height / 2 + 1024));
    putText(out, "GIF89a");
    put16(out, frames[0].width); // the logical screen
    put16(out, frames[0].height);
    putBytes(out, {0x00, 0x00, 0x00}); // no global colour table, background 0, aspect
    // The application extension that makes it loop, forever (count 0).
    putBytes(out, {0x21, 0xff, 0x0b});
    putText(out, "NETSCAPE2.0");
    putBytes(out, {0x03, 0x01, 0x00, 0x00, 0x00});
    for (const bake::Image8& frame : frames)
        appendFrame(out, frame, delay);
    out.push_back(0x3b); // trailer
    return out;
}

} // namespace hatch::render_cli
