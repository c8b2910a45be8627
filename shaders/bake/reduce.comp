#version 460
// Pyramid stage pc.stage = k: R_{k+1} = REDUCE(R_k), 1-4-6-4-1 binomial, toroidal, for
// every receiving level at once.
#extension GL_GOOGLE_include_directive : require
#include "bake_bindings.glsl"
layout(local_size_x = 64) in;

void main() {
    if (state.done != 0u)
        return;
    uint k = pc.stage;
    uint l, local, dstLog;
    if (!hatchLocate(gl_GlobalInvocationID.x, k, false, l, local, dstLog))
        return;
    uint srcLog = dstLog + 1u;
    int x = int(local & ((1u << dstLog) - 1u));
    int y = int(local >> dstLog);
    int mask = (1 << srcLog) - 1;
    uint sum = 0u;
    for (int j = -2; j <= 2; ++j) {
        uint row = uint((2 * y + j) & mask) << srcLog;
        uint wj = uint(hatchBinomial(j));
        for (int i = -2; i <= 2; ++i)
            sum += wj * uint(hatchBinomial(i)) * hatchReduced(l, k, row + uint((2 * x + i) & mask));
    }
    pyramid[reduceOffset[l * HATCH_PYRAMID_SLOTS + k + 1u] + local] = (sum + 128u) >> 8;
}
