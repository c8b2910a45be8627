// Sampling one track of a NodeChannel at a time: the keys around it, interpolated.
#pragma once

#include "hatch/assets/skeleton.hpp"

#include <array>
#include <span>

namespace hatch::assets {

/// Linear between the keys around `time`; the first or last key's value outside them;
/// `fallback` for a track without keys.
std::array<float, 3> sampleVector(std::span<const VectorKey> keys, double time,
                                  const std::array<float, 3>& fallback);

/// Slerp between the keys around `time`; the first or last key outside them; the identity
/// for a track without keys.
std::array<float, 4> sampleRotation(std::span<const RotationKey> keys, double time);

} // namespace hatch::assets
