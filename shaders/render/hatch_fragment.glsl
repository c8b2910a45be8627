// The hatching fragment shader (hatch.frag; hatch_weights.frag defines TONE_WEIGHTS for
// Praun's per-vertex blend weights; the *_colors.frag forms define VERTEX_COLORS: the object
// colour interpolated from the vertices' colours).
#include "render_common.glsl"

// The item's TAM as tone pairs: layer k holds tone k - 1 (white for k = 0) in r, tone k in g,
// and both filtered across two columns in b and a (engine/src/resources/tam_layers.hpp), so
// one sample fetches both tones of a blend and their tone-filtered versions.
layout(set = 1, binding = 0) uniform sampler2DArray tam;
layout(set = 1, binding = 1) uniform sampler2DArray boxTam; // the same, box-filtered mips
layout(set = 2, binding = 0) uniform sampler2D surfaceTexture;

layout(location = 0) in vec3 inWorld;
layout(location = 1) in vec3 inNormal;
layout(location = 2) in vec2 inUv;
layout(location = 3) in vec4 inVertexLookup;
layout(location = 4) in vec3 inObject;
layout(location = 5) in vec3 inObjectNormal;
layout(location = 6) in vec4 inPatchCoords;
layout(location = 7) in vec2 inPatchWeights;
layout(location = SECOND_SLOT_LOCATION) flat in float inSecondSlot; // 0: one slot
#ifdef TONE_WEIGHTS
#include "tone_weights.glsl"
layout(location = 8) in vec4 inLighterWeights[TONE_WEIGHT_VECS];
layout(location = 8 + TONE_WEIGHT_VECS) in vec4 inDarkerWeights[TONE_WEIGHT_VECS];
#if SECOND_SLOT_LOCATION < 8 + 2 * TONE_WEIGHT_VECS
#error "SECOND_SLOT_LOCATION overlaps the tone weights"
#endif
#endif

#ifdef VERTEX_COLORS
layout(location = OBJECT_COLOR_LOCATION) in vec3 inObjectColor;
#endif

layout(location = 0) out vec4 outColor;

MaterialRecord material;

// Where the TAM is sampled: coordinates and the weight of the box-filtered mips (thesis
// §6.2.5).
struct TamCoord {
    vec2 uv;
    float boxWeight;
};

TamCoord tamCoord(vec2 uv) {
    TamCoord c;
    c.uv = uv;
    c.boxWeight = 0.0;
    if (BOX_BLEND) {
        // sampling.y: the first mip whose cells are replaced. Crossfade over the level above
        // it; a hard switch where the nearest mip is a replaced one.
        float lod = textureQueryLod(tam, uv).y + material.sampling.x;
        float first = material.sampling.y;
        c.boxWeight = material.sampling.w != 0.0 ? step(first - 0.5, lod)
                                                 : clamp(lod - first + 1.0, 0.0, 1.0);
    }
    return c;
}

// One tone pair (lighter, darker; rg sharp, ba filtered across tones) with hardware
// trilinear (or anisotropic) filtering. Always in uniform control flow (implicit derivatives).
vec4 tamSample(sampler2DArray map, TamCoord c, float layer) {
    if (LOD_BIAS) // a bias operand costs lavapipe ~15% of the frame even when it is 0
        return texture(map, vec3(c.uv, layer), material.sampling.x);
    return texture(map, vec3(c.uv, layer));
}

vec4 tonePair(TamCoord c, float layer) {
    vec4 t = tamSample(tam, c, layer);
    if (!BOX_BLEND)
        return t;
    return mix(t, tamSample(boxTam, c, layer), c.boxWeight);
}

#ifdef TONE_WEIGHTS
// Praun's blend: each vertex's weights lie in one layer, so a face's lie in at most three. The
// fragment finds the (up to) three layers with weight and samples exactly those three times;
// an unused slot has zero weight.
float hatchAt(vec2 uv, float u, float filterWeight) {
    TamCoord c = tamCoord(uv);
    ivec3 layer = ivec3(0);
    vec3 lighter = vec3(0.0), darker = vec3(0.0);
    int found = 0;
    // A constant trip count: the loop unrolls and reads the weights with constant indices; the
    // slots are chosen by selects, not by indexing (which would spill to memory).
    for (int i = 0; i < TONE_WEIGHT_VECS; ++i) {
        vec4 l = max(inLighterWeights[i], vec4(0.0)), d = max(inDarkerWeights[i], vec4(0.0));
        for (int e = 0; e < 4; ++e) {
            bool take = l[e] + d[e] > 0.0 && found < 3;
            bvec3 slot = bvec3(take && found == 0, take && found == 1, take && found == 2);
            layer = mix(layer, ivec3(4 * i + e), slot);
            lighter = mix(lighter, vec3(l[e]), slot);
            darker = mix(darker, vec3(d[e]), slot);
            found += take ? 1 : 0;
        }
    }
    float h = 0.0;
    for (int s = 0; s < 3; ++s) {
        vec4 pair = tonePair(c, float(layer[s]));
        h += lighter[s] * pair.r + darker[s] * pair.g;
    }
    return h;
}
#else
// The Appendix B blend at tone coordinate u (toneCoordinate). The filtered path (ours) also
// mixes in the blend box-filtered across the tone range the pixel spans (fwidth of u, in
// columns): where that exceeds one column, per-fragment tone would skip columns and cut
// strokes into dots (thesis §6.5.1). The ba channels hold the blend filtered over two
// columns; it is mixed in by `filterWeight` (see main).
float hatchAt(vec2 uv, float u, float filterWeight) {
    TamCoord c = tamCoord(uv);
    float tones = material.sampling.z;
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
#endif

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

// Field mapping (docs/form_mapping.md): the triangle's two lapped patches, each a TAM lookup
// in coordinates aligned with the surface's cross field, blended by their splotch weights
// raised to the 16th power, so that one patch shows almost everywhere and the changeover
// between two is short (lapped textures paste one patch over the other). Triangles where the
// second patch's share stays below 1/512 (hatch::form::StrokeMappingOptions::singleSlotShare)
// draw with the first alone: one lookup. The flag is flat, so the whole primitive, helper
// invocations included, takes the same branch and implicit derivatives stay defined.
float hatchField(float u, float filterWeight) {
    float tiling = draw.normalMatrix[0].w;
    float first = hatchAt(inPatchCoords.xy * tiling, u, filterWeight);
    if (inSecondSlot == 0.0)
        return first;
    vec2 w = max(inPatchWeights, vec2(0.0));
    w *= w; // ^2
    w *= w; // ^4
    w *= w; // ^8
    w *= w; // ^16
    float second = w.y / max(w.x + w.y, 1e-20);
    return mix(first, hatchAt(inPatchCoords.zw * tiling, u, filterWeight), second);
}

void main() {
    material = itemMaterial();
    vec3 n = normalize(inNormal);
    if (!gl_FrontFacing)
        n = -n;
    vec4 surface = SURFACE != SURFACE_OFF ? texture(surfaceTexture, inUv) : vec4(1.0);
    if (ALPHA_CUTOUT && texture(surfaceTexture, inUv).a < uintBitsToFloat(material.modes.w))
        discard;
#ifdef VERTEX_COLORS
    vec3 objectColor = inObjectColor;
#else
    vec3 objectColor = draw.objectColor.rgb;
#endif

    vec3 lightColor;
    float lookup;
    if (SHADING_PATH == PATH_PER_VERTEX || SHADING_PATH == PATH_INTERPOLATED_LOOKUP) {
        lookup = inVertexLookup.x;
        lightColor = inVertexLookup.yzw;
    } else {
        lookup = hatchLookup(material, inWorld, n, objectColor, lightColor);
    }
    if (SURFACE == SURFACE_HATCHED) // the texture drawn in hatching: dark texels, dark tones
        lookup *= dot(surface.rgb, vec3(0.2126, 0.7152, 0.0722));

    float h;
    if (SHADING_PATH == PATH_NO_HATCH) {
        // Without hatching: the same lookup value as a continuous tone.
        h = clamp(lookup, 0.0, 1.0);
    } else {
        float u = toneCoordinate(lookup, material.sampling.z);
        // Filtered path: the tone-filtered blend is mixed in as the pixel's tone span goes
        // from one column (none) to two (all).
        float filterWeight =
            SHADING_PATH == PATH_FILTERED ? clamp(fwidth(u) - 1.0, 0.0, 1.0) : 0.0;
        h = FIELD       ? hatchField(u, filterWeight)
            : TRIPLANAR ? hatchTriplanar(u, filterWeight)
                        : hatchAt(inUv * draw.normalMatrix[0].w, u, filterWeight);
    }

    // Colour hatching (thesis §5.2.1): hatch = h·bg + (1 − h)·fg.
    vec3 c = h * material.hatchBackground.rgb + (1.0 - h) * material.hatchForeground.rgb;
    if (SURFACE == SURFACE_AS_IS) // the texture shown as it is, under the strokes
        c *= surface.rgb;
    if ((material.modes.z & MATERIAL_SHOW_OBJECT_COLOR) != 0u)
        c *= objectColor;
    if (LIGHT_COLORS)
        c *= lightColor;
    outColor = vec4(c, 1.0);
}
