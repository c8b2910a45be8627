// The depth prepass's vertex shader (depth.vert, and depth_skinned.vert with SKINNED
// defined): the same clip position as the hatching vertex shader (the same expressions,
// `precise` in both), so the shading pass can test for EQUAL depth and shade each pixel once.
// The depth_cutout*.vert forms define CUTOUT and pass the UVs on to depth_cutout.frag.
#include "render_common.glsl"

layout(location = 0) in vec3 inPosition;
#ifdef CUTOUT
layout(location = 2) in vec2 inUv;
layout(location = 2) out vec2 outUv;
#endif

#include "skinning.glsl"

void main() {
    precise vec4 world = draw.model * posed(inPosition);
    precise vec4 clip = frame.projection * frame.view * world;
    gl_Position = clip;
#ifdef CUTOUT
    outUv = inUv;
#endif
}
