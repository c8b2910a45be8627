#version 460
// Large REDUCE stage pc.stage = k >= 1, direct: R_{k+1}(x, y) = (Σ_ij w_i w_j R_k(2x + i,
// 2y + j) + 128) >> 8 (one dispatch instead of two: small stages are dispatch-bound).
#extension GL_GOOGLE_include_directive : require
#include "bake_bindings.glsl"
layout(local_size_x = 64) in;

void main() {
    uint l, sizeLog, n;
    if (state.done != 0u || !hatchPassLevel(HATCH_PASS_REDUCE, l, sizeLog, n))
        return;
    uint k = pc.stage;
    uint srcLog = sizeLog - k;
    uint dstLog = srcLog - 1u;
    int mask = (1 << srcLog) - 1;
    uint src = reduceOffset[l * HATCH_PYRAMID_SLOTS + k];
    uint dst = reduceOffset[l * HATCH_PYRAMID_SLOTS + k + 1u];
    uint stride = gl_NumWorkGroups.x * gl_WorkGroupSize.x;
    for (uint g = gl_GlobalInvocationID.x, i = 0u; i < pc.items && g < n; ++i, g += stride) {
        int x = int(g & ((1u << dstLog) - 1u));
        int y = int(g >> dstLog);
        uint sum = 0u;
        for (int j = -2; j <= 2; ++j) {
            uint row = src + (uint((2 * y + j) & mask) << srcLog);
            uint rowSum = 0u;
            for (int t = -2; t <= 2; ++t)
                rowSum += uint(hatchBinomial(t)) * HATCH_PYRAMID(row + uint((2 * x + t) & mask));
            sum += uint(hatchBinomial(j)) * rowSum;
        }
        pyramid[dst + g] = (sum + 128u) >> 8;
    }
}
