// ViewerStats: what --stats prints at exit, measured by the viewer itself: the frame time (start
// to start of consecutive frames) and the GPU time (timestamps) of frames with and without a
// re-bake slice, their medians and longest, the UI's own CPU time (building the widgets and
// recording ImGui's draw data) and the re-bakes' totals. --stats-trace writes the same per
// frame, with each re-bake slice's size, TAM level and own GPU time, as CSV: what the slice
// sizing saw and did, frame by frame (docs/viewer.md).
#pragma once

#include "live_rebake.hpp"

#include "hatch/result.hpp"

#include <cstdint>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

namespace hatch::viewer {

class ViewerStats {
public:
    /// Off (the default): the add… calls keep nothing, so a long interactive session does not
    /// grow the per-frame records; on for --stats and --stats-trace.
    void setCollecting(bool on) { collecting_ = on; }

    /// Frame `frame` started `frameMs` after the previous one (frame - 1); `rebaking`: the previous
    /// frame recorded a re-bake slice (or swapped the TAM in).
    void addFrameTime(uint64_t frame, double frameMs, bool rebaking);
    /// The GPU time of frame `frame` (known two frames later).
    void addGpuTime(uint64_t frame, double gpuMs);
    /// The GPU time of frame `frame`'s UI draw (timestamps around it in the pass).
    void addUiGpuTime(uint64_t frame, double gpuMs);
    /// Frame `frame` built and recorded its UI in `uiMs` of CPU time; `rebaking` as above.
    void addFrame(uint64_t frame, double uiMs, bool rebaking);

    /// Frame `frame` recorded a re-bake slice of `subSteps` sub-steps (0 with fixed whole steps:
    /// then `steps`) at TAM level `level`.
    void addSlice(uint64_t frame, uint32_t subSteps, uint32_t steps, uint32_t level);
    /// The GPU time of frame `frame`'s re-bake slice (timestamps around it), known later.
    void addSliceGpuTime(uint64_t frame, double gpuMs);

    void print(std::FILE* out, const RebakeReport& rebake) const;
    /// The per-frame trace as CSV (a header line, then one line a frame), written atomically.
    Result<void> writeTrace(const std::string& path) const;

private:
    /// One frame of the trace; a negative time: not measured.
    struct TraceRow {
        double frameMs = -1, gpuMs = -1, sliceGpuMs = -1, uiMs = -1;
        uint32_t subSteps = 0, steps = 0, level = 0;
        bool baking = false;
    };
    TraceRow& row(uint64_t frame);

    bool collecting_ = false;
    std::vector<TraceRow> trace_;                 ///< per frame index
    std::vector<double> frameIdle_, frameBaking_; ///< frame times, without / with a slice
    std::vector<double> gpuIdle_, gpuBaking_;
    std::vector<double> uiMs_, uiGpuMs_;
};

} // namespace hatch::viewer
