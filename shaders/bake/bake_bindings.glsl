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
