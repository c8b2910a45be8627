// bake_control.h — the control block of the GPU-driven bake, shared verbatim by the GLSL
// passes and the C++ job (bake/src/bake_control.hpp). The CPU writes the static part once;
// control.comp, run at the start of every step slot, moves from cell to cell on the GPU and
// writes the group counts of the slot's indirect dispatches (all zero once the bake is done).
//
// Including code defines `uint` and `uvec4` (C++: bake_control.hpp) and includes tam_math.h
// first (HATCH_MAX_LEVELS).
#ifndef HATCH_BAKE_CONTROL_H
#define HATCH_BAKE_CONTROL_H

#define HATCH_MAX_DISPATCHES 32    // indirect dispatches per step slot (snapshot + step passes)
#define HATCH_MAX_MIPS 12          // full mip chain of a 1024 px TAM
#define HATCH_DISPATCH_SNAPSHOT 0u // slot 0: the column snapshot; 1.. are the step passes

// Template flags: which group count a dispatch takes from the current cell.
#define HATCH_GROUPS_Y_RECEIVING 1u  // y = receiving levels (levelCount - level)
#define HATCH_GROUPS_Z_RECEIVING 2u  // z = receiving levels
#define HATCH_GROUPS_X_CANDIDATES 4u // x = ceil(candidateCount / template x)
// x = ceil(n / template x) for the n candidates of [template y, template y + template z)
// below candidateCount; y = z = 1. One part of a scoring split over several dispatches.
#define HATCH_GROUPS_X_CANDIDATE_RANGE 8u

struct BakeControl {
    // ---- static, written by the CPU before the first slot ----
    uint cellCount; // toneCount × levelCount, cells tone-major
    uint levelCount;
    uint toneCount;
    uint strokeLimit;   // the stroke buffer's capacity
    uint dispatchCount; // templates in use (1 + step passes)
    uint texelWords;    // words of the working images' 8-bit snapshot (Σ level texels / 4)
    uint pad0;
    uint pad1;
    uint mipByteOffset[HATCH_MAX_MIPS]; // byte offset of mip m (0 = finest) in the texel buffer
    uint pad2[4];
    uvec4 templates[HATCH_MAX_DISPATCHES]; // x, y, z, HATCH_GROUPS_* flags
    // ---- dynamic, written by control.comp ----
    uint started;      // the first cell has begun
    uint finished;     // every cell is done (or the bake stopped on overflow)
    uint cell;         // the cell being filled
    uint snapshotted;  // tones [0, snapshotted) are in the texel buffer
    uint snapshotFrom; // this slot's snapshot: tones [snapshotFrom, snapshotTo)
    uint snapshotTo;
    uint overflow;                    // the stroke buffer would have overflowed
    uint activeSlots;                 // slots that ran a step
    uvec4 args[HATCH_MAX_DISPATCHES]; // VkDispatchIndirectCommand (x, y, z) at 16-byte stride
};

#endif // HATCH_BAKE_CONTROL_H
