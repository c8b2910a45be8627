// How much work a bake is, before and while the GPU runs it: per-cell step estimates from the
// spec, the progress fraction they give, and how many step slots to record next.
#pragma once

#include "hatch/bake/tam_spec.hpp"

#include <cstdint>
#include <vector>

namespace hatch::bake::detail {

class BakeSchedule {
public:
    explicit BakeSchedule(const TamSpec& spec);

    /// Estimated steps of the whole bake.
    double totalSteps() const { return total_; }
    /// Share of the estimated work in the cells before `cell` (cells tone-major), 0…1.
    double fractionBefore(uint32_t cell) const;
    /// Slots to record next, given the cells the GPU has finished and the slots that ran a
    /// step so far: the estimate for the rest with a margin (slots past the end cost little,
    /// a submission more costs a round trip).
    uint32_t nextSlots(uint32_t cellsDone, uint32_t stepsRun) const;

private:
    std::vector<double> before_; ///< cumulative estimate before each cell (size cells + 1)
    double total_ = 0;
};

} // namespace hatch::bake::detail
