// indexFrame: a palette over 6-bit-a-channel colour bins, by median cut where they are many.
#include "gif_palette.hpp"

#include <algorithm>

namespace hatch::render_cli {

namespace {

constexpr uint32_t kBins = 1u << 18;

uint32_t binOf(const uint8_t* p) {
    return uint32_t(p[0] >> 2) << 12 | uint32_t(p[1] >> 2) << 6 | uint32_t(p[2] >> 2);
}

struct Bin {
    uint64_t count = 0, r = 0, g = 0, b = 0;
};

/// The bin's 6-bit value of channel `c`.
int channelOf(uint32_t bin, int c) {
    return int(bin >> (12 - 6 * c) & 63u);
}

/// A range of `used` (the bins in one palette entry) and that entry.
struct Box {
    size_t begin = 0, end = 0, entry = 0;
    int longest = 0, range = 0; ///< the channel it spans most, and by how many bin steps
};

void measure(Box& box, const std::vector<uint32_t>& used) {
    int low[3] = {63, 63, 63}, high[3] = {0, 0, 0};
    for (size_t u = box.begin; u < box.end; ++u)
        for (int c = 0; c < 3; ++c) {
            low[c] = std::min(low[c], channelOf(used[u], c));
            high[c] = std::max(high[c], channelOf(used[u], c));
        }
    box.range = -1;
    for (int c = 0; c < 3; ++c)
        if (high[c] - low[c] > box.range) {
            box.range = high[c] - low[c];
            box.longest = c;
        }
}

/// Median cut: the box that spans most is split across its longest channel where half of its
/// pixels are on each side, until there are 256 boxes (or none spans more than one bin).
/// Reorders `used` so that each box is a range of it.
std::vector<Box> medianCut(std::vector<uint32_t>& used, const std::vector<Bin>& bins) {
    std::vector<Box> boxes(1);
    boxes[0].end = used.size();
    measure(boxes[0], used);
    while (boxes.size() < 256) {
        Box* widest = nullptr;
        for (Box& box : boxes)
            if (box.end - box.begin > 1 && box.range > 0 && (!widest || box.range > widest->range))
                widest = &box;
        if (!widest)
            break;
        const int c = widest->longest;
        std::sort(used.begin() + ptrdiff_t(widest->begin), used.begin() + ptrdiff_t(widest->end),
                  [&](uint32_t a, uint32_t b) {
                      return channelOf(a, c) != channelOf(b, c) ? channelOf(a, c) < channelOf(b, c)
                                                                : a < b;
                  });
        uint64_t total = 0, below = 0;
        for (size_t u = widest->begin; u < widest->end; ++u)
            total += bins[used[u]].count;
        size_t split = widest->begin + 1;
        for (size_t u = widest->begin; u + 1 < widest->end; ++u) {
            below += bins[used[u]].count;
            split = u + 1;
            if (2 * below >= total)
                break;
        }
        Box upper = *widest;
        upper.begin = split;
        upper.entry = boxes.size();
        widest->end = split;
        measure(*widest, used);
        measure(upper, used);
        boxes.push_back(upper); // after the last use of `widest`
    }
    return boxes;
}

} // namespace

IndexedFrame indexFrame(const bake::Image8& rgb) {
    const size_t pixels = size_t(rgb.width) * rgb.height;
    std::vector<Bin> bins(kBins);
    std::vector<uint32_t> used;
    for (size_t i = 0; i < pixels; ++i) {
        const uint8_t* p = &rgb.pixels[i * 3];
        Bin& bin = bins[binOf(p)];
        if (bin.count++ == 0)
            used.push_back(binOf(p));
        bin.r += p[0];
        bin.g += p[1];
        bin.b += p[2];
    }
    IndexedFrame frame;
    std::vector<uint8_t> indexOfBin(kBins, 0);
    const auto setEntry = [&](size_t entry, uint64_t count, uint64_t r, uint64_t g, uint64_t b) {
        const auto mean = [&](uint64_t sum) { return uint8_t((sum + count / 2) / count); };
        frame.palette[entry * 3 + 0] = mean(r);
        frame.palette[entry * 3 + 1] = mean(g);
        frame.palette[entry * 3 + 2] = mean(b);
    };
    if (used.size() <= 256) { // each bin its own entry
        for (size_t e = 0; e < used.size(); ++e) {
            const Bin& bin = bins[used[e]];
            setEntry(e, bin.count, bin.r, bin.g, bin.b);
            indexOfBin[used[e]] = uint8_t(e);
        }
    } else {
        for (const Box& box : medianCut(used, bins)) {
            uint64_t count = 0, r = 0, g = 0, b = 0;
            for (size_t u = box.begin; u < box.end; ++u) {
                const Bin& bin = bins[used[u]];
                count += bin.count;
                r += bin.r;
                g += bin.g;
                b += bin.b;
                indexOfBin[used[u]] = uint8_t(box.entry);
            }
            setEntry(box.entry, count, r, g, b);
        }
    }
    frame.indices.resize(pixels);
    for (size_t i = 0; i < pixels; ++i)
        frame.indices[i] = indexOfBin[binOf(&rgb.pixels[i * 3])];
    return frame;
}

} // namespace hatch::render_cli
