#version 460
// The small end of every receiving level's pyramid in one workgroup: all REDUCE and EXPAND
// stages whose input is at most 64×64, in shared memory. Same integer arithmetic as
// reduce.comp / expand.comp (and the CPU reference), so the result is identical; it only
// saves the dispatches and barriers of the many tiny stages.
#extension GL_GOOGLE_include_directive : require
#include "bake_bindings.glsl"
#define GROUP 64
layout(local_size_x = GROUP) in;

// Shared layout: R images 32², 16², 8², 4² (slots 1..4 below the 64² input) and A images
// 32², 16², 8² (A at the 4² level is R itself).
shared uint red[1024 + 256 + 64 + 16];
shared uint acc[1024 + 256 + 64];

uint sharedOffset(uint lg) { // offset of the 2^lg × 2^lg image, lg = 5..2
    return lg == 5u ? 0u : (lg == 4u ? 1024u : (lg == 3u ? 1280u : 1344u));
}

void main() {
    if (state.done != 0u)
        return;
    uint t = gl_LocalInvocationID.x;
    for (uint l = params.level; l < params.levelCount; ++l) {
        uint sizeLog = sizeLogOf[l];
        uint depth = sizeLog - 2u;
        // First stage on a ≤ 64² input: k0 = sizeLog - min(sizeLog, 6).
        uint k0 = sizeLog > uint(HATCH_SMALL_LOG) ? sizeLog - uint(HATCH_SMALL_LOG) : 0u;
        uint inLog = sizeLog - k0;
        // REDUCE stages k0 .. depth-1: input R_k (global for k0, shared after), output shared.
        for (uint k = k0; k < depth; ++k) {
            uint srcLog = sizeLog - k;
            uint dstLog = srcLog - 1u;
            uint n = 1u << (2u * dstLog);
            int mask = (1 << srcLog) - 1;
            for (uint item = t; item < n; item += uint(GROUP)) {
                int x = int(item & ((1u << dstLog) - 1u));
                int y = int(item >> dstLog);
                uint sum = 0u;
                for (int j = -2; j <= 2; ++j) {
                    uint row = uint((2 * y + j) & mask) << srcLog;
                    uint wj = uint(hatchBinomial(j));
                    for (int i = -2; i <= 2; ++i) {
                        uint at = row + uint((2 * x + i) & mask);
                        uint v = k == k0 ? hatchReduced(l, k, at) : red[sharedOffset(srcLog) + at];
                        sum += wj * uint(hatchBinomial(i)) * v;
                    }
                }
                red[sharedOffset(dstLog) + item] = (sum + 128u) >> 8;
            }
            barrier();
        }
        // EXPAND stages depth-1 .. k0: A_k = R_k + EXPAND(A_{k+1}); A_depth = R_depth.
        for (uint kk = depth; kk > k0; --kk) {
            uint k = kk - 1u;
            uint fineLog = sizeLog - k;
            uint coarseLog = fineLog - 1u;
            uint n = 1u << (2u * fineLog);
            int mask = (1 << coarseLog) - 1;
            for (uint item = t; item < n; item += uint(GROUP)) {
                int x = int(item & ((1u << fineLog) - 1u));
                int y = int(item >> fineLog);
                ivec3 ax, wx, ay, wy;
                hatchExpandTaps(x, mask, ax, wx);
                hatchExpandTaps(y, mask, ay, wy);
                uint sum = 0u;
                for (int j = 0; j < 3; ++j) {
                    uint rowSum = 0u;
                    for (int i = 0; i < 3; ++i) {
                        uint at = (uint(ay[j]) << coarseLog) + uint(ax[i]);
                        uint v = k + 1u == depth ? red[sharedOffset(coarseLog) + at]
                                                 : acc[sharedOffset(coarseLog) + at];
                        rowSum += uint(wx[i]) * v;
                    }
                    sum += uint(wy[j]) * rowSum;
                }
                uint r = k == k0 ? hatchReduced(l, k, item) : red[sharedOffset(fineLog) + item];
                uint a = r + ((sum + 32u) >> 6);
                if (k == 0u)
                    hatchStoreWeight(l, item, a);
                else if (k == k0)
                    pyramid[expandOffset[l * HATCH_PYRAMID_SLOTS + k] + item] = a;
                else
                    acc[sharedOffset(fineLog) + item] = a;
            }
            barrier();
        }
    }
}
