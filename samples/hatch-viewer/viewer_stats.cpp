#include "viewer_stats.hpp"

#include "hatch/bake/atomic_file.hpp"

#include <algorithm>
#include <numeric>

namespace hatch::viewer {

namespace {

/// Frames before this one are left out: pipelines and caches warm up.
constexpr uint64_t kWarmupFrames = 3;

struct Summary {
    double median = 0, max = 0, mean = 0;
    size_t count = 0;
};

Summary summarize(std::vector<double> values) {
    Summary s;
    s.count = values.size();
    if (values.empty())
        return s;
    std::sort(values.begin(), values.end());
    s.median = values[values.size() / 2];
    s.max = values.back();
    s.mean = std::accumulate(values.begin(), values.end(), 0.0) / double(values.size());
    return s;
}

void line(std::FILE* out, const char* what, const Summary& s) {
    if (s.count == 0)
        std::fprintf(out, "%s: no frames\n", what);
    else
        std::fprintf(out, "%s: median %.2f ms, mean %.2f ms, longest %.2f ms (%zu frames)\n", what,
                     s.median, s.mean, s.max, s.count);
}

} // namespace

ViewerStats::TraceRow& ViewerStats::row(uint64_t frame) {
    if (trace_.size() <= frame)
        trace_.resize(frame + 1);
    return trace_[frame];
}

void ViewerStats::addFrameTime(uint64_t frame, double frameMs, bool rebaking) {
    if (!collecting_)
        return;
    row(frame).frameMs = frameMs;
    if (frame <= kWarmupFrames)
        return;
    (rebaking ? frameBaking_ : frameIdle_).push_back(frameMs);
}

void ViewerStats::addFrame(uint64_t frame, double uiMs, bool rebaking) {
    if (!collecting_)
        return;
    row(frame).uiMs = uiMs;
    row(frame).baking = rebaking;
    if (frame >= kWarmupFrames)
        uiMs_.push_back(uiMs);
}

void ViewerStats::addUiGpuTime(uint64_t frame, double gpuMs) {
    if (!collecting_)
        return;
    if (frame >= kWarmupFrames)
        uiGpuMs_.push_back(gpuMs);
}

void ViewerStats::addSlice(uint64_t frame, uint32_t subSteps, uint32_t steps, uint32_t level) {
    if (!collecting_)
        return;
    TraceRow& r = row(frame);
    r.subSteps = subSteps;
    r.steps = steps;
    r.level = level;
}

void ViewerStats::addSliceGpuTime(uint64_t frame, double gpuMs) {
    if (collecting_)
        row(frame).sliceGpuMs = gpuMs;
}

void ViewerStats::addGpuTime(uint64_t frame, double gpuMs) {
    if (!collecting_)
        return;
    row(frame).gpuMs = gpuMs;
    if (frame < kWarmupFrames)
        return;
    const bool baking = frame < trace_.size() && trace_[frame].baking;
    (baking ? gpuBaking_ : gpuIdle_).push_back(gpuMs);
}

void ViewerStats::print(std::FILE* out, const RebakeReport& rebake) const {
    const Summary idle = summarize(frameIdle_), baking = summarize(frameBaking_);
    line(out, "stats: frame time without a re-bake", idle);
    line(out, "stats: gpu time without a re-bake", summarize(gpuIdle_));
    line(out, "stats: ui cpu time (build + record)", summarize(uiMs_));
    line(out, "stats: ui gpu time (its draws in the pass)", summarize(uiGpuMs_));
    if (baking.count > 0) {
        line(out, "stats: frame time during re-bakes", baking);
        line(out, "stats: gpu time during re-bakes", summarize(gpuBaking_));
        if (idle.count > 0 && idle.median > 0) {
            const auto over = std::count_if(frameBaking_.begin(), frameBaking_.end(),
                                            [&](double ms) { return ms > 2 * idle.median; });
            std::fprintf(out,
                         "stats: longest re-bake frame / median frame without: %.2fx; %lld of "
                         "%zu re-bake frames over 2x\n",
                         baking.max / idle.median, static_cast<long long>(over), baking.count);
        }
    }
    // Which frames a slice made long: of the re-bake frames whose GPU time is over twice the
    // median GPU time without a re-bake, those whose render alone (the frame's GPU time less
    // its slice's) is over twice it too (the host or the view, not the slice).
    if (const Summary idleGpu = summarize(gpuIdle_); idleGpu.count > 0 && idleGpu.median > 0) {
        size_t timed = 0, over = 0, renderOver = 0;
        for (const TraceRow& r : trace_) {
            if (!r.baking || r.gpuMs < 0 || r.sliceGpuMs < 0)
                continue;
            ++timed;
            if (r.gpuMs > 2 * idleGpu.median) {
                ++over;
                if (r.gpuMs - r.sliceGpuMs > 2 * idleGpu.median)
                    ++renderOver;
            }
        }
        if (timed > 0)
            std::fprintf(out,
                         "stats: re-bake frames with gpu time over 2x the median without: %zu of "
                         "%zu; the render alone over 2x in %zu of them\n",
                         over, timed, renderOver);
    }
    if (rebake.completed > 0)
        std::fprintf(out,
                     "stats: re-bakes: %u; the last took %.3f s over %llu frames, %u bake steps "
                     "of %u sub-steps\n",
                     rebake.completed, rebake.lastSeconds,
                     static_cast<unsigned long long>(rebake.lastFrames), rebake.lastSteps,
                     rebake.subStepsPerStep);
    else if (rebake.running)
        std::fprintf(out, "stats: a re-bake was still running at exit\n");
}

Result<void> ViewerStats::writeTrace(const std::string& path) const {
    // frame_ms: from this frame's start to the previous one's (so it includes waiting for the
    // GPU work of the frames before); gpu_ms and slice_gpu_ms: this frame's own timestamps.
    std::string text = "frame,frame_ms,gpu_ms,ui_cpu_ms,rebaking,slice_sub_steps,slice_steps,"
                       "tam_level,slice_gpu_ms\n";
    auto number = [](double ms) {
        if (ms < 0)
            return std::string();
        char buffer[32];
        std::snprintf(buffer, sizeof buffer, "%.3f", ms);
        return std::string(buffer);
    };
    for (size_t frame = 0; frame < trace_.size(); ++frame) {
        const TraceRow& r = trace_[frame];
        text += std::to_string(frame) + "," + number(r.frameMs) + "," + number(r.gpuMs) + "," +
                number(r.uiMs) + "," + (r.baking ? "1" : "0") + "," +
                (r.baking ? std::to_string(r.subSteps) + "," + std::to_string(r.steps) + "," +
                                std::to_string(r.level)
                          : std::string(",,")) +
                "," + number(r.sliceGpuMs) + "\n";
    }
    if (auto written = bake::writeFileAtomically(path, text); !written)
        return makeError("--stats-trace: " + written.error().message);
    return {};
}

} // namespace hatch::viewer
