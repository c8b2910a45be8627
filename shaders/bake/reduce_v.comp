#version 460
// Large REDUCE stage pc.stage = k, vertical half: R_{k+1}(x, y) = (Σ_j w_j tmp(x, 2y + j)
// + 128) >> 8, which equals the direct 5×5 binomial sum of the CPU reference.
#extension GL_GOOGLE_include_directive : require
#include "bake_bindings.glsl"
layout(local_size_x = 64) in;

void main() {
    uint l, sizeLog, n;
    if (state.done != 0u || !hatchPassLevel(HATCH_PASS_REDUCE_V, l, sizeLog, n))
        return;
    uint k = pc.stage;
    uint srcLog = sizeLog - k;
    uint dstLog = srcLog - 1u;
    int mask = (1 << srcLog) - 1;
    uint tmp = tmpOffset[l];
    uint dst = reduceOffset[l * HATCH_PYRAMID_SLOTS + k + 1u];
    uint stride = gl_NumWorkGroups.x * gl_WorkGroupSize.x;
    for (uint g = gl_GlobalInvocationID.x, i = 0u; i < pc.items && g < n; ++i, g += stride) {
        uint x = g & ((1u << dstLog) - 1u);
        int y = int(g >> dstLog);
        uint sum = 0u;
        for (int t = -2; t <= 2; ++t)
            sum += uint(hatchBinomial(t)) * HATCH_PYRAMID(tmp + (uint((2 * y + t) & mask) << dstLog) + x);
        pyramid[dst + g] = (sum + 128u) >> 8;
    }
}
