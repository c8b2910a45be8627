#version 460
#extension GL_GOOGLE_include_directive : require
#include "render_common.glsl"

// TAM levels as tone pairs: layer k holds tone k - 1 (white for k = 0) in r, tone k in g, and
// both filtered across two columns in b and a (engine/src/tam_layers.hpp), so one sample
// fetches both tones of a blend and their tone-filtered versions.
layout(set = 0, binding = 1) uniform sampler2DArray tam;
layout(set = 0, binding = 2) uniform sampler2DArray boxTam; // the same, box-filtered mips
layout(set = 1, binding = 0) uniform sampler2D surfaceTexture;

layout(location = 0) in vec3 inWorld;
layout(location = 1) in vec3 inNormal;
layout(location = 2) in vec2 inUv;
layout(location = 3) in vec4 inVertexLookup;
layout(location = 4) in vec3 inObject;
layout(location = 5) in vec3 inObjectNormal;

layout(location = 0) out vec4 outColor;

// Where the TAM is sampled: coordinates and the weight of the box-filtered mips (§6.2.5).
struct TamCoord {
    vec2 uv;
    float boxWeight;
};

TamCoord tamCoord(vec2 uv) {
    TamCoord c;
    c.uv = uv;
    c.boxWeight = 0.0;
    if (BOX_BLEND) {
        float lod = textureQueryLod(tam, uv).y + frame.sampling.x;
        c.boxWeight = clamp(lod - frame.sampling.y + 0.5, 0.0, 1.0);
    }
    return c;
}

// One tone pair (lighter, darker; rg sharp, ba filtered across tones) with hardware
// trilinear filtering; from the box-filter level on, the ordinary box-filtered mips take over
// over one level.
vec4 tamSample(sampler2DArray map, TamCoord c, float layer) {
    if (LOD_BIAS) // a bias operand costs lavapipe ~15% of the frame even when it is 0
        return texture(map, vec3(c.uv, layer), frame.sampling.x);
    return texture(map, vec3(c.uv, layer));
}

vec4 tonePair(TamCoord c, float layer) {
    vec4 t = tamSample(tam, c, layer);
    if (!BOX_BLEND)
        return t;
    return mix(t, tamSample(boxTam, c, layer), c.boxWeight);
}

// Appendix B: with T tones the lookup range is split into T + 1 intervals; the brightest is
// pure white, each other blends two adjacent tones (white counting as the lightest).
// u = (1 - lookup) (T + 1) - 1: u <= 0 white, (0, 1] white → tone 0, (k, k + 1] tone k-1 → k.
//
// The filtered path (ours) also mixes in the blend box-filtered across the tone range the
// pixel spans (fwidth of u, in columns): where that exceeds one column, per-fragment tone
// would skip columns and cut strokes into dots (thesis §6.5.1). The ba channels hold the
// blend filtered over two columns; it is mixed in by `filterWeight` (see main).
float hatchAt(vec2 uv, float u, float filterWeight) {
    TamCoord c = tamCoord(uv);
    float tones = frame.sampling.z;
    float clamped = clamp(u, 0.0, tones);
    float k = max(ceil(clamped), 1.0) - 1.0; // the darker tone of the blend
    vec4 pair = tonePair(c, k);
    float w = clamped - k;
    float sharp = mix(pair.r, pair.g, w);
    if (SHADING_PATH != PATH_FILTERED)
        return sharp;
    float filtered = mix(pair.b, pair.a, w);
    // Below the lightest tone the two-column window slides into white paper: all white once
    // it lies a column below (u = -1).
    filtered = u < 0.0 ? mix(1.0, filtered, clamp(1.0 + u, 0.0, 1.0)) : filtered;
    return mix(sharp, filtered, filterWeight);
}

// Object-space triplanar mapping: three planar projections blended by the normal, sharper
// than linear weights so most of the surface shows a single projection's strokes.
float hatchTriplanar(float u, float filterWeight) {
    vec3 weights = pow(abs(normalize(inObjectNormal)), vec3(4.0));
    weights /= max(weights.x + weights.y + weights.z, 1e-6);
    vec3 p = inObject * draw.normalMatrix[0].w;
    return weights.x * hatchAt(p.zy, u, filterWeight) +
           weights.y * hatchAt(p.xz, u, filterWeight) +
           weights.z * hatchAt(p.xy, u, filterWeight);
}

void main() {
    vec3 n = normalize(inNormal);
    if (!gl_FrontFacing)
        n = -n;
    vec4 surface = SURFACE != SURFACE_OFF ? texture(surfaceTexture, inUv) : vec4(1.0);
    vec3 objectColor = draw.objectColor.rgb;

    if (SHADING_PATH == PATH_PHONG) { // plain Phong, for comparison
        vec3 albedo = objectColor * surface.rgb;
        vec3 c = frame.ambient.rgb * frame.ambient.a * albedo;
        Viewer viewer = viewerAt(inWorld, n);
        for (uint i = 0u; i < LIGHT_COUNT; ++i) {
            float diff, spec;
            lightTerms(i, inWorld, n, viewer, diff, spec);
            c += (diff * albedo + spec) * frame.lights[i].color.rgb;
        }
        outColor = vec4(c, 1.0);
        return;
    }

    vec3 lightColor;
    float lookup;
    if (SHADING_PATH == PATH_PER_VERTEX) {
        lookup = inVertexLookup.x;
        lightColor = inVertexLookup.yzw;
    } else {
        lookup = hatchLookup(inWorld, n, objectColor, lightColor);
    }
    if (SURFACE == SURFACE_HATCHED) // the texture drawn in hatching: dark texels, dark tones
        lookup *= dot(surface.rgb, vec3(0.2126, 0.7152, 0.0722));

    float u = (1.0 - lookup) * (frame.sampling.z + 1.0) - 1.0;
    // Filtered path: the tone-filtered blend is mixed in as the pixel's tone span goes from
    // one column (none) to two (all).
    float filterWeight =
        SHADING_PATH == PATH_FILTERED ? clamp(fwidth(u) - 1.0, 0.0, 1.0) : 0.0;
    float h = TRIPLANAR ? hatchTriplanar(u, filterWeight)
                        : hatchAt(inUv * draw.normalMatrix[0].w, u, filterWeight);

    // Colour hatching (thesis §5.2.1): hatch = h·bg + (1 − h)·fg.
    vec3 c = h * frame.hatchBackground.rgb + (1.0 - h) * frame.hatchForeground.rgb;
    if (SURFACE == SURFACE_AS_IS) // the texture shown as it is, under the strokes
        c *= surface.rgb;
    if (frame.flags.z != 0u)
        c *= objectColor;
    if (LIGHT_COLORS)
        c *= lightColor;
    outColor = vec4(c, 1.0);
}
