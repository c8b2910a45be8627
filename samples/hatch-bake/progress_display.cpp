// ProgressDisplay: the bar and the plain-line forms of the bake progress.
#include "progress_display.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <unistd.h>

namespace hatch::cli {

namespace {

constexpr size_t kBarCells = 24;
constexpr auto kRedrawInterval = std::chrono::milliseconds(100);

std::string seconds(double s) {
    char text[32];
    std::snprintf(text, sizeof text, "%.1f s", s);
    return text;
}

int percentOf(double fraction) {
    return static_cast<int>(std::floor(std::clamp(fraction, 0.0, 1.0) * 100.0));
}

} // namespace

ProgressStyle chooseProgressStyle(bool quiet) {
    if (quiet)
        return ProgressStyle::Off;
    return ::isatty(STDERR_FILENO) ? ProgressStyle::Bar : ProgressStyle::Lines;
}

ProgressDisplay::ProgressDisplay(ProgressStyle style) : style_(style), start_(Clock::now()) {}

std::string ProgressDisplay::statusText(const bake::BakeProgress& progress, double elapsed) const {
    const double fraction = std::clamp(progress.fraction, 0.0, 1.0);
    const std::string eta =
        fraction > 0 ? seconds(elapsed * (1.0 - fraction) / fraction) : std::string("?");
    return std::to_string(percentOf(fraction)) + "% (" + std::to_string(progress.cellsDone) + "/" +
           std::to_string(progress.cellsTotal) + " cells, " + std::to_string(progress.strokes) +
           " strokes, " + seconds(elapsed) + " elapsed, ETA " + eta + ")";
}

void ProgressDisplay::update(const bake::BakeProgress& progress) {
    const auto now = Clock::now();
    const double elapsed = std::chrono::duration<double>(now - start_).count();
    if (style_ == ProgressStyle::Bar) {
        const bool last = progress.cellsDone >= progress.cellsTotal;
        if (!last && barDrawn_ && now - lastDraw_ < kRedrawInterval)
            return;
        lastDraw_ = now;
        drawBar(progress, elapsed);
    } else if (style_ == ProgressStyle::Lines) {
        printLine(progress, elapsed);
    }
}

void ProgressDisplay::drawBar(const bake::BakeProgress& progress, double elapsed) {
    const double fraction = std::clamp(progress.fraction, 0.0, 1.0);
    const auto filled = static_cast<size_t>(std::lround(fraction * double(kBarCells)));
    // Built by appending: GCC 12 warns falsely (-Wrestrict, PR 105651) on "[" + string at -O3.
    std::string line(1, '[');
    line.append(filled, '#').append(kBarCells - filled, '-').append("] ");
    line.append(statusText(progress, elapsed));
    const size_t width = line.size();
    if (width < barWidth_)
        line += std::string(barWidth_ - width, ' ');
    barWidth_ = width;
    std::fprintf(stderr, "\r%s", line.c_str());
    std::fflush(stderr);
    barDrawn_ = true;
}

void ProgressDisplay::printLine(const bake::BakeProgress& progress, double elapsed) {
    const int step = percentOf(progress.fraction) / 10;
    if (step <= lastStep_)
        return;
    lastStep_ = step;
    std::fprintf(stderr, "progress: %s\n", statusText(progress, elapsed).c_str());
    std::fflush(stderr);
}

void ProgressDisplay::finish() {
    if (style_ == ProgressStyle::Bar && barDrawn_) {
        std::fputc('\n', stderr);
        std::fflush(stderr);
        barDrawn_ = false;
    }
}

} // namespace hatch::cli
