// The depth prepass's vertex shader (depth.vert, and depth_skinned.vert with SKINNED
// defined): the same clip position as the hatching vertex shader (the same expressions,
// `precise` in both), so the shading pass can test for EQUAL depth and shade each pixel once.
#include "render_common.glsl"

layout(location = 0) in vec3 inPosition;

#include "skinning.glsl"

void main() {
    precise vec4 world = draw.model * posed(inPosition);
    precise vec4 clip = frame.projection * frame.view * world;
    gl_Position = clip;
}
