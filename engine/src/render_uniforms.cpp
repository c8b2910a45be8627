#include "render_uniforms.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>

namespace hatch::detail {

namespace {

void copy3(float* dst, const float* src, float w) {
    dst[0] = src[0];
    dst[1] = src[1];
    dst[2] = src[2];
    dst[3] = w;
}

// Each type's terms in the form its shader code uses (lightStrength in render_common.glsl).
void packLight(const Light& l, LightUniform& out) {
    const float* d = l.direction;
    const float length = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    const float unit[3] = {d[0] / length, d[1] / length, d[2] / length};
    copy3(out.color, l.color, l.intensity);
    if (l.type == LightType::Directional) {
        const float towards[3] = {-unit[0], -unit[1], -unit[2]};
        copy3(out.position, towards, 0);
        return;
    }
    copy3(out.position, l.position, 1);
    // Full strength up to attenuationStart, fading to zero at the range.
    const float span = std::max(l.range - l.attenuationStart, 1e-4f);
    out.falloff[0] = l.attenuationStart;
    out.falloff[1] = 1.0f / (span * span);
    if (l.type == LightType::Spot) {
        // The cone's smoothstep from the outer edge (0) to the inner one (1), as cos · z + w.
        copy3(out.direction, unit, 0);
        const float width = std::max(l.spotInnerCos - l.spotOuterCos, 1e-4f);
        out.falloff[2] = 1.0f / width;
        out.falloff[3] = -(l.spotInnerCos - width) / width;
    }
}

} // namespace

Result<FrameUniforms> packFrame(const FrameParams& frame, uint32_t toneCount, VkExtent2D extent) {
    if (frame.lights.size() > kMaxLights)
        return makeError(std::to_string(frame.lights.size()) + " lights given; at most " +
                         std::to_string(kMaxLights) + " are supported");
    const Shading& s = frame.shading;
    if (!(s.specularIndex > 0) || !std::isfinite(s.tiling) || !std::isfinite(s.lodBias))
        return makeError("shading parameters must be finite and the specular index positive");
    for (const Light& l : frame.lights) {
        if (!knownLightType(l))
            return makeError("a light has an unknown type " + std::to_string(uint32_t(l.type)));
        const float* d = l.direction;
        const float lengthSquared = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
        if (l.type != LightType::Point && !(lengthSquared > 1e-12f && std::isfinite(lengthSquared)))
            return makeError("a directional or spot light needs a finite, non-zero direction");
    }
    if (!(s.outlineWidth >= 0) || !std::isfinite(s.outlineWidth))
        return makeError("the outline width must be finite and not negative");
    FrameUniforms u{};
    std::memcpy(u.view, frame.camera.view, sizeof u.view);
    std::memcpy(u.projection, frame.camera.projection, sizeof u.projection);
    copy3(u.cameraPosition, frame.camera.position, 1);
    copy3(u.ambient, s.ambientColor, s.ambientStrength);
    copy3(u.hatchForeground, s.hatchForeground, 1);
    copy3(u.hatchBackground, s.hatchBackground, 1);
    u.strengths[0] = s.diffuseStrength;
    u.strengths[1] = s.specularStrength;
    u.strengths[2] = s.specularIndex;
    u.sampling[0] = s.lodBias;
    u.sampling[1] = s.boxFilterLevel;
    u.sampling[2] = float(toneCount);
    u.modes[0] = uint32_t(s.lookup);
    u.modes[1] = uint32_t(s.combine);
    u.modes[2] = uint32_t(s.tone);
    u.flags[1] = s.objectColorInLookup ? 1u : 0u;
    u.flags[2] = s.showObjectColor ? 1u : 0u;
    copy3(u.outline, s.outlineColor, s.outlineWidth);
    u.viewport[0] = float(extent.width);
    u.viewport[1] = float(extent.height);
    // Sorted by type, as the shaders' light loops expect (render_common.glsl): directional,
    // point, spot. The order of lights doesn't change the image (max and sum commute).
    size_t next = 0;
    for (LightType type : {LightType::Directional, LightType::Point, LightType::Spot})
        for (const Light& l : frame.lights)
            if (l.type == type)
                packLight(l, u.lights[next++]);
    return u;
}

Result<DrawPush> packDraw(const DrawItem& item, float defaultTiling) {
    DrawPush p{};
    std::memcpy(p.model, item.model, sizeof p.model);
    std::memcpy(p.objectColor, item.objectColor, sizeof p.objectColor);
    // inverse-transpose of the upper 3×3 = cofactor matrix / determinant. With column-major
    // m, a = column 0, b = column 1, c = column 2: the inverse's rows are (b×c, c×a, a×b)/det,
    // so the inverse-transpose's columns are those cross products.
    const float* m = item.model;
    const float a[3] = {m[0], m[1], m[2]}, b[3] = {m[4], m[5], m[6]}, c[3] = {m[8], m[9], m[10]};
    auto cross = [](const float* x, const float* y, float* out) {
        out[0] = x[1] * y[2] - x[2] * y[1];
        out[1] = x[2] * y[0] - x[0] * y[2];
        out[2] = x[0] * y[1] - x[1] * y[0];
    };
    float bc[3], ca[3], ab[3];
    cross(b, c, bc);
    cross(c, a, ca);
    cross(a, b, ab);
    const float det = a[0] * bc[0] + a[1] * bc[1] + a[2] * bc[2];
    if (!std::isfinite(det) || std::fabs(det) < 1e-20f)
        return makeError("draw item has a singular or non-finite model matrix");
    for (int i = 0; i < 3; ++i) {
        p.normalMatrix[0 + i] = bc[i] / det;
        p.normalMatrix[4 + i] = ca[i] / det;
        p.normalMatrix[8 + i] = ab[i] / det;
    }
    const float tiling = item.tiling == 0.0f ? defaultTiling : item.tiling;
    if (!std::isfinite(item.tiling) || item.tiling < 0)
        return makeError("draw item tiling must be finite and not negative (0: Shading::tiling)");
    p.normalMatrix[3] = tiling;
    return p;
}

} // namespace hatch::detail
