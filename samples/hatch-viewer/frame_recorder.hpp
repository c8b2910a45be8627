// FrameRecorder: a recording of the frames as presented (the UI included unless hidden), kept in
// memory and, when it stops, written on a worker thread as a numbered PNG sequence and an
// animated GIF (hatch-render's GIF encoder) in one folder, while the viewer keeps drawing.
#pragma once

#include "hatch/bake/contact_sheet.hpp"
#include "hatch/result.hpp"

#include <cstdint>
#include <future>
#include <string>
#include <vector>

namespace hatch::viewer {

class FrameRecorder {
public:
    /// At most this many frames are kept; the recording stops by itself at the limit.
    static constexpr size_t kMaxFrames = 240;

    FrameRecorder() = default;
    FrameRecorder(const FrameRecorder&) = delete;
    FrameRecorder& operator=(const FrameRecorder&) = delete;
    /// Waits for the recordings still being written.
    ~FrameRecorder();

    /// Starts recording into `folder` (created when it is written) at `framesPerSecond`.
    /// `everyFrame`: the timeline steps 1/framesPerSecond a frame (--frames), so every frame is
    /// one of the recording's; else they are taken each 1/framesPerSecond of wall time.
    void start(std::string folder, uint32_t framesPerSecond, bool everyFrame);
    bool active() const { return !folder_.empty(); }
    /// Whether the frame about to be drawn, `frameSeconds` of wall time after the one before,
    /// is to be recorded: the GIF then plays at the speed the window showed. Once a frame.
    bool takesFrame(double frameSeconds);
    /// Adds a frame; true when the limit is reached and the caller should stop().
    bool add(bake::Image8 frame);
    /// Ends the recording and starts writing FOLDER/frame_NNNN.png for each frame and
    /// FOLDER/recording.gif on a worker thread (240 frames of 640×480: some 10 s on lavapipe's
    /// loaded host, mostly the PNGs), so the viewer keeps drawing. An error at once when no
    /// frame was recorded.
    Result<void> stop();

    /// The number of recordings being written now.
    size_t writing() const { return jobs_.size(); }
    /// The recordings written since the last call, each its folder or its error.
    std::vector<Result<std::string>> takeWritten();
    /// Waits for every recording being written; returns them as takeWritten does.
    std::vector<Result<std::string>> waitForWritten();

private:
    std::string folder_;
    uint32_t framesPerSecond_ = 10;
    bool everyFrame_ = true;
    double elapsed_ = 0.0, nextFrameAt_ = 0.0; ///< wall seconds since start()
    std::vector<bake::Image8> frames_;
    std::vector<std::future<Result<std::string>>> jobs_;
};

} // namespace hatch::viewer
