#version 460
// Runs first in every step slot: decides on the GPU what the slot does. When the current
// cell is done it records the cell's results and begins the next cell that needs a step
// (copying its parameters from the cell table; a cell that already reached its tone from
// coarser strokes is done at once, as in the CPU reference's beginCell). When it leaves a
// tone column behind, the slot snapshots that column. Then it writes the group counts of
// the slot's indirect dispatches: the step passes sized for the cell's receiving levels
// and candidate count, or zero once every cell is done.
#extension GL_GOOGLE_include_directive : require
#define HATCH_WRITES_PARAMS
#include "bake_bindings.glsl"
layout(local_size_x = 1) in;

void main() {
    uint snapFrom = ctl.snapshotted;
    uint snapTo = snapFrom;
    bool stepping = false;
    if (ctl.finished == 0u) {
        if (ctl.started == 0u || state.done != 0u) {
            CellState st = state;
            uint cell = ctl.cell;
            if (ctl.started != 0u) {
                cellResults[cell] = uvec4(st.added, st.step, st.strokeCount, 0u);
                cell += 1u;
            }
            ctl.started = 1u;
            for (;;) {
                if (cell >= ctl.cellCount) {
                    ctl.finished = 1u;
                    snapTo = ctl.toneCount;
                    break;
                }
                // Every tone left of this cell's column is complete.
                snapTo = max(snapTo, cell / ctl.levelCount);
                CellParams p = cellTable[cell];
                st.step = 0u;
                st.failedRun = 0u;
                st.added = 0u;
                st.hasStroke = 0u;
                st.done = st.measureSum[p.level] >= p.stopAt[p.level] ? 1u : 0u;
                if (st.done == 0u) {
                    params = p;
                    stepping = true;
                    break;
                }
                cellResults[cell] = uvec4(0u, 0u, st.strokeCount, 0u);
                cell += 1u;
            }
            ctl.cell = cell;
            state = st;
        } else {
            stepping = true;
        }
        if (stepping && state.strokeCount >= ctl.strokeLimit) {
            ctl.overflow = 1u;
            ctl.finished = 1u;
            stepping = false;
        }
    }
    ctl.snapshotFrom = snapFrom;
    ctl.snapshotTo = snapTo;
    ctl.snapshotted = snapTo;
    uvec4 snap = ctl.templates[HATCH_DISPATCH_SNAPSHOT];
    ctl.args[HATCH_DISPATCH_SNAPSHOT] =
        snapTo > snapFrom ? uvec4(snap.x, 1u, snapTo - snapFrom, 0u) : uvec4(0u);
    uint receiving = params.levelCount - params.level;
    uint candidates = params.candidateCount;
    for (uint i = 1u; i < ctl.dispatchCount; ++i) {
        uvec4 t = ctl.templates[i];
        uvec4 a = uvec4(t.xyz, 0u);
        if ((t.w & HATCH_GROUPS_X_CANDIDATES) != 0u)
            a.x = (candidates + t.x - 1u) / t.x;
        if ((t.w & HATCH_GROUPS_X_CANDIDATE_RANGE) != 0u) {
            uint n = candidates > t.y ? min(candidates - t.y, t.z) : 0u;
            a = uvec4((n + t.x - 1u) / t.x, n > 0u ? 1u : 0u, n > 0u ? 1u : 0u, 0u);
        }
        if ((t.w & HATCH_GROUPS_Y_RECEIVING) != 0u)
            a.y = receiving;
        if ((t.w & HATCH_GROUPS_Z_RECEIVING) != 0u)
            a.z = receiving;
        ctl.args[i] = stepping ? a : uvec4(0u);
    }
    if (stepping)
        ctl.activeSlots += 1u;
}
