#version 460
#extension GL_GOOGLE_include_directive : require
#define TONE_WEIGHTS
#define VERTEX_COLORS
#include "hatch_fragment.glsl"
