// The box around a model's parts in one pose (rigid parts as they are, skinned parts through
// their palettes).
#pragma once

#include "hatch/assets/model.hpp"

#include <vector>

namespace hatch::assets {

/// `palettes` as posePalettes returns them (one per part). An empty model gives an inverted
/// box (min above max); join() ignores it.
Bounds poseBounds(const Model& model, const std::vector<std::vector<float>>& palettes);

/// The box around both.
Bounds join(const Bounds& a, const Bounds& b);

} // namespace hatch::assets
