// The matrix and quaternion arithmetic of posing: products, translation × rotation × scaling,
// slerp, and a vertex moved by its skin.
#pragma once

#include "hatch/assets/skeleton.hpp"
#include "hatch/mesh.hpp"

#include <array>
#include <span>

namespace hatch::assets {

Matrix4 identityMatrix();

/// a × b (b applies first).
Matrix4 multiply(const Matrix4& a, const Matrix4& b);

/// translation × rotation × scaling; `rotation` is a unit quaternion (x, y, z, w).
Matrix4 composeTransform(const std::array<float, 3>& translation,
                         const std::array<float, 4>& rotation, const std::array<float, 3>& scaling);

/// The point `p` transformed by `m`.
std::array<float, 3> transformPoint(const Matrix4& m, const std::array<float, 3>& p);

/// The unit quaternion a fraction `f` of the way from `a` to `b` along the shorter arc.
std::array<float, 4> slerp(const std::array<float, 4>& a, std::array<float, 4> b, float f);

/// `vertex`'s position blended over its influences, each through its joint's matrix in
/// `palette` (16 floats per joint); influences on joints beyond the palette are skipped.
std::array<float, 3> skinnedPosition(const Vertex& vertex, const VertexSkin& skin,
                                     std::span<const float> palette);

} // namespace hatch::assets
