#version 460
#extension GL_GOOGLE_include_directive : require
#include "render_common.glsl"

// The depth prepass: the same clip position as hatch.vert (the same expression, `precise`
// in both), so the shading pass can test for EQUAL depth and shade each pixel once.
layout(location = 0) in vec3 inPosition;

void main() {
    precise vec4 clip = frame.projection * frame.view * (draw.model * vec4(inPosition, 1.0));
    gl_Position = clip;
}
