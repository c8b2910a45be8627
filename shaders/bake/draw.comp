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
    if (c < f.overlap) { // shared by both ends of a stroke longer than the tile (rare)
        for (int j = 0; j < count; ++j) {
            int px, py;
            hatchPixel(f, major, first + j, px, py);
            int cov = hatchColumnCoverage(f, c, px, py);
            if (cov == 0)
                continue;
            uint at = img + hatchWrapIndex(px, py, sizeLog);
            uint word = pixels[at];
            uint d = word >> 16;
            pixels[at] = ((d + hatchInk(d, cov)) << 16) | (word & 0xffffu);
        }
        return;
    }
    int da, dp;
    hatchRowSteps(f, da, dp);
    int px, py, a, q;
    hatchPixel(f, major, first, px, py);
    hatchStrokeCoords(f, px, py, a, q);
    for (int j = 0; j < count; ++j, a += da, q += dp) {
        int cov = hatchCoverageAt(f, a >> 12, q >> 12);
        if (cov == 0)
            continue;
        hatchPixel(f, major, first + j, px, py);
        uint at = img + hatchWrapIndex(px, py, sizeLog);
        uint word = pixels[at];
        uint d = word >> 16;
        pixels[at] = ((d + hatchInk(d, cov)) << 16) | (word & 0xffffu);
    }
}
