// The hatching vertex shader (hatch.vert; hatch_skinned.vert defines SKINNED; the
// hatch_weights*.vert forms define TONE_WEIGHTS for per-vertex tone blend weights; the
// *_field*.vert forms define FIELD_MAPPING and read the lapped patch coordinates, binding 2;
// the *_colors.vert forms define VERTEX_COLORS and read the per-vertex colours, binding 3).
#include "render_common.glsl"

layout(location = 0) in vec3 inPosition;
layout(location = 1) in vec3 inNormal;
layout(location = 2) in vec2 inUv;

#include "skinning.glsl"

#ifdef FIELD_MAPPING
layout(location = 5) in vec4 inPatchCoords; // MeshData::patchCoords: two slots' (x, y) …
layout(location = 6) in vec2 inPatchWeights; // … and their splotch weights
#endif

#ifdef VERTEX_COLORS
layout(location = 7) in vec4 inColor; // MeshData::colors (RGBA8 unorm)
// The object colour times the vertex's.
layout(location = OBJECT_COLOR_LOCATION) out vec3 outObjectColor;
#endif

layout(location = 0) out vec3 outWorld;
layout(location = 1) out vec3 outNormal;
layout(location = 2) out vec2 outUv;
layout(location = 3) out vec4 outVertexLookup; // per-vertex paths: lookup value, light colour
layout(location = 4) out vec3 outObject;       // triplanar: the bind-pose position …
layout(location = 5) out vec3 outObjectNormal; // … and normal, so strokes stay on a skin
layout(location = 6) out vec4 outPatchCoords;  // field mapping: the patch slots (zero without)
layout(location = 7) out vec2 outPatchWeights;
// Field mapping: the second slot's weight at the provoking vertex, 0 exactly on a single-slot
// triangle (docs/form_mapping.md), so the fragment shader's branch is uniform per primitive.
layout(location = SECOND_SLOT_LOCATION) flat out float outSecondSlot;
#ifdef TONE_WEIGHTS
#include "tone_weights.glsl"
layout(location = 8) out vec4 outLighterWeights[TONE_WEIGHT_VECS];
layout(location = 8 + TONE_WEIGHT_VECS) out vec4 outDarkerWeights[TONE_WEIGHT_VECS];
#endif

void main() {
    // `precise` (no contraction or reassociation) keeps it bit-identical to depth.vert's
    // position, for the depth prepass's EQUAL test.
    precise vec4 world = draw.model * posed(inPosition);
    outWorld = world.xyz;
    precise vec4 clip = frame.projection * frame.view * world;
    gl_Position = clip;
    outNormal = worldNormal(posedNormal(inNormal));
    outUv = inUv;
    outObject = inPosition;
    outObjectNormal = inNormal;
#ifdef FIELD_MAPPING
    outPatchCoords = inPatchCoords;
    outPatchWeights = inPatchWeights;
    outSecondSlot = inPatchWeights.y;
#else
    outPatchCoords = vec4(0.0);
    outPatchWeights = vec2(1.0, 0.0);
    outSecondSlot = 0.0;
#endif
    vec3 objectColor = draw.objectColor.rgb;
#ifdef VERTEX_COLORS
    objectColor *= inColor.rgb;
    outObjectColor = objectColor;
#endif
    outVertexLookup = vec4(0.0);
    if (SHADING_PATH == PATH_PER_VERTEX || SHADING_PATH == PATH_INTERPOLATED_LOOKUP) {
        MaterialRecord m = itemMaterial();
        vec3 lightColor;
        float v = hatchLookup(m, outWorld, outNormal, objectColor, lightColor);
        outVertexLookup = vec4(v, lightColor);
#ifdef TONE_WEIGHTS
        // The Appendix B blend of this vertex: layer k, 1 - w on its lighter tone (r), w on its
        // darker (g). One-hot per layer, so the interpolated weights stay per layer.
        float tones = m.sampling.z;
        float clamped = clamp(toneCoordinate(v, tones), 0.0, tones);
        float k = max(ceil(clamped), 1.0) - 1.0;
        float w = clamped - k;
        for (int i = 0; i < TONE_WEIGHT_VECS; ++i) {
            vec4 hot = vec4(equal(vec4(4 * i) + vec4(0, 1, 2, 3), vec4(k)));
            outLighterWeights[i] = hot * (1.0 - w);
            outDarkerWeights[i] = hot * w;
        }
#endif
    }
}
