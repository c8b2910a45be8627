// rasteriseField: a small scan-converting rasteriser with a depth buffer.
#include "hatch/mapping_quality/screen_field.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace hatch::mapping_quality {

namespace {

using Vec3 = std::array<double, 3>;
using Vec4 = std::array<double, 4>;
using Mat4 = std::array<double, 16>; // column-major

Mat4 toDouble(const float* m) {
    Mat4 r{};
    for (size_t i = 0; i < 16; ++i)
        r[i] = m[i];
    return r;
}

Mat4 multiply(const Mat4& a, const Mat4& b) {
    Mat4 m{};
    for (size_t c = 0; c < 4; ++c)
        for (size_t r = 0; r < 4; ++r)
            for (size_t k = 0; k < 4; ++k)
                m[c * 4 + r] += a[k * 4 + r] * b[c * 4 + k];
    return m;
}

Vec4 transform(const Mat4& m, const Vec3& p, double w) {
    Vec4 r{};
    for (size_t row = 0; row < 4; ++row)
        r[row] = m[row] * p[0] + m[4 + row] * p[1] + m[8 + row] * p[2] + m[12 + row] * w;
    return r;
}

Vec3 xyz(const Vec4& v) {
    return {v[0], v[1], v[2]};
}
Vec3 sub(const Vec3& a, const Vec3& b) {
    return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
}
Vec3 add(const Vec3& a, const Vec3& b) {
    return {a[0] + b[0], a[1] + b[1], a[2] + b[2]};
}
Vec3 scale(const Vec3& a, double s) {
    return {a[0] * s, a[1] * s, a[2] * s};
}
double dot(const Vec3& a, const Vec3& b) {
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
Vec3 cross(const Vec3& a, const Vec3& b) {
    return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
Vec3 normalized(const Vec3& a) {
    const double length = std::sqrt(dot(a, a));
    return length > 0 ? scale(a, 1 / length) : a;
}

/// The normal matrix's action (inverse transpose of the model's 3×3) on a normal, up to scale:
/// the cofactor matrix.
Vec3 transformNormal(const Mat4& m, const Vec3& n) {
    const Vec3 c0{m[0], m[1], m[2]}, c1{m[4], m[5], m[6]}, c2{m[8], m[9], m[10]};
    const Vec3 r0 = cross(c1, c2), r1 = cross(c2, c0), r2 = cross(c0, c1);
    return normalized(add(add(scale(r0, n[0]), scale(r1, n[1])), scale(r2, n[2])));
}

/// A world-space vertex ready for the rasteriser.
struct WorldVertex {
    Vec3 position, normal, direction;
    bool hasDirection = false;
};

/// Of ±d and ±(n × d), the one nearest `reference`.
Vec3 nearestArm(const Vec3& d, const Vec3& n, const Vec3& reference) {
    const Vec3 other = cross(n, d);
    Vec3 best = d;
    double bestDot = dot(d, reference);
    for (const Vec3& candidate : {scale(d, -1), other, scale(other, -1)})
        if (const double value = dot(candidate, reference); value > bestDot) {
            bestDot = value;
            best = candidate;
        }
    return best;
}

class Rasteriser {
public:
    Rasteriser(const Camera& camera, uint32_t width, uint32_t height)
        : width_(width), height_(height),
          viewProjection_(multiply(toDouble(camera.projection), toDouble(camera.view))),
          eye_{camera.position[0], camera.position[1], camera.position[2]},
          depth_(size_t(width) * height, std::numeric_limits<double>::infinity()) {
        field_.mask = {width, height, std::vector<uint8_t>(size_t(width) * height, 0)};
        field_.angleA.assign(size_t(width) * height, std::numeric_limits<float>::quiet_NaN());
        field_.angleB = field_.angleA;
    }

    void triangle(std::array<WorldVertex, 3> v, bool doubleSided) {
        const Vec3 faceNormal =
            cross(sub(v[1].position, v[0].position), sub(v[2].position, v[0].position));
        const double facing = dot(faceNormal, sub(eye_, v[0].position));
        if (facing == 0 || (!doubleSided && facing < 0))
            return; // seen edge-on, or a culled back face
        std::array<Vec4, 3> clip;
        std::array<std::array<double, 2>, 3> screen;
        for (size_t i = 0; i < 3; ++i) {
            clip[i] = transform(viewProjection_, v[i].position, 1);
            if (clip[i][3] <= 1e-6)
                return; // behind the camera: the measured scenes never need clipping
            screen[i] = {(clip[i][0] / clip[i][3] + 1) * 0.5 * width_,
                         (clip[i][1] / clip[i][3] + 1) * 0.5 * height_};
        }
        const bool withField = v[0].hasDirection && v[1].hasDirection && v[2].hasDirection;
        if (withField)
            for (size_t i = 1; i < 3; ++i)
                v[i].direction = nearestArm(v[i].direction, v[i].normal, v[0].direction);

        const double area = edge(screen[0], screen[1], screen[2]);
        if (std::abs(area) < 1e-12)
            return;
        const double minX = std::min({screen[0][0], screen[1][0], screen[2][0]});
        const double maxX = std::max({screen[0][0], screen[1][0], screen[2][0]});
        const double minY = std::min({screen[0][1], screen[1][1], screen[2][1]});
        const double maxY = std::max({screen[0][1], screen[1][1], screen[2][1]});
        const int64_t x0 = std::max<int64_t>(0, int64_t(std::floor(minX)));
        const int64_t x1 = std::min<int64_t>(width_ - 1, int64_t(std::ceil(maxX)));
        const int64_t y0 = std::max<int64_t>(0, int64_t(std::floor(minY)));
        const int64_t y1 = std::min<int64_t>(height_ - 1, int64_t(std::ceil(maxY)));
        for (int64_t y = y0; y <= y1; ++y)
            for (int64_t x = x0; x <= x1; ++x) {
                const std::array<double, 2> p{double(x) + 0.5, double(y) + 0.5};
                std::array<double, 3> b{edge(screen[1], screen[2], p) / area,
                                        edge(screen[2], screen[0], p) / area,
                                        edge(screen[0], screen[1], p) / area};
                if (b[0] < 0 || b[1] < 0 || b[2] < 0)
                    continue;
                // Perspective-correct weights, and depth (z / w interpolates linearly).
                double z = 0, sum = 0;
                for (size_t i = 0; i < 3; ++i) {
                    z += b[i] * clip[i][2] / clip[i][3];
                    b[i] /= clip[i][3];
                    sum += b[i];
                }
                const size_t index = size_t(y) * width_ + size_t(x);
                if (z >= depth_[index])
                    continue;
                depth_[index] = z;
                field_.mask.covered[index] = 1;
                if (!withField) {
                    field_.angleA[index] = field_.angleB[index] =
                        std::numeric_limits<float>::quiet_NaN();
                    continue;
                }
                Vec3 position{}, normal{}, direction{};
                for (size_t i = 0; i < 3; ++i) {
                    position = add(position, scale(v[i].position, b[i] / sum));
                    normal = add(normal, scale(v[i].normal, b[i] / sum));
                    direction = add(direction, scale(v[i].direction, b[i] / sum));
                }
                normal = normalized(normal);
                direction = normalized(sub(direction, scale(normal, dot(direction, normal))));
                field_.angleA[index] = screenAngle(position, direction);
                field_.angleB[index] = screenAngle(position, cross(normal, direction));
            }
    }

    ScreenField take() { return std::move(field_); }

private:
    static double edge(const std::array<double, 2>& a, const std::array<double, 2>& b,
                       const std::array<double, 2>& p) {
        return (b[0] - a[0]) * (p[1] - a[1]) - (b[1] - a[1]) * (p[0] - a[0]);
    }

    /// The screen direction, in [0, π), of a short step from `position` along `direction`.
    float screenAngle(const Vec3& position, const Vec3& direction) const {
        const double distance = std::sqrt(dot(sub(position, eye_), sub(position, eye_)));
        const Vec4 c =
            transform(viewProjection_, add(position, scale(direction, 1e-3 * distance)), 1);
        const double sx = (c[0] / c[3] + 1) * 0.5 * width_, sy = (c[1] / c[3] + 1) * 0.5 * height_;
        const Vec4 base = transform(viewProjection_, position, 1);
        const double bx = (base[0] / base[3] + 1) * 0.5 * width_;
        const double by = (base[1] / base[3] + 1) * 0.5 * height_;
        double angle = std::atan2(sy - by, sx - bx);
        angle = std::fmod(angle, std::numbers::pi);
        if (angle < 0)
            angle += std::numbers::pi;
        return float(angle);
    }

    uint32_t width_, height_;
    Mat4 viewProjection_;
    Vec3 eye_;
    std::vector<double> depth_;
    ScreenField field_;
};

} // namespace

bool ScreenField::hasField(uint32_t x, uint32_t y) const {
    return !std::isnan(angleA[size_t(y) * mask.width + x]);
}

ScreenField rasteriseField(std::span<const FieldMesh> meshes, const Camera& camera, uint32_t width,
                           uint32_t height) {
    Rasteriser rasteriser(camera, width, height);
    for (const FieldMesh& placed : meshes) {
        if (!placed.mesh)
            continue;
        const MeshData& mesh = *placed.mesh;
        const Mat4 model = toDouble(placed.model.data());
        const bool withField = placed.directions.size() == mesh.vertices.size();
        std::vector<WorldVertex> world(mesh.vertices.size());
        for (size_t i = 0; i < world.size(); ++i) {
            const Vertex& v = mesh.vertices[i];
            world[i].position =
                xyz(transform(model, {v.position[0], v.position[1], v.position[2]}, 1));
            world[i].normal = transformNormal(model, {v.normal[0], v.normal[1], v.normal[2]});
            if (withField && !std::isnan(placed.directions[i][0])) {
                const auto& d = placed.directions[i];
                world[i].direction = normalized(xyz(transform(model, {d[0], d[1], d[2]}, 0)));
                world[i].hasDirection = true;
            }
        }
        for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
            const uint32_t a = mesh.indices[t], b = mesh.indices[t + 1], c = mesh.indices[t + 2];
            if (a >= world.size() || b >= world.size() || c >= world.size())
                continue;
            rasteriser.triangle({world[a], world[b], world[c]}, placed.doubleSided);
        }
    }
    return rasteriser.take();
}

} // namespace hatch::mapping_quality
