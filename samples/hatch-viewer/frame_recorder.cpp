#include "frame_recorder.hpp"

#include "gif_writer.hpp"
#include "screenshot.hpp"
#include "viewer_error.hpp"

#include "hatch/bake/atomic_file.hpp"

#include <cstdio>
#include <filesystem>
#include <utility>

namespace hatch::viewer {

void FrameRecorder::start(std::string folder, uint32_t framesPerSecond) {
    folder_ = folder.empty() ? std::string("recording") : std::move(folder);
    framesPerSecond_ = framesPerSecond == 0 ? 10 : framesPerSecond;
    frames_.clear();
}

bool FrameRecorder::add(bake::Image8 frame) {
    if (!active())
        return false;
    if (!frames_.empty() &&
        (frame.width != frames_.front().width || frame.height != frames_.front().height))
        return true; // the window was resized: the GIF needs frames of one size
    frames_.push_back(std::move(frame));
    return frames_.size() >= kMaxFrames;
}

Result<std::string> FrameRecorder::stop() {
    const std::string folder = std::exchange(folder_, std::string());
    std::vector<bake::Image8> frames = std::exchange(frames_, {});
    if (frames.empty())
        return makeError("recording: no frames were recorded");
    const std::string gifPath = (std::filesystem::path(folder) / "recording.gif").string();
    try {
        for (size_t i = 0; i < frames.size(); ++i) {
            char name[32];
            std::snprintf(name, sizeof name, "frame_%04zu.png", i);
            writeScreenshot(frames[i], (std::filesystem::path(folder) / name).string());
        }
    } catch (const ViewerError& error) {
        return makeError(std::string("recording: ") + error.what());
    }
    auto gif = render_cli::encodeGif(gifPath, frames, framesPerSecond_);
    if (!gif)
        return makeError("recording: " + gif.error().message);
    if (auto written = bake::writeFileAtomically(gifPath, *gif); !written)
        return makeError("recording: " + written.error().message);
    return folder;
}

} // namespace hatch::viewer
