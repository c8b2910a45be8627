// FrameRecorder: a recording of the frames as presented (the UI included unless hidden), kept in
// memory and written when it stops as a numbered PNG sequence and an animated GIF (hatch-render's
// GIF encoder) in one folder.
#pragma once

#include "hatch/bake/contact_sheet.hpp"
#include "hatch/result.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace hatch::viewer {

class FrameRecorder {
public:
    /// At most this many frames are kept; the recording stops by itself at the limit.
    static constexpr size_t kMaxFrames = 240;

    /// Starts recording into `folder` (created when it is written) at `framesPerSecond`.
    void start(std::string folder, uint32_t framesPerSecond);
    bool active() const { return !folder_.empty(); }
    /// Adds a frame; true when the limit is reached and the caller should stop().
    bool add(bake::Image8 frame);
    /// Writes FOLDER/frame_NNNN.png for each frame and FOLDER/recording.gif, and ends the
    /// recording (also on error). Returns the folder.
    Result<std::string> stop();

private:
    std::string folder_;
    uint32_t framesPerSecond_ = 10;
    std::vector<bake::Image8> frames_;
};

} // namespace hatch::viewer
