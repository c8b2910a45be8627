// The outline vertex shader (outline.vert, and outline_skinned.vert with SKINNED defined).
#include "render_common.glsl"

// Outlines as an inverted hull: the back faces, pushed outwards in screen space by the
// outline width, show around the silhouette and behind nothing else (front faces culled).
layout(location = 0) in vec3 inPosition;
layout(location = 1) in vec3 inNormal;
layout(location = 2) in vec2 inUv;
layout(location = 2) out vec2 outUv; // for a cutout's alpha (outline.frag)

#include "skinning.glsl"

void main() {
    mat4 viewProjection = frame.projection * frame.view;
    vec4 clip = viewProjection * (draw.model * posed(inPosition));
    vec4 clipNormal = viewProjection * vec4(worldNormal(posedNormal(inNormal)), 0.0);
    // The normal's direction on screen, in pixels (aspect-correct), then back to NDC units:
    // one pixel is 2 / size in NDC, times w to undo the perspective divide.
    vec2 screen = clipNormal.xy * frame.viewport.xy;
    float len = length(screen);
    vec2 direction = len > 1e-8 ? screen / len : vec2(0.0);
    clip.xy += direction * itemMaterial().outline.a * 2.0 / frame.viewport.xy * clip.w;
    gl_Position = clip;
    outUv = inUv;
}
