// C++ view of shaders/bake/tam_math.h: the shared integer arithmetic of both bakers.
#pragma once

#include <bit>
#include <cstdint>
#include <vector>

namespace hatch::bake::detail {

using uint = uint32_t;

inline int bitCount(uint v) {
    return std::popcount(v);
}

/// Lookup tables both bakers use (the GPU baker uploads them unchanged).
struct TamTables {
    std::vector<int32_t> trig;     ///< cos, sin pairs in Q12, HATCH_ANGLE_STEPS entries
    std::vector<uint32_t> profile; ///< HATCH_PROFILE_W × HATCH_PROFILE_H ink, 0..256
};

#define HATCH_TABLES_PARAM const TamTables &tables,
#define HATCH_TABLES_ARG tables,
#define HATCH_TRIG(i) tables.trig[i]
#define HATCH_PROFILE(i) tables.profile[i]
#include "tam_math.h"

} // namespace hatch::bake::detail
