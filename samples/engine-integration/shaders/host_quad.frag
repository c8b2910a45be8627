#version 450
layout(push_constant) uniform Quad {
    vec4 rect;
    vec4 color;
} quad;

layout(location = 0) out vec4 outColor;

void main() {
    outColor = vec4(quad.color.rgb, 1.0);
}
