#version 450
// The host's background: a vertical gradient between two saturated colours, easy to tell
// apart from hatch's grey ink and paper.
layout(location = 0) in vec2 inUv;
layout(location = 0) out vec4 outColor;

layout(push_constant) uniform Background {
    vec4 top;
    vec4 bottom;
} background;

void main() {
    // y = 0 is the top of the frame in Vulkan.
    vec3 color = mix(background.top.rgb, background.bottom.rgb, inUv.y);
    outColor = vec4(color, 1.0);
}
