#version 460
#extension GL_GOOGLE_include_directive : require
#include "render_common.glsl"

// TAM levels as tone pairs: layer k holds tone k - 1 (white for k = 0) in r and tone k in g,
// so one sample fetches both tones of a blend (engine/src/tam_layers.hpp).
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

// One tone pair (lighter, darker) with hardware trilinear filtering and implicit derivatives
// (always in quad-uniform control flow, see hatchAt); from the box-filter level on, the
// ordinary box-filtered mips take over over one level.
vec2 tamSample(sampler2DArray map, TamCoord c, float layer) {
    if (LOD_BIAS) // a bias operand costs lavapipe ~15% of the frame even when it is 0
        return texture(map, vec3(c.uv, layer), frame.sampling.x).rg;
    return texture(map, vec3(c.uv, layer)).rg;
}

vec2 tonePair(TamCoord c, float layer) {
    vec2 t = tamSample(tam, c, layer);
    if (!BOX_BLEND)
        return t;
    return mix(t, tamSample(boxTam, c, layer), c.boxWeight);
}

// Appendix B: with T tones the lookup range is split into T + 1 intervals; the brightest is
// pure white, each other blends two adjacent tones (white counting as the lightest).
// u = (1 - lookup) (T + 1) - 1: u <= 0 white, (0, 1] white → tone 0, (k, k + 1] tone k-1 → k.
float toneBlend(TamCoord c, float u) {
    float tones = frame.sampling.z;
    u = clamp(u, 0.0, tones);
    float k = max(ceil(u), 1.0) - 1.0; // the darker tone of the blend
    vec2 pair = tonePair(c, k);
    return mix(pair.x, pair.y, u - k);
}

// The blend at tone coordinate u on TAM coordinates uv, in the variant's tone path.
// The maximum of `v` over the pixel's 2×2 quad, from fine derivatives (in uniform control
// flow): a loop bound taken from it is the same for the whole quad, so implicit derivatives
// stay defined inside the loop. Exact for small integers.
float quadMax(float v) {
    float dx = dFdxFine(v); // right − left of the pixel's horizontal pair
    float alongX = max(v, (int(gl_FragCoord.x) & 1) == 1 ? v - dx : v + dx);
    float dy = dFdyFine(alongX); // bottom − top of its vertical pair
    return max(alongX, (int(gl_FragCoord.y) & 1) == 1 ? alongX - dy : alongX + dy);
}

float hatchAt(vec2 uv, float u) {
    TamCoord c = tamCoord(uv);
    if (SHADING_PATH != PATH_FILTERED)
        return toneBlend(c, u);
    // Ours: where the tone changes by more than one TAM column per pixel, the blend
    // box-filtered over the tone range the pixel spans, with samples at most one column
    // apart (up to frame.sampling.w), so the columns it crosses are blended instead of
    // skipped (thesis §6.5.1). Elsewhere it is the plain blend: one sample. A loop rather
    // than a branch: SIMD implementations (lavapipe) run both sides of a branch, but a loop
    // only as often as the most demanding pixel of a group needs. Its count comes from a
    // uniform, so the compiler cannot unroll it into branches.
    float span = fwidth(u);
    float needed = span > 1.0 ? min(ceil(span), frame.sampling.w) : 1.0;
    int samples = int(quadMax(needed));
    float step = span / float(samples);
    float first = u - 0.5 * step * float(samples - 1);
    float h = 0.0;
    for (int s = 0; s < samples; ++s)
        h += toneBlend(c, first + step * float(s));
    return h / float(samples);
}

// Object-space triplanar mapping: three planar projections blended by the normal, sharper
// than linear weights so most of the surface shows a single projection's strokes.
float hatchTriplanar(float u) {
    vec3 weights = pow(abs(normalize(inObjectNormal)), vec3(4.0));
    weights /= max(weights.x + weights.y + weights.z, 1e-6);
    vec3 p = inObject * draw.normalMatrix[0].w;
    return weights.x * hatchAt(p.zy, u) + weights.y * hatchAt(p.xz, u) +
           weights.z * hatchAt(p.xy, u);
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
        vec3 view = viewDirection(inWorld);
        for (uint i = 0u; i < frame.modes.w; ++i) {
            float diff, spec;
            lightTerms(i, inWorld, n, view, diff, spec);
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
    float h = TRIPLANAR ? hatchTriplanar(u) : hatchAt(inUv * draw.normalMatrix[0].w, u);

    // Colour hatching (thesis §5.2.1): hatch = h·bg + (1 − h)·fg.
    vec3 c = h * frame.hatchBackground.rgb + (1.0 - h) * frame.hatchForeground.rgb;
    if (SURFACE == SURFACE_AS_IS) // the texture shown as it is, under the strokes
        c *= surface.rgb;
    if (frame.flags.z != 0u)
        c *= objectColor;
    if (frame.flags.w != 0u)
        c *= lightColor;
    outColor = vec4(c, 1.0);
}
