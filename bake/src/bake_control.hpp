// C++ view of shaders/bake/bake_control.h: the GPU-driven bake's control block.
#pragma once

#include "tam_math.hpp"

#include <cstddef>

namespace hatch::bake::detail {

struct uvec4 {
    uint32_t x = 0, y = 0, z = 0, w = 0;
};

#include "bake_control.h"

static_assert(offsetof(BakeControl, templates) % 16 == 0, "std430: uvec4 members align to 16");
static_assert(offsetof(BakeControl, args) % 16 == 0, "std430: uvec4 members align to 16");
// hatchLoadParams / hatchLoadState (bake_bindings.glsl) read these word layouts.
static_assert(offsetof(CellParams, seedLo) == 192 && offsetof(CellParams, layerAngle) == 256 &&
                  sizeof(CellParams) == 288,
              "CellParams must match its std430 layout");
static_assert(offsetof(CellState, step) == 64 && sizeof(CellState) == 112,
              "CellState must match its std430 layout");
static_assert(sizeof(BakeControl) == 1152, "BakeControl must match its std430 layout");

/// Byte offset of the dynamic part (from `started` on), which every bake starts at zero.
inline constexpr size_t kControlDynamicOffset = offsetof(BakeControl, started);

/// Byte offset of indirect dispatch `i`'s group counts in the control buffer.
inline constexpr size_t controlArgsOffset(uint32_t i) {
    return offsetof(BakeControl, args) + size_t(i) * sizeof(uvec4);
}

} // namespace hatch::bake::detail
