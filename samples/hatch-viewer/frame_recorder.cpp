#include "frame_recorder.hpp"

#include "gif_writer.hpp"
#include "screenshot.hpp"
#include "viewer_error.hpp"

#include "hatch/bake/atomic_file.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <utility>

namespace hatch::viewer {

void FrameRecorder::start(std::string folder, uint32_t framesPerSecond, bool everyFrame) {
    folder_ = folder.empty() ? std::string("recording") : std::move(folder);
    framesPerSecond_ = framesPerSecond == 0 ? 10 : framesPerSecond;
    everyFrame_ = everyFrame;
    elapsed_ = nextFrameAt_ = 0.0;
    frames_.clear();
}

bool FrameRecorder::takesFrame(double frameSeconds) {
    if (!active())
        return false;
    if (everyFrame_)
        return true;
    if (!frames_.empty())
        elapsed_ += frameSeconds;
    if (elapsed_ < nextFrameAt_)
        return false;
    // Frames slower than the recording's rate are each taken, and no burst catches up after.
    const double interval = 1.0 / framesPerSecond_;
    nextFrameAt_ = std::max(nextFrameAt_ + interval, elapsed_ + interval * 0.5);
    return true;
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

namespace {

/// The PNGs and the GIF of one recording; runs on a worker thread (it touches nothing else).
Result<std::string> writeRecording(const std::string& folder,
                                   const std::vector<bake::Image8>& frames,
                                   uint32_t framesPerSecond) {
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
    auto gif = render_cli::encodeGif(gifPath, frames, framesPerSecond);
    if (!gif)
        return makeError("recording: " + gif.error().message);
    if (auto written = bake::writeFileAtomically(gifPath, *gif); !written)
        return makeError("recording: " + written.error().message);
    return folder;
}

} // namespace

FrameRecorder::~FrameRecorder() {
    (void)waitForWritten();
}

Result<void> FrameRecorder::stop() {
    std::string folder = std::exchange(folder_, std::string());
    std::vector<bake::Image8> frames = std::exchange(frames_, {});
    if (frames.empty())
        return makeError("recording: no frames were recorded");
    jobs_.push_back(
        std::async(std::launch::async,
                   [folder = std::move(folder), frames = std::move(frames),
                    fps = framesPerSecond_] { return writeRecording(folder, frames, fps); }));
    return {};
}

std::vector<Result<std::string>> FrameRecorder::takeWritten() {
    std::vector<Result<std::string>> written;
    std::erase_if(jobs_, [&](std::future<Result<std::string>>& job) {
        if (job.wait_for(std::chrono::seconds(0)) != std::future_status::ready)
            return false;
        written.push_back(job.get());
        return true;
    });
    return written;
}

std::vector<Result<std::string>> FrameRecorder::waitForWritten() {
    std::vector<Result<std::string>> written;
    for (std::future<Result<std::string>>& job : jobs_)
        written.push_back(job.get());
    jobs_.clear();
    return written;
}

} // namespace hatch::viewer
