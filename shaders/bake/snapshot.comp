#version 460
// Snapshots the working images into tones [snapshotFrom, snapshotTo) of the TAM's texel
// buffer as 8-bit intensity (255 = white paper), four texels per word. z slice = tone; the
// items of all levels are numbered one after the other. Runs only in slots where control.comp
// left a column behind (zero groups otherwise).
#extension GL_GOOGLE_include_directive : require
#include "bake_bindings.glsl"
layout(local_size_x = 64) in;

uint intensity(uint word) {
    uint dark8 = ((word >> 16) * 255u + 32767u) / 65535u;
    return 255u - dark8;
}

void main() {
    uint tone = ctl.snapshotFrom + gl_WorkGroupID.z;
    uint levels = ctl.levelCount;
    uint stride = gl_NumWorkGroups.x * gl_WorkGroupSize.x;
    for (uint g = gl_GlobalInvocationID.x, i = 0u; i < pc.items && g < ctl.texelWords;
         ++i, g += stride) {
        uint texel = 4u * g; // index into the concatenated working images
        uint l = 0u;
        while (l + 1u < levels && texel >= imageOffset[l + 1u])
            ++l;
        uint at = texel - imageOffset[l];
        uint n = 1u << (2u * sizeLogOf[l]);
        uint mip = levels - 1u - l;
        uint src = imageOffset[l] + at;
        uint word = intensity(HATCH_PIXEL(src)) | (intensity(HATCH_PIXEL(src + 1u)) << 8) |
                    (intensity(HATCH_PIXEL(src + 2u)) << 16) | (intensity(HATCH_PIXEL(src + 3u)) << 24);
        texelWords[(ctl.mipByteOffset[mip] + n * tone + at) >> 2] = word;
    }
}
