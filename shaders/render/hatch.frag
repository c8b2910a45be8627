#version 460
#extension GL_GOOGLE_include_directive : require
#include "render_common.glsl"

layout(set = 0, binding = 1) uniform sampler2DArray tam;     // TAM levels, layers = tones
layout(set = 0, binding = 2) uniform sampler2DArray boxTam;  // same tones, box-filtered mips

layout(location = 0) in vec3 inWorld;
layout(location = 1) in vec3 inNormal;
layout(location = 2) in vec2 inUv;
layout(location = 3) in vec4 inVertexLookup;

layout(location = 0) out vec4 outColor;

// One tone layer sampled with hardware trilinear filtering and the LOD bias; below the
// box-filter level the ordinary box-filtered mips take over over one level (thesis §6.2.5).
float toneSample(vec2 uv, float layer, float boxWeight) {
    float t = texture(tam, vec3(uv, layer), frame.sampling.x).r;
    if (boxWeight <= 0.0)
        return t;
    return mix(t, texture(boxTam, vec3(uv, layer), frame.sampling.x).r, boxWeight);
}

// Appendix B: with T tones the lookup range is split into T + 1 intervals; the brightest is
// pure white, each other blends two adjacent tones (white counting as the lightest).
// u = (1 - lookup) (T + 1) - 1: u <= 0 white, (0, 1] white → tone 0, (k, k + 1] tone k-1 → k.
float toneBlend(vec2 uv, float u, float boxWeight) {
    float tones = frame.sampling.z;
    u = clamp(u, 0.0, tones);
    if (u <= 0.0)
        return 1.0;
    float k = min(ceil(u), tones); // darker tone index + 1
    float w = u - (k - 1.0);
    float darker = toneSample(uv, k - 1.0, boxWeight);
    float lighter = k >= 2.0 ? toneSample(uv, k - 2.0, boxWeight) : 1.0;
    return mix(lighter, darker, w);
}

void main() {
    vec3 n = normalize(inNormal);
    if (!gl_FrontFacing)
        n = -n;
    vec3 objectColor = draw.objectColor.rgb;

    if (frame.flags.x != 0u) { // plain Phong, for comparison
        vec3 c = frame.ambient.rgb * frame.ambient.a * objectColor;
        for (uint i = 0u; i < frame.modes.w; ++i) {
            float diff, spec;
            lightTerms(i, inWorld, n, diff, spec);
            c += (diff * objectColor + spec) * frame.lights[i].color.rgb;
        }
        outColor = vec4(c, 1.0);
        return;
    }

    vec3 lightColor;
    float lookup;
    if (frame.modes.z == TONE_PER_VERTEX) {
        lookup = inVertexLookup.x;
        lightColor = inVertexLookup.yzw;
    } else {
        lookup = hatchLookup(inWorld, n, objectColor, lightColor);
    }

    vec2 uv = inUv * frame.strengths.w;
    float lod = textureQueryLod(tam, uv).y + frame.sampling.x;
    float boxWeight = clamp(lod - frame.sampling.y + 0.5, 0.0, 1.0);
    float tones = frame.sampling.z;
    float u = (1.0 - lookup) * (tones + 1.0) - 1.0;

    float h;
    if (frame.modes.z == TONE_FILTERED) {
        // Ours: per-fragment tone, box-filtered over the tone range the pixel spans, so a
        // steep lookup gradient (more than one TAM column per pixel) blends the columns it
        // crosses instead of skipping them (the dots of thesis §6.5.1).
        float span = fwidth(u);
        if (span <= 1.0) {
            h = toneBlend(uv, u, boxWeight);
        } else {
            h = 0.0;
            for (int s = 0; s < 4; ++s)
                h += toneBlend(uv, u + span * ((float(s) + 0.5) / 4.0 - 0.5), boxWeight);
            h *= 0.25;
        }
    } else {
        h = toneBlend(uv, u, boxWeight);
    }

    // Colour hatching (thesis §5.2.1): hatch = h·bg + (1 − h)·fg.
    vec3 c = h * frame.hatchBackground.rgb + (1.0 - h) * frame.hatchForeground.rgb;
    if (frame.flags.z != 0u)
        c *= objectColor;
    if (frame.flags.w != 0u)
        c *= lightColor;
    outColor = vec4(c, 1.0);
}
