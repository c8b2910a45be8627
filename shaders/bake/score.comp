#version 460
// Scores the candidates of the step (all, or one range of them: see main). One subgroup per
// candidate: its lanes walk adjacent columns of the candidate's footprint at each receiving
// level (coherent control flow and memory access), summing the weight map under the ink and
// the tone the stroke would add; lanes combine with subgroupAdd. Integer sums, so the order is
// free and the result equals the CPU reference exactly.
#extension GL_GOOGLE_include_directive : require
#extension GL_KHR_shader_subgroup_arithmetic : require
#include "bake_bindings.glsl"
layout(local_size_x = 64) in;

// Sum over the subgroup of a per-lane value < 2^32, exactly, as 64 bits.
uint64_t laneSum(uint v) {
    uint lo = subgroupAdd(v & 0xffffu);
    uint hi = subgroupAdd(v >> 16);
    return (uint64_t(hi) << 16) + uint64_t(lo);
}

// The ink of column c: the stroke coordinates step incrementally down the column (exactly
// the values hatchCoverage computes directly).
void column(Footprint f, int c, uint img, uint sizeLog, uint measure, int da, int dp,
            inout uint score, inout uint added) {
    int major, first, count;
    hatchColumnRange(f, c, major, first, count);
    int px, py, a, q;
    hatchPixel(f, major, first, px, py);
    hatchStrokeCoords(f, px, py, a, q);
    for (int j = 0; j < count; ++j, a += da, q += dp) {
        int cov = hatchCoverageAt(f, a >> 12, q >> 12);
        if (cov == 0)
            continue;
        hatchPixel(f, major, first + j, px, py);
        uint word = HATCH_PIXEL(img + hatchWrapIndex(px, py, sizeLog));
        uint d = word >> 16;
        added += hatchMeasureGain(measure, d, hatchInk(d, cov));
        score += (word & 0xffffu) * uint(cov);
    }
}

// A column shared by both ends of a stroke longer than the tile (rare, kept out of the hot
// loop above).
void overlapColumn(Footprint f, int c, uint img, uint sizeLog, uint measure, inout uint score,
                   inout uint added) {
    int major, first, count;
    hatchColumnRange(f, c, major, first, count);
    for (int j = 0; j < count; ++j) {
        int px, py;
        hatchPixel(f, major, first + j, px, py);
        int cov = hatchColumnCoverage(f, c, px, py);
        if (cov == 0)
            continue;
        uint word = HATCH_PIXEL(img + hatchWrapIndex(px, py, sizeLog));
        uint d = word >> 16;
        added += hatchMeasureGain(measure, d, hatchInk(d, cov));
        score += (word & 0xffffu) * uint(cov);
    }
}

// The dispatch scores candidates [pc.stage, pc.stage + pc.items): all of them in one dispatch
// (0, ~0u), or one part of a step split into sub-steps (HATCH_GROUPS_X_CANDIDATE_RANGE).
void main() {
    uint index = gl_WorkGroupID.x * gl_NumSubgroups + gl_SubgroupID;
    uint cand = pc.stage + index;
    CellState st = hatchLoadState();
    CellParams p = hatchLoadParams();
    if (st.done != 0u || index >= pc.items || cand >= p.candidateCount)
        return;
    uint lane = gl_SubgroupInvocationID;
    uint lanes = gl_SubgroupSize;
    StrokeSpec s = hatchCandidate(p, st.step, cand);
    CandidateScore result;
    for (uint l = 0u; l < uint(HATCH_MAX_LEVELS); ++l)
        result.measureAdded[l] = uint64_t(0);
    uint64_t total = uint64_t(0);
    for (uint l = p.level; l < p.levelCount; ++l) {
        uint sizeLog = sizeLogOf[l];
        Footprint f = hatchFootprint(s, p.halfWidthQ8, sizeLog);
        uint img = imageOffset[l];
        int da, dp;
        hatchRowSteps(f, da, dp);
        uint score = 0u; // this lane's columns: < 2^8 × 2^11 × 2^12 for any footprint
        uint added = 0u; // < 65535 × 2^15 px
        // Overlap columns (if any) first, then the rest: no branch in the hot loop.
        for (int c = int(lane); c < f.overlap; c += int(lanes))
            overlapColumn(f, c, img, sizeLog, p.measure, score, added);
        for (int c = f.overlap + int(lane); c < f.mCount; c += int(lanes))
            column(f, c, img, sizeLog, p.measure, da, dp, score, added);
        result.measureAdded[l] = laneSum(added);
        total += laneSum(score) << hatchLevelShift(p, sizeLog);
    }
    if (lane != 0u)
        return;
    result.goodness = hatchGoodness(p, st, total, result.measureAdded[p.level], s.len);
    scores[cand] = result;
}
