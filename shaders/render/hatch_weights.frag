#version 460
#extension GL_GOOGLE_include_directive : require
#define TONE_WEIGHTS
#include "hatch_fragment.glsl"
