#version 460
// Pyramid base: R_0 = whiteness of each receiving level's current image.
#extension GL_GOOGLE_include_directive : require
#include "bake_bindings.glsl"
layout(local_size_x = 8, local_size_y = 8) in;

void main() {
    if (state.done != 0u)
        return;
    uint l = params.level + gl_GlobalInvocationID.z;
    uint sizeLog = sizeLogOf[l];
    uint n = 1u << sizeLog;
    uvec2 p = gl_GlobalInvocationID.xy;
    if (p.x >= n || p.y >= n)
        return;
    uint idx = (p.y << sizeLog) + p.x;
    pyramid[reduceOffset[l * HATCH_PYRAMID_SLOTS] + idx] = hatchWhiteness(darkness[imageOffset[l] + idx]);
}
