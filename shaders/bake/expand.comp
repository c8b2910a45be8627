#version 460
// Pyramid stage pc.stage = k (run from the deepest k down to 0):
// A_k = R_k + EXPAND(A_{k+1}), with A_depth = R_depth. A_0 is the level's weight map.
#extension GL_GOOGLE_include_directive : require
#include "bake_bindings.glsl"
layout(local_size_x = 8, local_size_y = 8) in;

void main() {
    if (state.done != 0u)
        return;
    uint l = params.level + gl_GlobalInvocationID.z;
    uint k = pc.stage;
    uint sizeLog = sizeLogOf[l];
    uint depth = sizeLog - 2u;
    if (k >= depth)
        return;
    uint fineLog = sizeLog - k;
    uint coarseLog = fineLog - 1u;
    int n = 1 << fineLog;
    ivec2 p = ivec2(gl_GlobalInvocationID.xy);
    if (p.x >= n || p.y >= n)
        return;
    uint coarse = k + 1u == depth ? reduceOffset[l * HATCH_PYRAMID_SLOTS + depth]
                                  : expandOffset[l * HATCH_PYRAMID_SLOTS + k + 1u];
    int mask = (1 << coarseLog) - 1;
    uint sum = 0u;
    for (int j = -2; j <= 2; ++j) {
        if (((p.y - j) & 1) != 0)
            continue;
        for (int i = -2; i <= 2; ++i) {
            if (((p.x - i) & 1) != 0)
                continue;
            uint w = uint(hatchBinomial(i) * hatchBinomial(j));
            int cx = ((p.x - i) >> 1) & mask;
            int cy = ((p.y - j) >> 1) & mask;
            sum += w * pyramid[coarse + (uint(cy) << coarseLog) + uint(cx)];
        }
    }
    uint idx = (uint(p.y) << fineLog) + uint(p.x);
    uint r = pyramid[reduceOffset[l * HATCH_PYRAMID_SLOTS + k] + idx];
    pyramid[expandOffset[l * HATCH_PYRAMID_SLOTS + k] + idx] = r + ((sum + 32u) >> 6);
}
