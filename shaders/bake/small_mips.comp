#version 460
// Mip pc.stage of the TAM below its coarsest level, 2×2 box filtered (rounded) from the
// next finer mip, for every tone (as boxFilterSmallMips on the CPU). One invocation per word
// of the mip's texels; bytes past the mip's end are left as they are.
#extension GL_GOOGLE_include_directive : require
#include "bake_bindings.glsl"
layout(local_size_x = 64) in;

uint texelAt(uint byteOffset) {
    return (texelWords[byteOffset >> 2] >> (8u * (byteOffset & 3u))) & 0xffu;
}

void main() {
    uint mip = pc.stage;
    uint finestLog = sizeLogOf[ctl.levelCount - 1u];
    uint sizeLog = finestLog - mip;
    uint size = 1u << sizeLog;
    uint n = size * size;
    uint begin = ctl.mipByteOffset[mip];
    uint end = begin + n * ctl.toneCount;
    uint srcBegin = ctl.mipByteOffset[mip - 1u];
    uint srcSize = 2u * size;
    uint g = gl_GlobalInvocationID.x;
    uint first = begin + 4u * g;
    if (first >= end)
        return;
    uint word = texelWords[first >> 2];
    for (uint j = 0u; j < 4u && first + j < end; ++j) {
        uint at = first + j - begin;
        uint tone = at / n;
        uint p = at - tone * n;
        uint x = p & (size - 1u);
        uint y = p >> sizeLog;
        uint src = srcBegin + tone * srcSize * srcSize + 2u * y * srcSize + 2u * x;
        uint sum = texelAt(src) + texelAt(src + 1u) + texelAt(src + srcSize) +
                   texelAt(src + srcSize + 1u);
        word = (word & ~(0xffu << (8u * j))) | (((sum + 2u) / 4u) << (8u * j));
    }
    texelWords[first >> 2] = word;
}
