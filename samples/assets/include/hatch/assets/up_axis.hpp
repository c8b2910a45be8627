// Up axes: which axis of a model file points up, and the rotation that stands it upright in
// hatch's +Y-up convention (hatch/mesh.hpp).
#pragma once

#include "hatch/assets/skeleton.hpp"
#include "hatch/result.hpp"

#include <cstdint>
#include <string>
#include <string_view>

namespace hatch::assets {

/// One of ±X, ±Y, ±Z.
struct UpAxis {
    uint32_t axis = 1; ///< 0 X, 1 Y, 2 Z
    bool negative = false;

    bool operator==(const UpAxis&) const = default;
};

/// "x", "y", "z", "-x", "-y", "-z" (also "+x" ..., any case). Errors say what was expected.
Result<UpAxis> parseUpAxis(std::string_view text);

/// "+Y", "-Z", ...
std::string upAxisName(const UpAxis& up);

/// The rotation (column-major, a proper rotation: no mirroring) that takes `up` to +Y:
/// +Z up turns -90° about X (Z to Y, Y to -Z), +X up +90° about Z, -Y 180° about X, and the
/// negative axes likewise.
Matrix4 uprightRotation(const UpAxis& up);

} // namespace hatch::assets
