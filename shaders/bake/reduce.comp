#version 460
// Pyramid stage pc.stage: R_{k+1} = REDUCE(R_k), 1-4-6-4-1 binomial, toroidal.
#extension GL_GOOGLE_include_directive : require
#include "bake_bindings.glsl"
layout(local_size_x = 8, local_size_y = 8) in;

void main() {
    if (state.done != 0u)
        return;
    uint l = params.level + gl_GlobalInvocationID.z;
    uint k = pc.stage;
    uint sizeLog = sizeLogOf[l];
    if (k >= sizeLog - 2u)
        return;
    uint dstLog = sizeLog - k - 1u;
    uint srcLog = dstLog + 1u;
    int n = 1 << dstLog;
    ivec2 p = ivec2(gl_GlobalInvocationID.xy);
    if (p.x >= n || p.y >= n)
        return;
    uint src = reduceOffset[l * HATCH_PYRAMID_SLOTS + k];
    int mask = (1 << srcLog) - 1;
    uint sum = 0u;
    for (int j = -2; j <= 2; ++j)
        for (int i = -2; i <= 2; ++i) {
            uint w = uint(hatchBinomial(i) * hatchBinomial(j));
            sum += w * pyramid[src + (uint((2 * p.y + j) & mask) << srcLog) + uint((2 * p.x + i) & mask)];
        }
    uint dst = reduceOffset[l * HATCH_PYRAMID_SLOTS + k + 1u];
    pyramid[dst + (uint(p.y) << dstLog) + uint(p.x)] = (sum + 128u) >> 8;
}
