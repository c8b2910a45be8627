// Shared declarations of the hatching renderer's shaders (thesis "Real-Time Hatch Rendering",
// ch. 5–6; docs/rendering.md).
#define MAX_LIGHTS 8

// Pipeline variant (specialization constants, see engine/src/render/variant.hpp): features a
// variant does not use are compiled out, so they cost nothing at run time.
#define PATH_NO_HATCH 0u
#define PATH_PER_VERTEX 1u
#define PATH_PER_FRAGMENT 2u
#define PATH_FILTERED 3u
#define PATH_INTERPOLATED_LOOKUP 4u
#define SURFACE_OFF 0u
#define SURFACE_AS_IS 1u
#define SURFACE_HATCHED 2u
layout(constant_id = 0) const uint SHADING_PATH = PATH_PER_FRAGMENT;
layout(constant_id = 1) const bool BOX_BLEND = false;  // box-filtered mips may replace the TAM's
layout(constant_id = 2) const bool TRIPLANAR = false;  // object-space triplanar TAM mapping
layout(constant_id = 3) const uint SURFACE = SURFACE_OFF;
layout(constant_id = 4) const bool LOD_BIAS = false;   // a non-zero LOD bias to apply

// The view's lights, sorted by type: DIRECTIONAL_LIGHTS directional lights first, then
// POINT_LIGHTS point lights, then SPOT_LIGHTS spot lights (engine/src/render/uniforms.cpp).
// The counts are specialization constants, so every light loop unrolls with constant indices
// and each light runs only its own type's code.
layout(constant_id = 5) const uint DIRECTIONAL_LIGHTS = 0u;
layout(constant_id = 6) const uint POINT_LIGHTS = 0u;
layout(constant_id = 7) const uint SPOT_LIGHTS = 0u;
// Whether any specular term can reach the image (a specular strength and a lookup that uses
// it), and whether the hatching is tinted by the lights' colours.
layout(constant_id = 8) const bool SPECULAR = true;
layout(constant_id = 9) const bool LIGHT_COLORS = false;
// Field mapping: TAM coordinates from the mesh's lapped patches (the *_field vertex shaders).
layout(constant_id = 10) const bool FIELD = false;
// The hatching shaders' flat single-slot flag of field mapping: after the per-vertex tone
// weights (locations 8 to 8 + 2 * TONE_WEIGHT_VECS - 1, tone_weights.glsl).
#define SECOND_SLOT_LOCATION 16
// The *_colors shaders' interpolated object colour (MeshData::colors), after that flag.
#define OBJECT_COLOR_LOCATION 17
// A cutout: fragments whose surface-texture alpha is below the material's cutoff are dropped.
layout(constant_id = 11) const bool ALPHA_CUTOUT = false;

struct Light {
    vec4 position;  // xyz: position (point, spot) or the unit direction towards the light
                    // (directional)
    vec4 direction; // xyz: unit direction a spot light points in
    vec4 color;     // rgb colour, a = intensity
    vec4 falloff;   // point and spot: x distance where attenuation begins, y 1 / (range -
                    // x)²; spot: z, w scale and offset that map the cosine to the cone's
                    // edges (0 outer, 1 inner)
};

// Per view: the camera, the ambient light and the lights (a dynamic uniform-buffer offset
// selects the view's slot).
layout(std140, set = 0, binding = 0) uniform View {
    mat4 view;
    mat4 projection;
    vec4 cameraPosition;
    vec4 ambient;  // rgb colour, a = strength
    vec4 viewport; // xy size in pixels
    Light lights[MAX_LIGHTS];
} frame;

// Per material (engine/src/render/uniforms.hpp, MaterialRecord).
struct MaterialRecord {
    vec4 hatchForeground; // rgb ink
    vec4 hatchBackground; // rgb paper
    vec4 strengths;       // x diffuse, y specular, z specular index, w ambient scale
    vec4 sampling;        // x LOD bias, y first mip replaced by box-filtered mips, z tone count,
                          // w 1 for a hard switch to them, 0 for a crossfade
    uvec4 modes;          // x lookup source, y light combine, z flags (MATERIAL_*), w the
                          // alpha cutoff's float bits
    vec4 outline;         // rgb colour, a = width in pixels
};
#define MATERIAL_OBJECT_COLOR_IN_LOOKUP 1u
#define MATERIAL_SHOW_OBJECT_COLOR 2u

// The item's material record (a dynamic uniform-buffer offset selects it).
layout(std140, set = 0, binding = 1) uniform MaterialBlock {
    MaterialRecord record;
} materialBlock;

layout(push_constant) uniform Draw {
    mat4 model;
    vec4 objectColor;
    vec4 normalMatrix[3]; // columns of the inverse transpose of the model's upper 3×3;
                          // normalMatrix[0].w: the item's TAM tiling; normalMatrix[1].w: the
                          // first joint of a skinned item's palette (skinning.glsl)
} draw;

MaterialRecord itemMaterial() {
    return materialBlock.record;
}

vec3 worldNormal(vec3 n) {
    return normalize(mat3(draw.normalMatrix[0].xyz, draw.normalMatrix[1].xyz,
                          draw.normalMatrix[2].xyz) * n);
}

#define LOOKUP_DIFFUSE 0u
#define LOOKUP_SPECULAR 1u
#define LOOKUP_BOTH 2u
#define COMBINE_MAX 0u
#define COMBINE_SUM 1u

// Full strength up to falloff.x, fading smoothly to zero at the range.
float attenuation(Light light, float dist) {
    float beyond = max(dist - light.falloff.x, 0.0);
    float t = clamp(1.0 - beyond * beyond * light.falloff.y, 0.0, 1.0);
    return t * t * (3.0 - 2.0 * t);
}

// Strength of light i at world position p (intensity × attenuation × spot cone) and the
// unit direction towards it; i's type follows from the sorted order.
float lightStrength(uint i, vec3 p, out vec3 toLight) {
    Light light = frame.lights[i];
    if (i < DIRECTIONAL_LIGHTS) {
        toLight = light.position.xyz;
        return light.color.a;
    }
    vec3 d = light.position.xyz - p;
    float inverseDistance = inversesqrt(max(dot(d, d), 1e-12));
    toLight = d * inverseDistance;
    float strength = light.color.a * attenuation(light, dot(d, d) * inverseDistance);
    if (i < DIRECTIONAL_LIGHTS + POINT_LIGHTS)
        return strength;
    float t = clamp(dot(-toLight, light.direction.xyz) * light.falloff.z + light.falloff.w,
                    0.0, 1.0);
    return strength * t * t * (3.0 - 2.0 * t);
}

// The viewer as the lights' specular terms need it: the unit direction towards the viewer
// and its cosine with the normal.
struct Viewer {
    vec3 direction;
    float cosine;
};

Viewer viewerAt(vec3 p, vec3 n) {
    Viewer v;
    v.direction = normalize(frame.cameraPosition.xyz - p);
    v.cosine = dot(n, v.direction);
    return v;
}

// Light i's diffuse and specular terms at p with normal n (thesis §5.1), and its strength.
float lightTerms(uint i, MaterialRecord m, vec3 p, vec3 n, Viewer viewer, out float diff,
                 out float spec) {
    vec3 toLight;
    float strength = lightStrength(i, p, toLight);
    float nl = dot(toLight, n);
    diff = max(0.0, nl) * strength * m.strengths.x;
    spec = 0.0;
    // The mirror direction r = reflect(-toLight, n) = 2 (n·l) n - l, so
    // r·view = 2 (n·l)(n·view) - l·view.
    float rv = 2.0 * nl * viewer.cosine - dot(toLight, viewer.direction);
    if (SPECULAR && nl > 0.0)
        spec = pow(max(0.0, rv), m.strengths.z) * strength * m.strengths.y;
    return strength;
}

#define LIGHT_COUNT (DIRECTIONAL_LIGHTS + POINT_LIGHTS + SPOT_LIGHTS)

// The hatch lookup value (0 dark … 1 fully lit; may exceed 1 with sums) and the light colour
// at p as the thesis composes it (§5.1.1): the ambient colour × strength plus, per light,
// colour × intensity × attenuation.
float hatchLookup(MaterialRecord m, vec3 p, vec3 n, vec3 objectColor, out vec3 lightColor) {
    float value = 0.0;
    float ambient = frame.ambient.a * m.strengths.w;
    vec3 tint = frame.ambient.rgb * ambient;
    Viewer viewer = viewerAt(p, n);
    for (uint i = 0u; i < LIGHT_COUNT; ++i) {
        float diff, spec;
        float strength = lightTerms(i, m, p, n, viewer, diff, spec);
        float v = m.modes.x == LOOKUP_DIFFUSE ? diff
                  : (m.modes.x == LOOKUP_SPECULAR ? spec : diff + spec);
        value = m.modes.y == COMBINE_MAX ? max(value, v) : value + v;
        if (LIGHT_COLORS)
            tint += frame.lights[i].color.rgb * strength;
    }
    lightColor = LIGHT_COLORS ? tint : vec3(1.0);
    if ((m.modes.z & MATERIAL_OBJECT_COLOR_IN_LOOKUP) != 0u) // darker colours, darker tones
        value *= dot(objectColor, vec3(0.2126, 0.7152, 0.0722));
    return value + ambient;
}

// Appendix B: with T tones the lookup range is split into T + 1 intervals; the brightest is
// pure white, each other blends two adjacent tones (white counting as the lightest).
// u = (1 - lookup) (T + 1) - 1: u <= 0 white, (0, 1] white → tone 0, (k, k + 1] tone k-1 → k.
float toneCoordinate(float lookup, float tones) {
    return (1.0 - lookup) * (tones + 1.0) - 1.0;
}
