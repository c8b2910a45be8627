#version 460
// Draws the selected stroke into the current level and every finer level: one invocation
// per footprint column (columns never share a pixel), workgroup row y = level offset.
#extension GL_GOOGLE_include_directive : require
#include "bake_bindings.glsl"
layout(local_size_x = 64) in;

void main() {
    if (state.hasStroke == 0u)
        return;
    uint l = params.level + gl_WorkGroupID.y;
    if (l >= params.levelCount)
        return;
    StrokeSpec s;
    s.centerX = state.selCenterX;
    s.centerY = state.selCenterY;
    s.len = state.selLength;
    s.angle = state.selAngle;
    uint sizeLog = sizeLogOf[l];
    Footprint f = hatchFootprint(s, params.halfWidthQ8, sizeLog);
    int c = int(gl_GlobalInvocationID.x);
    if (c >= f.mCount)
        return;
    uint img = imageOffset[l];
    int major, first, count;
    hatchColumnRange(f, c, major, first, count);
    for (int j = 0; j < count; ++j) {
        int px, py;
        hatchPixel(f, major, first + j, px, py);
        int cov = hatchCoverage(f, px, py);
        if (cov == 0)
            continue;
        uint idx = img + hatchWrapIndex(px, py, sizeLog);
        uint d = darkness[idx];
        darkness[idx] = d + hatchInk(d, cov);
    }
}
