#version 460
// Large EXPAND stage pc.stage = k, horizontal half: tmp(x, Y) = Σ_i wx_i C(ax_i, Y) over the
// coarse rows Y of C = A_{k+1} (R_depth at the bottom), unrounded.
#extension GL_GOOGLE_include_directive : require
#include "bake_bindings.glsl"
layout(local_size_x = 64) in;

void main() {
    uint l, sizeLog, n;
    if (state.done != 0u || !hatchPassLevel(HATCH_PASS_EXPAND_H, l, sizeLog, n))
        return;
    uint k = pc.stage;
    uint depth = sizeLog - 2u;
    uint fineLog = sizeLog - k;
    uint coarseLog = fineLog - 1u;
    int mask = (1 << coarseLog) - 1;
    uint coarse = k + 1u == depth ? reduceOffset[l * HATCH_PYRAMID_SLOTS + depth]
                                  : expandOffset[l * HATCH_PYRAMID_SLOTS + k + 1u];
    uint tmp = tmpOffset[l];
    uint stride = gl_NumWorkGroups.x * gl_WorkGroupSize.x;
    for (uint g = gl_GlobalInvocationID.x, i = 0u; i < pc.items && g < n; ++i, g += stride) {
        int x = int(g & ((1u << fineLog) - 1u));
        uint row = coarse + ((g >> fineLog) << coarseLog);
        ivec3 ax, wx;
        hatchExpandTaps(x, mask, ax, wx);
        pyramid[tmp + g] = uint(wx[0]) * HATCH_PYRAMID(row + uint(ax[0])) +
                           uint(wx[1]) * HATCH_PYRAMID(row + uint(ax[1])) +
                           uint(wx[2]) * HATCH_PYRAMID(row + uint(ax[2]));
    }
}
