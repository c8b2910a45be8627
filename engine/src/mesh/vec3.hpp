// Private to the mesh sources: a double-precision 3-vector and the few operations on it that
// the generators and the normal/tangent code need. A source says `using detail::Vec3;`; the
// operators and functions are then found by argument-dependent lookup.
#pragma once

#include <cmath>

namespace hatch::detail {

struct Vec3 {
    double x, y, z;
};

inline Vec3 operator+(Vec3 a, Vec3 b) {
    return {a.x + b.x, a.y + b.y, a.z + b.z};
}
inline Vec3 operator-(Vec3 a, Vec3 b) {
    return {a.x - b.x, a.y - b.y, a.z - b.z};
}
inline Vec3 operator*(double s, Vec3 a) {
    return {s * a.x, s * a.y, s * a.z};
}
inline double dot(Vec3 a, Vec3 b) {
    return a.x * b.x + a.y * b.y + a.z * b.z;
}
inline Vec3 cross(Vec3 a, Vec3 b) {
    return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
inline double length(Vec3 a) {
    return std::sqrt(dot(a, a));
}
/// `a` scaled to unit length; `a` must not be zero.
inline Vec3 normalize(Vec3 a) {
    return (1.0 / std::sqrt(dot(a, a))) * a;
}

} // namespace hatch::detail
