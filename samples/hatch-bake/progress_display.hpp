// ProgressDisplay: bake progress on stderr, as a redrawn bar on a terminal or as plain lines
// (at most one per 10 % step) when stderr is a file or a pipe.
#pragma once

#include "hatch/bake/baker.hpp"

#include <chrono>
#include <string>

namespace hatch::cli {

enum class ProgressStyle {
    Off,   ///< --quiet
    Bar,   ///< one line redrawn with '\r'
    Lines, ///< "progress: 40% (32/80 cells, ...)" lines
};

/// Bar when stderr is a terminal, else Lines; Off when quiet.
ProgressStyle chooseProgressStyle(bool quiet);

class ProgressDisplay {
public:
    /// The clock for elapsed time and ETA starts here.
    explicit ProgressDisplay(ProgressStyle style);

    void update(const bake::BakeProgress& progress);
    /// Ends the bar's line (call before printing anything else on stderr).
    void finish();

private:
    using Clock = std::chrono::steady_clock;

    std::string statusText(const bake::BakeProgress& progress, double elapsed) const;
    void drawBar(const bake::BakeProgress& progress, double elapsed);
    void printLine(const bake::BakeProgress& progress, double elapsed);

    ProgressStyle style_;
    Clock::time_point start_;
    Clock::time_point lastDraw_{};
    int lastStep_ = 0;      ///< Lines: last 10 % step printed
    bool barDrawn_ = false; ///< Bar: something is on the current line
    size_t barWidth_ = 0;   ///< Bar: length of the last drawn line, to blank leftovers
};

} // namespace hatch::cli
