#version 450
// The host's own geometry in the pass it shares with hatch: a flat, opaque rectangle at one
// depth (two triangles, no vertex buffer), depth-tested against what is already drawn.
layout(push_constant) uniform Quad {
    vec4 rect;  // x0, y0, x1, y1 in normalised device coordinates
    vec4 color; // rgb, a = depth (0 near … 1 far)
} quad;

void main() {
    const vec2 corners[6] = vec2[](vec2(0, 0), vec2(1, 0), vec2(1, 1), vec2(0, 0), vec2(1, 1),
                                   vec2(0, 1));
    vec2 c = corners[gl_VertexIndex];
    gl_Position = vec4(mix(quad.rect.xy, quad.rect.zw, c), quad.color.a, 1.0);
}
