#version 460
// Pyramid stage pc.stage = k (run from the deepest k down to 0), every receiving level at
// once: A_k = R_k + EXPAND(A_{k+1}), with A_depth = R_depth. A_0 is the level's weight map.
#extension GL_GOOGLE_include_directive : require
#include "bake_bindings.glsl"
layout(local_size_x = 64) in;

void main() {
    if (state.done != 0u)
        return;
    uint k = pc.stage;
    uint l, local, fineLog;
    if (!hatchLocate(gl_GlobalInvocationID.x, k, true, l, local, fineLog))
        return;
    uint depth = sizeLogOf[l] - 2u;
    uint coarseLog = fineLog - 1u;
    int x = int(local & ((1u << fineLog) - 1u));
    int y = int(local >> fineLog);
    uint coarse = k + 1u == depth ? reduceOffset[l * HATCH_PYRAMID_SLOTS + depth]
                                  : expandOffset[l * HATCH_PYRAMID_SLOTS + k + 1u];
    int mask = (1 << coarseLog) - 1;
    ivec3 ax, wx, ay, wy;
    hatchExpandTaps(x, mask, ax, wx);
    hatchExpandTaps(y, mask, ay, wy);
    uint sum = 0u;
    for (int j = 0; j < 3; ++j) {
        uint row = coarse + (uint(ay[j]) << coarseLog);
        uint rowSum = uint(wx[0]) * pyramid[row + uint(ax[0])] +
                      uint(wx[1]) * pyramid[row + uint(ax[1])] +
                      uint(wx[2]) * pyramid[row + uint(ax[2])];
        sum += uint(wy[j]) * rowSum;
    }
    pyramid[expandOffset[l * HATCH_PYRAMID_SLOTS + k] + local] = hatchReduced(l, k, local) + ((sum + 32u) >> 6);
}
