// Resources shared by every bake pass. Include from each .comp after #version.
#extension GL_EXT_shader_explicit_arithmetic_types_int64 : require

layout(std430, set = 0, binding = 7) readonly buffer TrigTable { int trigTable[]; };
layout(std430, set = 0, binding = 8) readonly buffer ProfileTable { uint profileTable[]; };

#define HATCH_TABLES_PARAM
#define HATCH_TABLES_ARG
#define HATCH_TRIG(i) trigTable[i]
#define HATCH_PROFILE(i) profileTable[i]
#include "tam_math.h"

#define HATCH_PYRAMID_SLOTS 12

layout(std430, set = 0, binding = 0) readonly buffer Params { CellParams params; };
layout(std430, set = 0, binding = 1) buffer State { CellState state; };
layout(std430, set = 0, binding = 2) buffer Images { uint darkness[]; };
layout(std430, set = 0, binding = 3) buffer Pyramid { uint pyramid[]; };
layout(std430, set = 0, binding = 4) readonly buffer Layout {
    uint imageOffset[HATCH_MAX_LEVELS];
    uint sizeLogOf[HATCH_MAX_LEVELS];
    uint reduceOffset[HATCH_MAX_LEVELS * HATCH_PYRAMID_SLOTS];
    uint expandOffset[HATCH_MAX_LEVELS * HATCH_PYRAMID_SLOTS];
};
layout(std430, set = 0, binding = 5) buffer Scores { CandidateScore scores[]; };
layout(std430, set = 0, binding = 6) buffer Strokes { uvec4 strokes[]; };

layout(push_constant) uniform Push { uint stage; } pc;

// Pyramid stages whose input is larger than 2^HATCH_SMALL_LOG square run as flat 1-D
// dispatches over every receiving level (reduce.comp, expand.comp); the smaller ones all run
// in one workgroup (pyramid_small.comp). Item `g` of a large stage `k` belongs to the first
// receiving level whose range contains it; `outLog` is the log2 size of the image the item
// writes (REDUCE writes R_{k+1}, EXPAND writes A_k).
#define HATCH_SMALL_LOG 6
bool hatchLocate(uint g, uint k, bool expandStage, out uint level, out uint local,
                 out uint outLog) {
    uint start = 0u;
    for (uint l = params.level; l < params.levelCount; ++l) {
        uint sizeLog = sizeLogOf[l];
        if (sizeLog <= uint(HATCH_SMALL_LOG) || k >= sizeLog - uint(HATCH_SMALL_LOG))
            continue;
        uint lg = expandStage ? sizeLog - k : sizeLog - k - 1u;
        uint n = 1u << (2u * lg);
        if (g < start + n) {
            level = l;
            local = g - start;
            outLog = lg;
            return true;
        }
        start += n;
    }
    level = 0u;
    local = 0u;
    outLog = 0u;
    return false;
}

// R_k texel of level l (R_0 is the whiteness of the current image, computed on the fly).
uint hatchReduced(uint l, uint k, uint idx) {
    if (k == 0u)
        return hatchWhiteness(darkness[imageOffset[l] + idx]);
    return pyramid[reduceOffset[l * HATCH_PYRAMID_SLOTS + k] + idx];
}

// The coarse taps of fine coordinate x for EXPAND: x even → x/2-1, x/2, x/2+1 with weights
// 1, 6, 1; x odd → (x-1)/2, (x+1)/2 with weights 4, 4 (the third weight is 0).
void hatchExpandTaps(int x, int mask, out ivec3 at, out ivec3 w) {
    if ((x & 1) == 0) {
        at = ivec3(((x >> 1) - 1) & mask, (x >> 1) & mask, ((x >> 1) + 1) & mask);
        w = ivec3(1, 6, 1);
    } else {
        at = ivec3((x >> 1) & mask, ((x >> 1) + 1) & mask, 0);
        w = ivec3(4, 4, 0);
    }
}
