#version 460
#extension GL_GOOGLE_include_directive : require
#define SKINNED
#include "outline_vertex.glsl"
