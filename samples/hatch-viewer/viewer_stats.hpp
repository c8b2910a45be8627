// ViewerStats: what --stats prints at exit, measured by the viewer itself: the frame time (start
// to start of consecutive frames) and the GPU time (timestamps) of frames with and without a
// re-bake slice, their medians and longest, the UI's own CPU time (building the widgets and
// recording ImGui's draw data) and the re-bakes' totals.
#pragma once

#include "live_rebake.hpp"

#include <cstdint>
#include <cstdio>
#include <vector>

namespace hatch::viewer {

class ViewerStats {
public:
    /// Frame `frame` started `frameMs` after the previous one (frame - 1); `rebaking`: the previous
    /// frame recorded a re-bake slice (or swapped the TAM in).
    void addFrameTime(uint64_t frame, double frameMs, bool rebaking);
    /// The GPU time of frame `frame` (known two frames later).
    void addGpuTime(uint64_t frame, double gpuMs);
    /// The GPU time of frame `frame`'s UI draw (timestamps around it in the pass).
    void addUiGpuTime(uint64_t frame, double gpuMs);
    /// Frame `frame` built and recorded its UI in `uiMs` of CPU time; `rebaking` as above.
    void addFrame(uint64_t frame, double uiMs, bool rebaking);

    void print(std::FILE* out, const RebakeReport& rebake) const;

private:
    std::vector<double> frameIdle_, frameBaking_; ///< frame times, without / with a slice
    std::vector<double> gpuIdle_, gpuBaking_;
    std::vector<double> uiMs_, uiGpuMs_;
    std::vector<uint8_t> bakingOfFrame_; ///< per frame index: recorded a slice
};

} // namespace hatch::viewer
