#version 460
#extension GL_GOOGLE_include_directive : require
#define SKINNED
#define TONE_WEIGHTS
#define FIELD_MAPPING
#include "hatch_vertex.glsl"
