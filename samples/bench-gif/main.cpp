// hatch-bench-gif: hatch-render's GIF encoder (samples/hatch-render/output/gif_*) against
// OpenImageIO's GIF writer, the encoder it replaced, on the same frames: the median
// milliseconds a frame of each over interleaved repeats, the file sizes, and the colour error
// of each after decoding (OpenImageIO's reader). The frames are the subimages of the input
// files (GIFs or still images; default: the viewer's live re-bake recording in docs/images).
#include "gif_writer.hpp"

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <string>
#include <unistd.h>
#include <vector>

namespace {

using hatch::bake::Image8;
using Clock = std::chrono::steady_clock;

/// Every subimage of `file` as RGB (grey replicated).
std::vector<Image8> readFrames(const std::string& file) {
    std::vector<Image8> frames;
    auto in = OIIO::ImageInput::open(file);
    if (!in) {
        std::fprintf(stderr, "hatch-bench-gif: cannot read '%s': %s\n", file.c_str(),
                     OIIO::geterror().c_str());
        std::exit(1);
    }
    for (int subimage = 0; in->seek_subimage(subimage, 0); ++subimage) {
        const OIIO::ImageSpec& spec = in->spec();
        std::vector<uint8_t> all(size_t(spec.width) * spec.height * spec.nchannels);
        if (!in->read_image(subimage, 0, 0, spec.nchannels, OIIO::TypeDesc::UINT8, all.data()))
            break;
        Image8 frame;
        frame.width = uint32_t(spec.width);
        frame.height = uint32_t(spec.height);
        frame.channels = 3;
        frame.pixels.resize(size_t(frame.width) * frame.height * 3);
        for (size_t p = 0; p < size_t(frame.width) * frame.height; ++p)
            for (int c = 0; c < 3; ++c)
                frame.pixels[p * 3 + c] = all[p * spec.nchannels + std::min(c, spec.nchannels - 1)];
        frames.push_back(std::move(frame));
    }
    return frames;
}

/// The baseline: OpenImageIO's GIF writer into memory, one subimage a frame.
std::vector<uint8_t> encodeWithOiio(const std::vector<Image8>& frames, uint32_t fps) {
    std::vector<uint8_t> bytes;
    OIIO::Filesystem::IOVecOutput sink(bytes);
    std::unique_ptr<OIIO::ImageOutput> out = OIIO::ImageOutput::create("frames.gif");
    out->set_ioproxy(&sink);
    OIIO::ImageSpec spec(int(frames[0].width), int(frames[0].height), 3, OIIO::TypeDesc::UINT8);
    const int rate[2] = {int(fps), 1};
    spec.attribute("FramesPerSecond", OIIO::TypeRational, rate);
    const std::vector<OIIO::ImageSpec> specs(frames.size(), spec);
    out->open("frames.gif", int(specs.size()), specs.data());
    for (size_t i = 0; i < frames.size(); ++i) {
        if (i > 0)
            out->open("frames.gif", spec, OIIO::ImageOutput::AppendSubimage);
        out->write_image(OIIO::TypeDesc::UINT8, frames[i].pixels.data());
    }
    out->close();
    return bytes;
}

struct ColourError {
    double mean = 0;
    int largest = 0;
};

ColourError errorOf(const std::vector<uint8_t>& gif, const std::vector<Image8>& frames) {
    const std::string file = "/tmp/hatch-bench-gif-" + std::to_string(::getpid()) + ".gif";
    if (FILE* f = std::fopen(file.c_str(), "wb")) {
        std::fwrite(gif.data(), 1, gif.size(), f);
        std::fclose(f);
    }
    const std::vector<Image8> back = readFrames(file);
    std::remove(file.c_str());
    ColourError error;
    size_t values = 0;
    for (size_t f = 0; f < std::min(back.size(), frames.size()); ++f)
        for (size_t i = 0; i < frames[f].pixels.size(); ++i) {
            const int d = std::abs(int(back[f].pixels[i]) - int(frames[f].pixels[i]));
            error.mean += d;
            error.largest = std::max(error.largest, d);
            ++values;
        }
    if (back.size() != frames.size())
        std::fprintf(stderr, "hatch-bench-gif: %zu frames decoded of %zu\n", back.size(),
                     frames.size());
    error.mean /= double(std::max<size_t>(values, 1));
    return error;
}

double median(std::vector<double> values) {
    std::sort(values.begin(), values.end());
    return values[values.size() / 2];
}

} // namespace

int main(int argc, char** argv) {
    int repeats = 3;
    std::vector<std::string> files;
    for (int i = 1; i < argc; ++i) {
        if (std::strcmp(argv[i], "--repeat") == 0 && i + 1 < argc) {
            repeats = std::max(1, std::atoi(argv[++i]));
        } else if (std::strcmp(argv[i], "--help") == 0) {
            std::puts("usage: hatch-bench-gif [--repeat N] [IMAGE ...]\n"
                      "Encodes the frames of the images (every subimage; default: "
                      "docs/images/viewer_rebake.gif) N times (3) with hatch-render's GIF "
                      "encoder and with OpenImageIO's, interleaved.");
            return 0;
        } else {
            files.push_back(argv[i]);
        }
    }
    if (files.empty())
        files.push_back(HATCH_BENCH_GIF_DEFAULT);
    std::vector<Image8> frames;
    for (const std::string& file : files)
        for (Image8& frame : readFrames(file))
            if (frames.empty() ||
                (frame.width == frames[0].width && frame.height == frames[0].height))
                frames.push_back(std::move(frame));
    if (frames.empty()) {
        std::fputs("hatch-bench-gif: no frames\n", stderr);
        return 1;
    }
    std::printf("%zu frames of %ux%u\n", frames.size(), frames[0].width, frames[0].height);
    std::vector<double> ours, oiio;
    std::vector<uint8_t> oursBytes, oiioBytes;
    for (int r = 0; r < repeats; ++r) {
        Clock::time_point start = Clock::now();
        auto encoded = hatch::render_cli::encodeGif("bench.gif", frames, 10);
        ours.push_back(std::chrono::duration<double, std::milli>(Clock::now() - start).count() /
                       double(frames.size()));
        if (!encoded) {
            std::fprintf(stderr, "hatch-bench-gif: %s\n", encoded.error().message.c_str());
            return 1;
        }
        oursBytes = std::move(*encoded);
        start = Clock::now();
        oiioBytes = encodeWithOiio(frames, 10);
        oiio.push_back(std::chrono::duration<double, std::milli>(Clock::now() - start).count() /
                       double(frames.size()));
    }
    const ColourError oursError = errorOf(oursBytes, frames),
                      oiioError = errorOf(oiioBytes, frames);
    std::printf("| encoder | ms a frame (median of %d) | bytes | mean error | largest error |\n",
                repeats);
    std::printf("| --- | ---: | ---: | ---: | ---: |\n");
    std::printf("| hatch-render (gif_writer) | %.2f | %zu | %.3f | %d |\n", median(ours),
                oursBytes.size(), oursError.mean, oursError.largest);
    std::printf("| OpenImageIO GIF writer | %.2f | %zu | %.3f | %d |\n", median(oiio),
                oiioBytes.size(), oiioError.mean, oiioError.largest);
    return 0;
}
