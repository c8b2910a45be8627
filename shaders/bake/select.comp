#version 460
// Picks the best candidate (highest goodness, lowest index on ties), applies the step's
// bookkeeping and records the stroke. One workgroup.
#extension GL_GOOGLE_include_directive : require
#include "bake_bindings.glsl"
layout(local_size_x = 256) in;

shared uint64_t bestGoodness[256];
shared uint bestIndex[256];

void main() {
    uint t = gl_LocalInvocationID.x;
    if (state.done != 0u) {
        if (t == 0u)
            state.hasStroke = 0u;
        return;
    }
    uint count = params.candidateCount;
    uint64_t g = uint64_t(0);
    uint gi = 0xffffffffu;
    for (uint i = t; i < count; i += 256u) {
        uint64_t v = scores[i].goodness;
        if (v > g) {
            g = v;
            gi = i;
        }
    }
    bestGoodness[t] = g;
    bestIndex[t] = gi;
    barrier();
    for (uint stride = 128u; stride > 0u; stride >>= 1) {
        if (t < stride) {
            uint64_t og = bestGoodness[t + stride];
            uint oi = bestIndex[t + stride];
            if (og > bestGoodness[t] || (og == bestGoodness[t] && oi < bestIndex[t])) {
                bestGoodness[t] = og;
                bestIndex[t] = oi;
            }
        }
        barrier();
    }
    if (t != 0u)
        return;
    CellState st = state;
    CellParams p = params;
    uint64_t best = bestGoodness[0];
    StrokeSpec stroke = hatchCandidate(p, st.step, best != uint64_t(0) ? bestIndex[0] : 0u);
    CandidateScore score = scores[best != uint64_t(0) ? bestIndex[0] : 0u];
    hatchFinishStep(st, p, best, stroke, score);
    if (st.hasStroke != 0u)
        strokes[st.strokeCount - 1u] = uvec4(stroke.centerX, stroke.centerY, stroke.len, stroke.angle);
    state = st;
}
