// Shared declarations of the hatching renderer's shaders (GUIDE §5, thesis ch. 5–6).
#define MAX_LIGHTS 8

// Pipeline variant (specialization constants, see engine/src/render_variant.hpp): features a
// variant does not use are compiled out, so they cost nothing at run time.
#define PATH_PHONG 0u
#define PATH_PER_VERTEX 1u
#define PATH_PER_FRAGMENT 2u
#define PATH_FILTERED 3u
#define SURFACE_OFF 0u
#define SURFACE_AS_IS 1u
#define SURFACE_HATCHED 2u
layout(constant_id = 0) const uint SHADING_PATH = PATH_PER_FRAGMENT;
layout(constant_id = 1) const bool BOX_BLEND = false;  // crossfade to box-filtered mips
layout(constant_id = 2) const bool TRIPLANAR = false;  // object-space triplanar TAM mapping
layout(constant_id = 3) const uint SURFACE = SURFACE_OFF;
layout(constant_id = 4) const bool LOD_BIAS = false;   // a non-zero LOD bias to apply

struct Light {
    vec4 position;  // xyz position (point, spot) or the direction towards the light
                    // (directional); w = 1 for point and spot lights, 0 for directional
    vec4 direction; // xyz: unit direction a spot light points in
    vec4 color;     // rgb colour, a = intensity
    vec4 falloff;   // x: distance where attenuation begins (huge for directional), y: range,
                    // z/w: cosines of the spot cone's inner/outer edges (below -1: no cone)
};

layout(std140, set = 0, binding = 0) uniform Frame {
    mat4 view;
    mat4 projection;
    vec4 cameraPosition;
    vec4 ambient;           // rgb colour, a = strength
    vec4 hatchForeground;   // rgb
    vec4 hatchBackground;   // rgb
    vec4 strengths;         // x diffuse, y specular, z specular index, w unused (tiling is
                            // per item: draw.normalMatrix[0].w)
    vec4 sampling;          // x LOD bias, y box-filter level, z tone count, w unused
    uvec4 modes;            // x lookup source, y light combine, z tone evaluation, w light count
    uvec4 flags;            // x unused, y object colour in lookup, z show object colour,
                            // w show light colours
    vec4 outline;           // rgb colour, a = width in pixels
    vec4 viewport;          // xy size in pixels
    Light lights[MAX_LIGHTS];
} frame;

layout(push_constant) uniform Draw {
    mat4 model;
    vec4 objectColor;
    vec4 normalMatrix[3]; // columns of the inverse transpose of the model's upper 3×3;
                          // normalMatrix[0].w: the item's TAM tiling
} draw;

vec3 worldNormal(vec3 n) {
    return normalize(mat3(draw.normalMatrix[0].xyz, draw.normalMatrix[1].xyz,
                          draw.normalMatrix[2].xyz) * n);
}

#define LOOKUP_DIFFUSE 0u
#define LOOKUP_SPECULAR 1u
#define LOOKUP_BOTH 2u
#define COMBINE_MAX 0u
#define COMBINE_SUM 1u

// Strength of a light at world position p (intensity × attenuation × spot cone), and the
// unit direction towards it. One branch-free form for every light type (the packing in
// engine/src/render_uniforms.cpp makes the terms that do not apply equal 1), so SIMD
// implementations do not evaluate every type's code for every light.
float lightStrength(Light light, vec3 p, out vec3 toLight) {
    vec3 d = light.position.xyz - p * light.position.w;
    float dist = length(d);
    toLight = d / max(dist, 1e-6);
    // Full strength up to falloff.x, fading smoothly to zero at the range falloff.y.
    float start = light.falloff.x;
    float span = max(light.falloff.y - start, 1e-6);
    float beyond = max(dist - start, 0.0);
    float attenuation = smoothstep(0.0, 1.0, 1.0 - (beyond * beyond) / (span * span));
    float cone = smoothstep(light.falloff.w, light.falloff.z, dot(-toLight, light.direction.xyz));
    return light.color.a * attenuation * cone;
}

// Per-light diffuse and specular terms at p with normal n and unit direction to the viewer
// `view` (thesis §5.1).
void lightTerms(uint i, vec3 p, vec3 n, vec3 view, out float diff, out float spec) {
    vec3 toLight;
    float strength = lightStrength(frame.lights[i], p, toLight);
    float nl = dot(toLight, n);
    diff = max(0.0, nl) * strength * frame.strengths.x;
    vec3 r = reflect(-toLight, n);
    spec = nl > 0.0 ? pow(max(0.0, dot(r, view)), frame.strengths.z) * strength * frame.strengths.y
                    : 0.0;
}

vec3 viewDirection(vec3 p) {
    return normalize(frame.cameraPosition.xyz - p);
}

// The hatch lookup value (0 dark … 1 fully lit; may exceed 1 with sums) and the weighted
// light colour at p.
float hatchLookup(vec3 p, vec3 n, vec3 objectColor, out vec3 lightColor) {
    float value = 0.0;
    vec3 tint = vec3(0.0);
    float weight = 0.0;
    vec3 view = viewDirection(p);
    for (uint i = 0u; i < frame.modes.w; ++i) {
        float diff, spec;
        lightTerms(i, p, n, view, diff, spec);
        float v = frame.modes.x == LOOKUP_DIFFUSE ? diff
                  : (frame.modes.x == LOOKUP_SPECULAR ? spec : diff + spec);
        value = frame.modes.y == COMBINE_MAX ? max(value, v) : value + v;
        tint += frame.lights[i].color.rgb * v;
        weight += v;
    }
    lightColor = weight > 0.0 ? tint / weight : vec3(1.0);
    if (frame.flags.y != 0u) // object colour in the lookup: darker colours, darker tones
        value *= dot(objectColor, vec3(0.2126, 0.7152, 0.0722));
    return value + frame.ambient.a;
}
