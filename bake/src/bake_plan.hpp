// What both bakers derive from a TamSpec before the first step: lookup tables, per-cell
// parameters, and the conversion of the working darkness to 8-bit texels.
#pragma once

#include "hatch/bake/stroke_profile.hpp"
#include "hatch/bake/tam.hpp"
#include "tam_math.hpp"

namespace hatch::bake::detail {

/// Trig table and the stroke profile resampled to HATCH_PROFILE_W × HATCH_PROFILE_H.
TamTables makeTables(const StrokeProfile& profile);

/// Parameters of cell (tone, level).
CellParams makeCellParams(const TamSpec& spec, uint32_t tone, uint32_t level);

/// State before the first step of a bake (all white).
CellState initialState();

/// Resets the per-cell counters and decides whether the cell is already done.
void beginCell(CellState& state, const CellParams& params);

/// Pyramid depth for a level of 2^sizeLog pixels (reductions down to 4×4).
inline uint32_t pyramidDepth(uint32_t sizeLog) {
    return sizeLog - 2;
}

/// 8-bit intensity (255 = white) of a Q16 darkness.
inline uint8_t intensityOf(uint32_t darkness) {
    const uint32_t dark8 = (darkness * 255u + 32767u) / 65535u;
    return static_cast<uint8_t>(255u - dark8);
}

/// Steps to record in the next GPU batch: an estimate of the strokes the cell still needs.
uint32_t estimateSteps(const TamSpec& spec, const CellParams& params, const CellState& state);

/// Fills the cell reports of one tone from the finished texels.
void reportTone(Tam& tam, uint32_t tone, const std::vector<uint32_t>& addedPerLevel,
                const std::vector<uint32_t>& stepsPerLevel);

uint32_t log2u(uint32_t v);

} // namespace hatch::bake::detail
