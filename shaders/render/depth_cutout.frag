#version 460
#extension GL_GOOGLE_include_directive : require
// The depth prepass of a cutout: no colour, only the fragments the shading pass keeps.
#include "render_common.glsl"
#include "cutout.glsl"

layout(location = 2) in vec2 inUv;

void main() {
    if (cutAway(inUv))
        discard;
}
