#version 460
// Large EXPAND stage pc.stage = k >= 1, direct: A_k = R_k + ((Σ wx wy C + 32) >> 6) with
// C = A_{k+1} (R_depth at the bottom).
#extension GL_GOOGLE_include_directive : require
#include "bake_bindings.glsl"
layout(local_size_x = 64) in;

void main() {
    uint l, sizeLog, n;
    if (state.done != 0u || !hatchPassLevel(HATCH_PASS_EXPAND, l, sizeLog, n))
        return;
    uint k = pc.stage;
    uint depth = sizeLog - 2u;
    uint fineLog = sizeLog - k;
    uint coarseLog = fineLog - 1u;
    int mask = (1 << coarseLog) - 1;
    uint coarse = k + 1u == depth ? reduceOffset[l * HATCH_PYRAMID_SLOTS + depth]
                                  : expandOffset[l * HATCH_PYRAMID_SLOTS + k + 1u];
    uint r = reduceOffset[l * HATCH_PYRAMID_SLOTS + k];
    uint dst = expandOffset[l * HATCH_PYRAMID_SLOTS + k];
    uint stride = gl_NumWorkGroups.x * gl_WorkGroupSize.x;
    for (uint g = gl_GlobalInvocationID.x, i = 0u; i < pc.items && g < n; ++i, g += stride) {
        ivec3 ax, wx, ay, wy;
        hatchExpandTaps(int(g & ((1u << fineLog) - 1u)), mask, ax, wx);
        hatchExpandTaps(int(g >> fineLog), mask, ay, wy);
        uint sum = 0u;
        for (int j = 0; j < 3; ++j) {
            uint row = coarse + (uint(ay[j]) << coarseLog);
            sum += uint(wy[j]) * (uint(wx[0]) * HATCH_PYRAMID(row + uint(ax[0])) +
                                  uint(wx[1]) * HATCH_PYRAMID(row + uint(ax[1])) +
                                  uint(wx[2]) * HATCH_PYRAMID(row + uint(ax[2])));
        }
        pyramid[dst + g] = HATCH_PYRAMID(r + g) + ((sum + 32u) >> 6);
    }
}
