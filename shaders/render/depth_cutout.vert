#version 460
#extension GL_GOOGLE_include_directive : require
#define CUTOUT
#include "depth_vertex.glsl"
