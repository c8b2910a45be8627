#version 450
// The host's own pass: one triangle that covers the whole frame (no vertex buffer).
layout(location = 0) out vec2 outUv;

void main() {
    const vec2 uv = vec2((gl_VertexIndex << 1) & 2, gl_VertexIndex & 2);
    outUv = uv;
    gl_Position = vec4(uv * 2.0 - 1.0, 0.0, 1.0);
}
