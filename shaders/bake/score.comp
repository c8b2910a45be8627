#version 460
// Scores every candidate of the step in parallel: one invocation per candidate walks the
// candidate's footprint at each receiving level, summing the weight map under its ink and
// the tone it would add.
#extension GL_GOOGLE_include_directive : require
#include "bake_bindings.glsl"
layout(local_size_x = 64) in;

void main() {
    uint i = gl_GlobalInvocationID.x;
    if (state.done != 0u || i >= params.candidateCount)
        return;
    CellParams p = params;
    StrokeSpec cand = hatchCandidate(p, state.step, i);
    CandidateScore result;
    uint64_t total = uint64_t(0);
    for (uint l = 0u; l < uint(HATCH_MAX_LEVELS); ++l)
        result.measureAdded[l] = uint64_t(0);
    for (uint l = p.level; l < p.levelCount; ++l) {
        uint sizeLog = sizeLogOf[l];
        Footprint f = hatchFootprint(cand, p.halfWidthQ8, sizeLog);
        uint img = imageOffset[l];
        uint map = expandOffset[l * HATCH_PYRAMID_SLOTS];
        uint64_t score = uint64_t(0);
        uint64_t added = uint64_t(0);
        for (int c = 0; c < f.mCount; ++c) {
            int major, first, count;
            hatchColumnRange(f, c, major, first, count);
            for (int j = 0; j < count; ++j) {
                int px, py;
                hatchPixel(f, major, first + j, px, py);
                int cov = hatchCoverage(f, px, py);
                if (cov == 0)
                    continue;
                uint idx = hatchWrapIndex(px, py, sizeLog);
                uint d = darkness[img + idx];
                added += uint64_t(hatchMeasureGain(p.measure, d, hatchInk(d, cov)));
                score += uint64_t(pyramid[map + idx] * uint(cov));
            }
        }
        result.measureAdded[l] = added;
        total += score << hatchLevelShift(p, sizeLog);
    }
    result.goodness = hatchGoodness(p, state, total, result.measureAdded[p.level], cand.len);
    scores[i] = result;
}
