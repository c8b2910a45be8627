// Resources shared by every bake pass. Include from each .comp after #version.
#extension GL_EXT_shader_explicit_arithmetic_types_int64 : require

// Read-only data is read through texel buffers: on CPU devices (lavapipe) a texel fetch is a
// vector gather, while a storage-buffer load runs a branchy loop over the lanes. The same
// buffers are written as storage buffers (bindings 2 and 3); barriers order the two.
layout(set = 0, binding = 7) uniform isamplerBuffer trigTex;
layout(set = 0, binding = 8) uniform usamplerBuffer profileTex;
layout(set = 0, binding = 13) uniform usamplerBuffer pixelsTex;
layout(set = 0, binding = 14) uniform usamplerBuffer pyramidTex;

#define HATCH_TABLES_PARAM
#define HATCH_TABLES_ARG
#define HATCH_TRIG(i) texelFetch(trigTex, int(i)).r
#define HATCH_PROFILE(i) texelFetch(profileTex, int(i)).r
layout(set = 0, binding = 15) uniform usamplerBuffer paramsTex; // words of `params`
layout(set = 0, binding = 16) uniform usamplerBuffer stateTex;  // words of `state`
// A pixel word (darkness | weight) and a pyramid word, as they were before this dispatch.
#define HATCH_PIXEL(i) texelFetch(pixelsTex, int(i)).r
#define HATCH_PYRAMID(i) texelFetch(pyramidTex, int(i)).r
#include "tam_math.h"

#define HATCH_PYRAMID_SLOTS 12

#include "bake_control.h"

// The current cell's parameters: control.comp copies them from the cell table (binding 9).
#ifdef HATCH_WRITES_PARAMS
layout(std430, set = 0, binding = 0) restrict buffer Params { CellParams params; };
#else
layout(std430, set = 0, binding = 0) restrict readonly buffer Params { CellParams params; };
#endif
layout(std430, set = 0, binding = 1) buffer State { CellState state; };
// Each pixel of each level is one word: Q16 darkness in the high half, the level's weight map
// (A_0 of its pyramid, < 2^11) in the low half, so scoring reads both with one load.
layout(std430, set = 0, binding = 2) restrict buffer Images { uint pixels[]; };
layout(std430, set = 0, binding = 3) restrict buffer Pyramid { uint pyramid[]; };
layout(std430, set = 0, binding = 4) restrict readonly buffer Layout {
    uint imageOffset[HATCH_MAX_LEVELS];
    uint sizeLogOf[HATCH_MAX_LEVELS];
    uint reduceOffset[HATCH_MAX_LEVELS * HATCH_PYRAMID_SLOTS];
    uint expandOffset[HATCH_MAX_LEVELS * HATCH_PYRAMID_SLOTS];
    uint tmpOffset[HATCH_MAX_LEVELS]; // separable-pass scratch, (size/2) × size per level
};
layout(std430, set = 0, binding = 5) restrict buffer Scores { CandidateScore scores[]; };
layout(std430, set = 0, binding = 6) restrict buffer Strokes { uvec4 strokes[]; };
layout(std430, set = 0, binding = 9) restrict readonly buffer CellTable { CellParams cellTable[]; };
layout(std430, set = 0, binding = 10) buffer Control { BakeControl ctl; };
// Per cell once it is done: strokes added, steps run, strokes recorded in total.
layout(std430, set = 0, binding = 11) restrict buffer CellResults { uvec4 cellResults[]; };
// The TAM's 8-bit texels, laid out like the KTX2 level data (Tam::texels), 4 per word.
layout(std430, set = 0, binding = 12) restrict buffer Texels { uint texelWords[]; };

uint64_t hatchWord64(usamplerBuffer words, int at) {
    return uint64_t(texelFetch(words, at).r) | (uint64_t(texelFetch(words, at + 1).r) << 32);
}

// The current cell's parameters and state as they were before this dispatch, read through
// texel buffers (std430 word layout of CellParams / CellState). For passes that read them in
// every invocation: a storage-buffer load of a struct costs a loop over lanes per word on
// lavapipe.
CellParams hatchLoadParams() {
    CellParams p;
    for (int l = 0; l < HATCH_MAX_LEVELS; ++l) {
        p.stopAt[l] = hatchWord64(paramsTex, 2 * l);
        p.nearAt[l] = hatchWord64(paramsTex, 16 + 2 * l);
        p.rejectAbove[l] = hatchWord64(paramsTex, 32 + 2 * l);
    }
    p.seedLo = texelFetch(paramsTex, 48).r;
    p.seedHi = texelFetch(paramsTex, 49).r;
    p.tone = texelFetch(paramsTex, 50).r;
    p.level = texelFetch(paramsTex, 51).r;
    p.levelCount = texelFetch(paramsTex, 52).r;
    p.coarsestLog = texelFetch(paramsTex, 53).r;
    p.candidateCount = texelFetch(paramsTex, 54).r;
    p.layerMask = texelFetch(paramsTex, 55).r;
    p.measure = texelFetch(paramsTex, 56).r;
    p.lenMinQ16 = texelFetch(paramsTex, 57).r;
    p.lenMaxQ16 = texelFetch(paramsTex, 58).r;
    p.jitterSteps = texelFetch(paramsTex, 59).r;
    p.halfWidthQ8 = int(texelFetch(paramsTex, 60).r);
    p.stipple = texelFetch(paramsTex, 61).r;
    p.maxSteps = texelFetch(paramsTex, 62).r;
    p.pad0 = 0u;
    for (int k = 0; k < HATCH_MAX_LAYERS; ++k)
        p.layerAngle[k] = texelFetch(paramsTex, 64 + k).r;
    return p;
}

CellState hatchLoadState() {
    CellState st;
    for (int l = 0; l < HATCH_MAX_LEVELS; ++l)
        st.measureSum[l] = hatchWord64(stateTex, 2 * l);
    st.step = texelFetch(stateTex, 16).r;
    st.failedRun = texelFetch(stateTex, 17).r;
    st.done = texelFetch(stateTex, 18).r;
    st.added = texelFetch(stateTex, 19).r;
    st.strokeCount = texelFetch(stateTex, 20).r;
    st.hasStroke = texelFetch(stateTex, 21).r;
    st.selCenterX = texelFetch(stateTex, 22).r;
    st.selCenterY = texelFetch(stateTex, 23).r;
    st.selLength = texelFetch(stateTex, 24).r;
    st.selAngle = texelFetch(stateTex, 25).r;
    st.pad0 = 0u;
    st.pad1 = 0u;
    return st;
}

// stage: pyramid stage k; items: work items per invocation in flat passes (1 on GPUs; more on
// CPU devices, where each workgroup has a fixed cost).
layout(push_constant) uniform Push { uint stage; uint items; } pc;

// Pyramid stages whose input is larger than 2^HATCH_SMALL_LOG square run as separable
// passes, each one dispatch whose z slices are the receiving levels: REDUCE as a horizontal
// then a vertical pass, EXPAND likewise. The intermediate sums are kept unrounded, so the result
// equals the direct 2-D formula of the CPU reference. Smaller stages all run in one
// workgroup (pyramid_small.comp).
#define HATCH_SMALL_LOG 3
#define HATCH_PASS_REDUCE_H 0u // items: (src/2) × src, writes tmp
#define HATCH_PASS_REDUCE_V 1u // items: (src/2)², writes R_{k+1}
#define HATCH_PASS_EXPAND_H 2u // items: fine × (fine/2), writes tmp
#define HATCH_PASS_EXPAND_V 3u // items: fine², writes A_k
#define HATCH_PASS_REDUCE 4u   // direct 5×5 REDUCE (stages k >= 1): items (src/2)²
#define HATCH_PASS_EXPAND 5u   // direct EXPAND (stages k >= 1): items fine²

// log2 of the item count of `pass` at stage k for a level of 2^sizeLog (0 = no such stage).
uint hatchPassItemsLog(uint pass, uint k, uint sizeLog) {
    if (sizeLog <= uint(HATCH_SMALL_LOG) || k >= sizeLog - uint(HATCH_SMALL_LOG))
        return 0u;
    uint srcLog = sizeLog - k; // REDUCE input = EXPAND output
    // Stage 0 (the largest) runs separable; the others run as one direct pass each.
    bool separable = pass <= HATCH_PASS_EXPAND_V;
    if (separable != (k == 0u))
        return 0u;
    if (pass == HATCH_PASS_REDUCE_V || pass == HATCH_PASS_REDUCE)
        return 2u * (srcLog - 1u);
    if (pass == HATCH_PASS_EXPAND_V || pass == HATCH_PASS_EXPAND)
        return 2u * srcLog;
    return 2u * srcLog - 1u;
}

// R_k texel of level l (R_0 is the whiteness of the current image, computed on the fly).
uint hatchReduced(uint l, uint k, uint idx) {
    if (k == 0u)
        return hatchWhiteness(HATCH_PIXEL(imageOffset[l] + idx) >> 16);
    return HATCH_PYRAMID(reduceOffset[l * HATCH_PYRAMID_SLOTS + k] + idx);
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

// Stores the weight map value of pixel idx of level l (A_0), keeping its darkness.
void hatchStoreWeight(uint l, uint idx, uint weight) {
    uint at = imageOffset[l] + idx;
    pixels[at] = (pixels[at] & 0xffff0000u) | weight;
}

// Per-row steps of the unshifted stroke coordinates along a footprint column.
void hatchRowSteps(Footprint f, out int da, out int dp) {
    if (f.xMajor != 0) { // rows step y
        da = 256 * f.s;
        dp = 256 * f.c;
    } else {             // rows step x
        da = 256 * f.c;
        dp = -256 * f.s;
    }
}

// The receiving level of this workgroup's z slice and the item count of `pass` there; false
// when the level has no such stage.
bool hatchPassLevel(uint pass, out uint level, out uint sizeLog, out uint items) {
    level = params.level + gl_WorkGroupID.z;
    sizeLog = sizeLogOf[level];
    uint itemsLog = hatchPassItemsLog(pass, pc.stage, sizeLog);
    items = 1u << itemsLog;
    return itemsLog != 0u;
}
