// Posing arithmetic, in float like the GPU's.
#include "pose_math.hpp"

#include <cmath>

namespace hatch::assets {

Matrix4 identityMatrix() {
    return {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
}

Matrix4 multiply(const Matrix4& a, const Matrix4& b) {
    Matrix4 m{};
    for (size_t c = 0; c < 4; ++c)
        for (size_t r = 0; r < 4; ++r) {
            float sum = 0;
            for (size_t k = 0; k < 4; ++k)
                sum += a[k * 4 + r] * b[c * 4 + k];
            m[c * 4 + r] = sum;
        }
    return m;
}

Matrix4 composeTransform(const std::array<float, 3>& translation,
                         const std::array<float, 4>& rotation,
                         const std::array<float, 3>& scaling) {
    const auto [x, y, z, w] = rotation;
    // The rotation's columns, each scaled by its axis' scaling.
    const float columns[3][3] = {
        {1 - 2 * (y * y + z * z), 2 * (x * y + z * w), 2 * (x * z - y * w)},
        {2 * (x * y - z * w), 1 - 2 * (x * x + z * z), 2 * (y * z + x * w)},
        {2 * (x * z + y * w), 2 * (y * z - x * w), 1 - 2 * (x * x + y * y)},
    };
    Matrix4 m{};
    for (size_t c = 0; c < 3; ++c)
        for (size_t r = 0; r < 3; ++r)
            m[c * 4 + r] = columns[c][r] * scaling[c];
    m[12] = translation[0];
    m[13] = translation[1];
    m[14] = translation[2];
    m[15] = 1;
    return m;
}

std::array<float, 3> transformPoint(const Matrix4& m, const std::array<float, 3>& p) {
    std::array<float, 3> out{};
    for (size_t r = 0; r < 3; ++r)
        out[r] = m[r] * p[0] + m[4 + r] * p[1] + m[8 + r] * p[2] + m[12 + r];
    return out;
}

std::array<float, 4> slerp(const std::array<float, 4>& a, std::array<float, 4> b, float f) {
    float cosine = a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3];
    if (cosine < 0) { // q and -q are the same rotation: take the shorter way
        for (float& component : b)
            component = -component;
        cosine = -cosine;
    }
    float wa = 1 - f, wb = f; // nearly parallel: a normalised lerp is exact enough
    if (cosine < 0.9995f) {
        const float angle = std::acos(cosine);
        const float sine = std::sin(angle);
        wa = std::sin((1 - f) * angle) / sine;
        wb = std::sin(f * angle) / sine;
    }
    std::array<float, 4> q{};
    float length = 0;
    for (size_t i = 0; i < 4; ++i) {
        q[i] = wa * a[i] + wb * b[i];
        length += q[i] * q[i];
    }
    length = std::sqrt(length);
    if (length > 0)
        for (float& component : q)
            component /= length;
    return q;
}

std::array<float, 3> skinnedPosition(const Vertex& vertex, const VertexSkin& skin,
                                     std::span<const float> palette) {
    const std::array<float, 3> bind = {vertex.position[0], vertex.position[1], vertex.position[2]};
    std::array<float, 3> out{0, 0, 0};
    for (size_t k = 0; k < 4; ++k) {
        const size_t joint = skin.joints[k];
        if (skin.weights[k] == 0 || (joint + 1) * 16 > palette.size())
            continue;
        Matrix4 m{};
        for (size_t i = 0; i < 16; ++i)
            m[i] = palette[joint * 16 + i];
        const std::array<float, 3> moved = transformPoint(m, bind);
        for (size_t c = 0; c < 3; ++c)
            out[c] += skin.weights[k] * moved[c];
    }
    return out;
}

} // namespace hatch::assets
