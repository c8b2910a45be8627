// makeTrefoilKnot: a tube around a trefoil knot, framed by parallel transport.
#include "hatch/mesh.hpp"
#include "mesh/vec3.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace hatch {
namespace {

// Double precision inside: the frame is transported over hundreds of steps.
using detail::Vec3;

constexpr double kTwoPi = 2.0 * std::numbers::pi;
// The farthest the unscaled curve gets from the origin: |c|^2 = 6 - 4 cos 3t - cos^2 3t <= 9.
constexpr double kCurveRadius = 3.0;

Vec3 curvePoint(double t) {
    return {std::sin(t) + 2.0 * std::sin(2.0 * t), std::cos(t) - 2.0 * std::cos(2.0 * t),
            -std::sin(3.0 * t)};
}
Vec3 curveDerivative(double t) {
    return {std::cos(t) + 4.0 * std::cos(2.0 * t), -std::sin(t) + 4.0 * std::sin(2.0 * t),
            -3.0 * std::cos(3.0 * t)};
}

/// Curve parameters t[i] at equal arc-length steps (i = 0 .. count - 1, t[0] = 0), and the
/// unscaled total length.
std::vector<double> arcLengthParameters(uint32_t count, double& length) {
    const size_t fine = std::max<size_t>(8192, size_t(count) * 16);
    std::vector<double> cumulative(fine + 1, 0.0);
    double previous = std::sqrt(dot(curveDerivative(0.0), curveDerivative(0.0)));
    for (size_t k = 1; k <= fine; ++k) {
        const Vec3 d = curveDerivative(kTwoPi * double(k) / double(fine));
        const double speed = std::sqrt(dot(d, d));
        cumulative[k] = cumulative[k - 1] + 0.5 * (previous + speed) * kTwoPi / double(fine);
        previous = speed;
    }
    length = cumulative[fine];
    std::vector<double> parameters(count);
    for (uint32_t i = 0; i < count; ++i) {
        const double target = length * double(i) / double(count);
        const auto upper = std::upper_bound(cumulative.begin(), cumulative.end(), target);
        const size_t k = std::min<size_t>(size_t(upper - cumulative.begin()), fine) - 1;
        const double span = cumulative[k + 1] - cumulative[k];
        const double f = span > 0.0 ? (target - cumulative[k]) / span : 0.0;
        parameters[i] = kTwoPi * (double(k) + f) / double(fine);
    }
    return parameters;
}

/// Transports the unit normal `r` (perpendicular to t0) from (x0, t0) to (x1, t1) by the
/// double-reflection method (Wang, Juettler, Zheng, Liu 2008).
Vec3 transport(Vec3 r, Vec3 x0, Vec3 t0, Vec3 x1, Vec3 t1) {
    const Vec3 v1 = x1 - x0;
    const double c1 = dot(v1, v1);
    if (c1 == 0.0)
        return r;
    const Vec3 rL = r - (2.0 / c1 * dot(v1, r)) * v1;
    const Vec3 tL = t0 - (2.0 / c1 * dot(v1, t0)) * v1;
    const Vec3 v2 = t1 - tL;
    const double c2 = dot(v2, v2);
    const Vec3 out = c2 > 1e-30 ? rL - (2.0 / c2 * dot(v2, rL)) * v2 : rL;
    return normalize(out - dot(out, t1) * t1);
}

Vec3 anyPerpendicular(Vec3 t) {
    const Vec3 axis = std::abs(t.x) < 0.9 ? Vec3{1.0, 0.0, 0.0} : Vec3{0.0, 1.0, 0.0};
    return normalize(cross(t, axis));
}

} // namespace

MeshData makeTrefoilKnot(uint32_t segments, uint32_t tubeSegments, float tubeRadius) {
    const uint32_t rings = std::max(segments, 3u);
    const uint32_t around = std::max(tubeSegments, 3u);
    const double radius = std::clamp(double(tubeRadius), 0.001, 0.5);
    const double scale = (1.0 - radius) / kCurveRadius;

    double length = 0.0;
    const std::vector<double> params = arcLengthParameters(rings, length);
    const double uMax = std::max(1.0, std::round(scale * length / (kTwoPi * radius)));

    std::vector<Vec3> points(rings), tangents(rings), normals(rings);
    for (uint32_t i = 0; i < rings; ++i) {
        points[i] = scale * curvePoint(params[i]);
        tangents[i] = normalize(curveDerivative(params[i]));
    }
    normals[0] = anyPerpendicular(tangents[0]);
    for (uint32_t i = 1; i < rings; ++i)
        normals[i] =
            transport(normals[i - 1], points[i - 1], tangents[i - 1], points[i], tangents[i]);
    // Transporting once around does not return to the start frame: spread the holonomy.
    const Vec3 closing = transport(normals[rings - 1], points[rings - 1], tangents[rings - 1],
                                   points[0], tangents[0]);
    const double holonomy =
        std::atan2(dot(cross(normals[0], closing), tangents[0]), dot(normals[0], closing));
    for (uint32_t i = 1; i < rings; ++i) {
        const double a = -holonomy * double(i) / double(rings);
        normals[i] = std::cos(a) * normals[i] + std::sin(a) * cross(tangents[i], normals[i]);
    }

    MeshData mesh;
    mesh.vertices.reserve(size_t(rings + 1) * (around + 1));
    mesh.indices.reserve(6 * size_t(rings) * around);
    for (uint32_t i = 0; i <= rings; ++i) {
        const uint32_t ring = i % rings; // the last ring repeats the first one exactly
        const Vec3 t = tangents[ring];
        const Vec3 n = normals[ring];
        const Vec3 b = cross(n, t); // with t and the outward normal: +v, handedness +1
        const float u = static_cast<float>(uMax * double(i) / double(rings));
        for (uint32_t j = 0; j <= around; ++j) {
            const double theta = kTwoPi * double(j % around) / double(around);
            const Vec3 normal = std::cos(theta) * n + std::sin(theta) * b;
            const Vec3 p = points[ring] + radius * normal;
            mesh.vertices.push_back(Vertex{
                {float(p.x), float(p.y), float(p.z)},
                {float(normal.x), float(normal.y), float(normal.z)},
                {u, static_cast<float>(j) / static_cast<float>(around)},
                {float(t.x), float(t.y), float(t.z), 1.0f},
            });
        }
    }

    auto at = [&](uint32_t i, uint32_t j) { return i * (around + 1) + j; };
    for (uint32_t i = 0; i < rings; ++i) {
        for (uint32_t j = 0; j < around; ++j) {
            mesh.indices.insert(mesh.indices.end(), {at(i, j), at(i + 1, j), at(i + 1, j + 1)});
            mesh.indices.insert(mesh.indices.end(), {at(i, j), at(i + 1, j + 1), at(i, j + 1)});
        }
    }
    return mesh;
}

} // namespace hatch
