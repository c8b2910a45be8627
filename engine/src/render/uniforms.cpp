#include "render/uniforms.hpp"

#include "render/variant.hpp"

#include <algorithm>
#include <bit>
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

bool finite3(const float* v) {
    return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]);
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

Result<ViewUniforms> packView(const FrameParams& frame, VkExtent2D extent) {
    if (frame.lights.size() > kMaxLights)
        return makeError(std::to_string(frame.lights.size()) + " lights given; at most " +
                         std::to_string(kMaxLights) + " are supported");
    for (const Light& l : frame.lights) {
        if (!knownLightType(l))
            return makeError("a light has an unknown type " + std::to_string(uint32_t(l.type)));
        const float* d = l.direction;
        const float lengthSquared = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
        if (l.type != LightType::Point && !(lengthSquared > 1e-12f && std::isfinite(lengthSquared)))
            return makeError("a directional or spot light needs a finite, non-zero direction");
        if (!finite3(l.position) || !finite3(l.color) || !std::isfinite(l.intensity) ||
            !std::isfinite(l.attenuationStart) || !std::isfinite(l.range))
            return makeError("a light has a value that is not finite");
    }
    if (!finite3(frame.ambientColor) || !std::isfinite(frame.ambientStrength))
        return makeError("the ambient colour and strength must be finite");
    ViewUniforms u{};
    std::memcpy(u.view, frame.camera.view, sizeof u.view);
    std::memcpy(u.projection, frame.camera.projection, sizeof u.projection);
    copy3(u.cameraPosition, frame.camera.position, 1);
    copy3(u.ambient, frame.ambientColor, frame.ambientStrength);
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

Result<MaterialRecord> packMaterial(const Material& m, const TamShape& tam, uint32_t index) {
    const std::string name = "material " + std::to_string(index);
    if (!(m.specularIndex > 0) || !std::isfinite(m.specularIndex))
        return makeError(name + ": the specular index must be finite and positive");
    if (!std::isfinite(m.diffuseStrength) || !std::isfinite(m.specularStrength) ||
        !std::isfinite(m.ambientScale) || !std::isfinite(m.lodBias) ||
        !finite3(m.hatchForeground) || !finite3(m.hatchBackground) || !finite3(m.outlineColor))
        return makeError(name + ": every strength, colour and the LOD bias must be finite");
    if (!(m.tiling > 0) || !std::isfinite(m.tiling))
        return makeError(name + ": the tiling must be finite and positive");
    if (!(m.outlineWidth >= 0) || !std::isfinite(m.outlineWidth))
        return makeError(name + ": the outline width must be finite and not negative");
    if (uint32_t(m.lookup) > 2 || uint32_t(m.combine) > 1 || uint32_t(m.tone) > 3 ||
        uint32_t(m.surface) > 2 || uint32_t(m.mapping) > 3 || uint32_t(m.boxFilterTransition) > 1 ||
        uint32_t(m.tilingUnit) > 1)
        return makeError(name + ": an option has a value outside its enum");
    if (m.lookup == LookupSource::Specular && m.specularStrength == 0.0f)
        return makeError(name + ": a specular lookup with specular strength 0 would draw "
                                "every pixel at the darkest tone");
    if (m.hatching && m.boxFilterCellSize != 0 &&
        (!std::has_single_bit(m.boxFilterCellSize) || m.boxFilterCellSize > tam.size))
        return makeError(name + ": boxFilterCellSize " + std::to_string(m.boxFilterCellSize) +
                         " is not a power of two up to the TAM's size " + std::to_string(tam.size));
    MaterialRecord r{};
    copy3(r.hatchForeground, m.hatchForeground, 0);
    copy3(r.hatchBackground, m.hatchBackground, 0);
    r.strengths[0] = m.diffuseStrength;
    r.strengths[1] = m.specularStrength;
    r.strengths[2] = m.specularIndex;
    r.strengths[3] = m.ambientScale;
    r.sampling[0] = m.lodBias;
    r.sampling[1] = boxFilterFirstMip(m, tam.size);
    r.sampling[2] = float(tam.tones);
    r.sampling[3] = m.boxFilterTransition == BoxFilterTransition::Hard ? 1.0f : 0.0f;
    r.modes[0] = uint32_t(m.lookup);
    r.modes[1] = uint32_t(m.combine);
    r.modes[2] = (m.objectColorInLookup ? kMaterialObjectColorInLookup : 0u) |
                 (m.showObjectColor ? kMaterialShowObjectColor : 0u);
    copy3(r.outline, m.outlineColor, m.outlineWidth);
    return r;
}

Result<DrawPush> packDraw(const DrawItem& item, float defaultTiling, float unitScale) {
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
    if (!std::isfinite(item.tiling) || item.tiling < 0)
        return makeError("draw item tiling must be finite and not negative (0: the material's)");
    p.normalMatrix[3] = (item.tiling == 0.0f ? defaultTiling : item.tiling) * unitScale;
    return p;
}

} // namespace hatch::detail
