#version 460
#extension GL_GOOGLE_include_directive : require
#include "render_common.glsl"

layout(location = 0) out vec4 outColor;

void main() {
    outColor = vec4(itemMaterial().outline.rgb, 1.0);
}
