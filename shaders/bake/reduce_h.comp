#version 460
// Large REDUCE stage pc.stage = k, horizontal half: tmp(x, y) = Σ_i w_i R_k(2x + i, y),
// unrounded. z slice = receiving level; each invocation does pc.items interleaved texels.
#extension GL_GOOGLE_include_directive : require
#include "bake_bindings.glsl"
layout(local_size_x = 64) in;

void main() {
    uint l, sizeLog, n;
    if (state.done != 0u || !hatchPassLevel(HATCH_PASS_REDUCE_H, l, sizeLog, n))
        return;
    uint k = pc.stage;
    uint srcLog = sizeLog - k;
    uint dstLog = srcLog - 1u;
    int mask = (1 << srcLog) - 1;
    bool fromImage = k == 0u;
    uint src = fromImage ? imageOffset[l] : reduceOffset[l * HATCH_PYRAMID_SLOTS + k];
    uint tmp = tmpOffset[l];
    uint stride = gl_NumWorkGroups.x * gl_WorkGroupSize.x;
    for (uint g = gl_GlobalInvocationID.x, i = 0u; i < pc.items && g < n; ++i, g += stride) {
        int x = int(g & ((1u << dstLog) - 1u));
        uint row = src + ((g >> dstLog) << srcLog);
        uint sum = 0u;
        for (int t = -2; t <= 2; ++t) {
            uint v = fromImage ? HATCH_PIXEL(row + uint((2 * x + t) & mask))
                               : HATCH_PYRAMID(row + uint((2 * x + t) & mask));
            sum += uint(hatchBinomial(t)) * (fromImage ? hatchWhiteness(v >> 16) : v);
        }
        pyramid[tmp + g] = sum;
    }
}
