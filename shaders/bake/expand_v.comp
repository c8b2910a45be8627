#version 460
// Large EXPAND stage pc.stage = k, vertical half: A_k(x, y) = R_k(x, y) + ((Σ_j wy_j
// tmp(x, ay_j) + 32) >> 6), which equals the direct 2-D EXPAND of the CPU reference. A_0 goes
// to the low half of each pixel word (the level's weight map).
#extension GL_GOOGLE_include_directive : require
#include "bake_bindings.glsl"
layout(local_size_x = 64) in;

void main() {
    uint l, sizeLog, n;
    if (state.done != 0u || !hatchPassLevel(HATCH_PASS_EXPAND_V, l, sizeLog, n))
        return;
    uint k = pc.stage;
    uint fineLog = sizeLog - k;
    uint coarseLog = fineLog - 1u;
    int mask = (1 << coarseLog) - 1;
    uint tmp = tmpOffset[l];
    bool toImage = k == 0u;
    uint img = imageOffset[l];
    uint r = reduceOffset[l * HATCH_PYRAMID_SLOTS + k];
    uint dst = expandOffset[l * HATCH_PYRAMID_SLOTS + k];
    uint stride = gl_NumWorkGroups.x * gl_WorkGroupSize.x;
    for (uint g = gl_GlobalInvocationID.x, i = 0u; i < pc.items && g < n; ++i, g += stride) {
        uint x = g & ((1u << fineLog) - 1u);
        ivec3 ay, wy;
        hatchExpandTaps(int(g >> fineLog), mask, ay, wy);
        uint sum = uint(wy[0]) * HATCH_PYRAMID(tmp + (uint(ay[0]) << fineLog) + x) +
                   uint(wy[1]) * HATCH_PYRAMID(tmp + (uint(ay[1]) << fineLog) + x) +
                   uint(wy[2]) * HATCH_PYRAMID(tmp + (uint(ay[2]) << fineLog) + x);
        uint e = (sum + 32u) >> 6;
        if (toImage) {
            uint word = HATCH_PIXEL(img + g);
            pixels[img + g] = (word & 0xffff0000u) | (hatchWhiteness(word >> 16) + e);
        } else {
            pyramid[dst + g] = HATCH_PYRAMID(r + g) + e;
        }
    }
}
