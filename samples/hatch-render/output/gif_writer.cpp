// encodeGif: OpenImageIO's GIF writer into memory, one subimage per frame.
#include "gif_writer.hpp"

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include <memory>

namespace hatch::render_cli {

namespace {

Result<void> writeFrames(OIIO::Filesystem::IOProxy& sink, const std::string& path,
                         const std::vector<bake::Image8>& frames, uint32_t framesPerSecond) {
    std::unique_ptr<OIIO::ImageOutput> out = OIIO::ImageOutput::create("frames.gif");
    if (!out)
        return makeError("no GIF writer in OpenImageIO: " + OIIO::geterror());
    if (!out->supports("multiimage") || !out->supports("appendsubimage") ||
        !out->supports("ioproxy"))
        return makeError("OpenImageIO's GIF writer cannot write animations into memory");
    if (!out->set_ioproxy(&sink))
        return makeError("cannot write '" + path + "': " + out->geterror());

    OIIO::ImageSpec spec(int(frames[0].width), int(frames[0].height), 3, OIIO::TypeDesc::UINT8);
    const int rate[2] = {int(framesPerSecond), 1};
    spec.attribute("FramesPerSecond", OIIO::TypeRational, rate);
    const std::vector<OIIO::ImageSpec> specs(frames.size(), spec);
    if (!out->open(path, int(specs.size()), specs.data()))
        return makeError("cannot write '" + path + "': " + out->geterror());
    for (size_t i = 0; i < frames.size(); ++i) {
        if (i > 0 && !out->open(path, spec, OIIO::ImageOutput::AppendSubimage))
            return makeError("cannot write '" + path + "': " + out->geterror());
        if (!out->write_image(OIIO::TypeDesc::UINT8, frames[i].pixels.data()))
            return makeError("cannot write '" + path + "': " + out->geterror());
    }
    if (!out->close())
        return makeError("cannot write '" + path + "': " + out->geterror());
    return {};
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
    std::vector<uint8_t> bytes;
    OIIO::Filesystem::IOVecOutput sink(bytes);
    if (auto written = writeFrames(sink, path, frames, framesPerSecond); !written)
        return written.error();
    return bytes;
}

} // namespace hatch::render_cli
