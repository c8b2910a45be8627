// Shared declarations of the hatching renderer's shaders (GUIDE §5, thesis ch. 5–6).
#define MAX_LIGHTS 8

struct Light {
    vec4 position;  // xyz; w = type: 0 directional, 1 point, 2 spot
    vec4 direction; // xyz: direction the light travels (directional, spot)
    vec4 color;     // rgb colour, a = intensity
    vec4 falloff;   // x: distance where attenuation begins, y: range, z/w: spot cos inner/outer
};

layout(std140, set = 0, binding = 0) uniform Frame {
    mat4 view;
    mat4 projection;
    vec4 cameraPosition;
    vec4 ambient;           // rgb colour, a = strength
    vec4 hatchForeground;   // rgb
    vec4 hatchBackground;   // rgb
    vec4 strengths;         // x diffuse, y specular, z specular index, w texture tiling
    vec4 sampling;          // x LOD bias, y box-filter level, z tone count, w unused
    uvec4 modes;            // x lookup source, y light combine, z tone evaluation, w light count
    uvec4 flags;            // x plain Phong, y object colour in lookup, z show object colour,
                            // w show light colours
    Light lights[MAX_LIGHTS];
} frame;

layout(push_constant) uniform Draw {
    mat4 model;
    vec4 objectColor;
} draw;

#define LOOKUP_DIFFUSE 0u
#define LOOKUP_SPECULAR 1u
#define LOOKUP_BOTH 2u
#define COMBINE_MAX 0u
#define COMBINE_SUM 1u
#define TONE_PER_VERTEX 0u
#define TONE_PER_FRAGMENT 1u
#define TONE_FILTERED 2u

// Strength of light i at world position p (intensity × attenuation × spot cone).
float lightStrength(Light light, vec3 p, out vec3 toLight) {
    uint type = uint(light.position.w);
    if (type == 0u) {
        toLight = normalize(-light.direction.xyz);
        return light.color.a;
    }
    vec3 d = light.position.xyz - p;
    float dist = length(d);
    toLight = d / max(dist, 1e-6);
    // Full strength up to falloff.x, fading smoothly to zero at the range falloff.y.
    float start = light.falloff.x;
    float span = max(light.falloff.y - start, 1e-6);
    float beyond = max(dist - start, 0.0);
    float attenuation = smoothstep(0.0, 1.0, 1.0 - (beyond * beyond) / (span * span));
    if (type == 2u) {
        float c = dot(-toLight, normalize(light.direction.xyz));
        attenuation *= smoothstep(light.falloff.w, light.falloff.z, c);
    }
    return light.color.a * attenuation;
}

// Per-light diffuse and specular terms at p with normal n (thesis §5.1).
void lightTerms(uint i, vec3 p, vec3 n, out float diff, out float spec) {
    vec3 toLight;
    float strength = lightStrength(frame.lights[i], p, toLight);
    vec3 view = normalize(frame.cameraPosition.xyz - p);
    diff = max(0.0, dot(toLight, n)) * strength * frame.strengths.x;
    vec3 r = reflect(-toLight, n);
    spec = dot(toLight, n) > 0.0
               ? pow(max(0.0, dot(r, view)), frame.strengths.z) * strength * frame.strengths.y
               : 0.0;
}

// The hatch lookup value (0 dark … 1 fully lit; may exceed 1 with sums) and the weighted
// light colour at p.
float hatchLookup(vec3 p, vec3 n, vec3 objectColor, out vec3 lightColor) {
    float value = 0.0;
    vec3 tint = vec3(0.0);
    float weight = 0.0;
    for (uint i = 0u; i < frame.modes.w; ++i) {
        float diff, spec;
        lightTerms(i, p, n, diff, spec);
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
