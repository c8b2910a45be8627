#version 460
#extension GL_GOOGLE_include_directive : require
#define FIELD_MAPPING
#include "hatch_vertex.glsl"
