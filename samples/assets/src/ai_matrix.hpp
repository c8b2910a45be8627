// Matrices between assimp (row-major aiMatrix4x4) and hatch::assets (column-major Matrix4).
#pragma once

#include "hatch/assets/skeleton.hpp"

#include <assimp/matrix4x4.h>

namespace hatch::assets {

inline Matrix4 toMatrix4(const aiMatrix4x4& m) {
    Matrix4 out{};
    for (unsigned r = 0; r < 4; ++r)
        for (unsigned c = 0; c < 4; ++c)
            out[c * 4 + r] = m[r][c];
    return out;
}

inline aiMatrix4x4 toAiMatrix(const Matrix4& m) {
    aiMatrix4x4 out;
    for (unsigned r = 0; r < 4; ++r)
        for (unsigned c = 0; c < 4; ++c)
            out[r][c] = m[c * 4 + r];
    return out;
}

} // namespace hatch::assets
