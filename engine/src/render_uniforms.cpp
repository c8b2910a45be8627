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

} // namespace

Result<FrameUniforms> packFrame(const FrameParams& frame, uint32_t toneCount) {
    if (frame.lights.size() > kMaxLights)
        return makeError(std::to_string(frame.lights.size()) + " lights given; at most " +
                         std::to_string(kMaxLights) + " are supported");
    const Shading& s = frame.shading;
    if (!(s.specularIndex > 0) || !std::isfinite(s.tiling) || !std::isfinite(s.lodBias))
        return makeError("shading parameters must be finite and the specular index positive");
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
    u.strengths[3] = s.tiling;
    u.sampling[0] = s.lodBias;
    u.sampling[1] = s.boxFilterLevel;
    u.sampling[2] = float(toneCount);
    u.modes[0] = uint32_t(s.lookup);
    u.modes[1] = uint32_t(s.combine);
    u.modes[2] = uint32_t(s.tone);
    u.modes[3] = uint32_t(frame.lights.size());
    u.flags[0] = s.plainPhong ? 1u : 0u;
    u.flags[1] = s.objectColorInLookup ? 1u : 0u;
    u.flags[2] = s.showObjectColor ? 1u : 0u;
    u.flags[3] = s.showLightColors ? 1u : 0u;
    for (size_t i = 0; i < frame.lights.size(); ++i) {
        const Light& l = frame.lights[i];
        LightUniform& out = u.lights[i];
        copy3(out.position, l.position, float(uint32_t(l.type)));
        copy3(out.direction, l.direction, 0);
        copy3(out.color, l.color, l.intensity);
        out.falloff[0] = l.attenuationStart;
        out.falloff[1] = std::max(l.range, l.attenuationStart + 1e-4f);
        out.falloff[2] = l.spotInnerCos;
        out.falloff[3] = std::min(l.spotOuterCos, l.spotInnerCos - 1e-4f);
    }
    return u;
}

} // namespace hatch::detail
