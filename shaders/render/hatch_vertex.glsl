// The hatching vertex shader (hatch.vert, and hatch_skinned.vert with SKINNED defined).
#include "render_common.glsl"

layout(location = 0) in vec3 inPosition;
layout(location = 1) in vec3 inNormal;
layout(location = 2) in vec2 inUv;

#include "skinning.glsl"

layout(location = 0) out vec3 outWorld;
layout(location = 1) out vec3 outNormal;
layout(location = 2) out vec2 outUv;
layout(location = 3) out vec4 outVertexLookup; // per-vertex path: lookup value, light colour
layout(location = 4) out vec3 outObject;       // triplanar: the bind-pose position …
layout(location = 5) out vec3 outObjectNormal; // … and normal, so strokes stay on a skin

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
    outVertexLookup = vec4(0.0);
    if (SHADING_PATH == PATH_PER_VERTEX) {
        vec3 lightColor;
        float v = hatchLookup(outWorld, outNormal, draw.objectColor.rgb, lightColor);
        outVertexLookup = vec4(v, lightColor);
    }
}
