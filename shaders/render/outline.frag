#version 460
#extension GL_GOOGLE_include_directive : require
#include "render_common.glsl"
#include "cutout.glsl"

layout(location = 2) in vec2 inUv;

layout(location = 0) out vec4 outColor;

void main() {
    if (ALPHA_CUTOUT && cutAway(inUv)) // a cut-away texel has no hull either
        discard;
    outColor = vec4(itemMaterial().outline.rgb, 1.0);
}
