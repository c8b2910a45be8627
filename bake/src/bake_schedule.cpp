#include "bake_schedule.hpp"

#include <algorithm>
#include <cmath>

namespace hatch::bake::detail {

namespace {

/// Strokes that take a level of `size` px from darkness d0 to d1. Ink composites
/// multiplicatively, so each stroke covers a share of the level and darkens what it covers
/// by its ink: (1 - d) shrinks geometrically, and strokes ≈ ln((1 - d0) / (1 - d1)) / share.
/// Strokes chosen for coarser levels land in finer ones too (at the same pixel width, so
/// they cover a smaller share there); a level's own strokes make up the rest.
double strokesFor(const TamSpec& spec, double size, double coarserSize, double d0, double d1) {
    const double lengthPx = 0.5 * (spec.lengthMin + spec.lengthMax);
    const double inkWidth = spec.style == HatchStyle::Stipple
                                ? 0.785 * spec.strokeWidth * spec.strokeWidth
                                : (spec.strokeWidth + 0.5) * 0.6;
    const double perStrokeShare = spec.style == HatchStyle::Stipple
                                      ? inkWidth / (size * size)
                                      : lengthPx * inkWidth / size; // fraction of the level
    const double lnGain = std::log((1.0 - std::min(d0, 0.999)) / (1.0 - std::min(d1, 0.999)));
    const double own = spec.style == HatchStyle::Stipple ? 1.0 : 1.0 - coarserSize / size;
    return std::max(lnGain, 0.0) / perStrokeShare * own;
}

} // namespace

BakeSchedule::BakeSchedule(const TamSpec& spec) {
    const std::vector<double> targets = toneTargets(spec);
    before_.push_back(0);
    for (uint32_t t = 0; t < spec.toneCount; ++t) {
        const double d0 = t == 0 ? 0.0 : targets[t - 1];
        for (uint32_t l = 0; l < spec.levelCount; ++l) {
            const double size = levelSize(spec, l);
            const double coarser = l == 0 ? 0.0 : levelSize(spec, l - 1);
            // A rejected step or two per cell besides the strokes.
            const double steps = strokesFor(spec, size, coarser, d0, targets[t]) + 1.0;
            total_ += steps;
            before_.push_back(total_);
        }
    }
}

double BakeSchedule::fractionBefore(uint32_t cell) const {
    if (total_ <= 0)
        return 0;
    return before_[std::min<size_t>(cell, before_.size() - 1)] / total_;
}

uint32_t BakeSchedule::nextSlots(uint32_t cellsDone, uint32_t stepsRun) const {
    const double done = fractionBefore(cellsDone);
    double rest = total_;
    if (stepsRun > 0 && done > 0.05)
        rest = double(stepsRun) * (1.0 - done) / done; // extrapolate what the GPU did so far
    else if (stepsRun > 0)
        rest = std::max(total_ - double(stepsRun), 0.25 * total_);
    return static_cast<uint32_t>(std::clamp(std::ceil(rest * 1.25) + 16.0, 16.0, 1e6));
}

} // namespace hatch::bake::detail
