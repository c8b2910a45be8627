#version 460
// Packs a TAM that is already on the GPU (an R8 2D-array image, layer = tone, full mip chain)
// into the renderer's sampled form, with no CPU round trip: the same integer formulas as
// engine/src/resources/tam_layers.cpp, so the result is byte-identical to createTam's.
//   MODE_BOX_COPY:  box[mip 0] = source mip 0
//   MODE_BOX_REDUCE: box[mip + 1] = (the 2×2 sum of box[mip] + 2) / 4
//   MODE_PAIRS_SOURCE / MODE_PAIRS_BOX: the tone pairs of one mip (r: tone k - 1 or white,
//   g: tone k, b/a: the blend filtered over two columns at k - 1 and k), one packed RGBA8
//   word a texel, mip-major like the images' packed copy regions.
layout(local_size_x = 64) in;

layout(set = 0, binding = 0) uniform sampler2DArray source; // R8, read with texelFetch
layout(std430, set = 0, binding = 1) buffer Box {
    uint box[]; // one R8 value a word, mip-major
};
layout(std430, set = 0, binding = 2) writeonly buffer Pairs {
    uint pairs[]; // packed RGBA8, mip-major
};

layout(push_constant) uniform Pack {
    uint mode;
    uint size;   // of this mip
    uint layers;
    uint mip;
    uint from;   // word offset of this mip (box chain or pairs)
    uint to;     // word offset of the next mip (box reduce) or of this mip's pairs
} pack;

#define MODE_BOX_COPY 0u
#define MODE_BOX_REDUCE 1u
#define MODE_PAIRS_SOURCE 2u
#define MODE_PAIRS_BOX 3u

// Tone j of the pair's mip at texel (x, y): white below the lightest, the darkest above.
uint extended(int j, uint x, uint y) {
    if (j < 0)
        return 255u;
    uint layer = uint(min(j, int(pack.layers) - 1));
    if (pack.mode == MODE_PAIRS_SOURCE)
        return uint(round(texelFetch(source, ivec3(x, y, layer), int(pack.mip)).r * 255.0));
    return box[pack.from + (layer * pack.size + y) * pack.size + x];
}

uint wide(int j, uint x, uint y) {
    return (extended(j - 1, x, y) + 2u * extended(j, x, y) + extended(j + 1, x, y) + 2u) / 4u;
}

void main() {
    uint area = pack.size * pack.size;
    uint index = gl_GlobalInvocationID.x;
    if (index >= area * pack.layers)
        return;
    uint layer = index / area, texel = index % area;
    uint x = texel % pack.size, y = texel / pack.size;
    if (pack.mode == MODE_BOX_COPY) {
        box[index] = uint(round(texelFetch(source, ivec3(x, y, layer), 0).r * 255.0));
        return;
    }
    if (pack.mode == MODE_BOX_REDUCE) { // pack.size is the destination's
        uint big = pack.size * 2u;
        uint base = pack.from + layer * big * big + 2u * y * big + 2u * x;
        uint sum = box[base] + box[base + 1u] + box[base + big] + box[base + big + 1u];
        box[pack.to + index] = (sum + 2u) / 4u;
        return;
    }
    int k = int(layer);
    uint r = extended(k - 1, x, y), g = extended(k, x, y);
    uint b = wide(k - 1, x, y), a = wide(k, x, y);
    pairs[pack.to + index] = r | (g << 8) | (b << 16) | (a << 24);
}
