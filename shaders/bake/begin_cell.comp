#version 460
// Starts a cell: resets the per-cell counters and marks it done if the level already
// reached its tone (strokes of coarser levels are drawn into it too).
#extension GL_GOOGLE_include_directive : require
#include "bake_bindings.glsl"
layout(local_size_x = 1) in;

void main() {
    CellState st = state;
    st.step = 0u;
    st.failedRun = 0u;
    st.added = 0u;
    st.hasStroke = 0u;
    st.done = st.measureSum[params.level] >= params.stopAt[params.level] ? 1u : 0u;
    state = st;
}
