#version 460
#extension GL_GOOGLE_include_directive : require
#define SKINNED
#define FIELD_MAPPING
#define VERTEX_COLORS
#include "hatch_vertex.glsl"
