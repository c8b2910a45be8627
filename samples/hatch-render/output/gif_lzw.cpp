// appendLzwImageData: variable-length LZW with a hashed code table, codes tracked as a
// decoder sees them.
#include "gif_lzw.hpp"

#include <algorithm>

namespace hatch::render_cli {

namespace {

constexpr uint32_t kMinCodeSize = 8;
constexpr uint32_t kClear = 1u << kMinCodeSize, kEnd = kClear + 1, kFirstFree = kClear + 2;
constexpr uint32_t kMaxCodes = 4096; // 12-bit codes
constexpr uint32_t kTableBits = 13, kTableSize = 1u << kTableBits;

/// The code table: string (prefix code, next index) → code, open addressing.
class CodeTable {
public:
    CodeTable() { clear(); }
    void clear() { std::fill(keys_.begin(), keys_.end(), kEmpty); }
    /// The code of (prefix, index), or kEmpty.
    uint32_t find(uint32_t prefix, uint8_t index) const {
        const uint32_t key = keyOf(prefix, index);
        for (uint32_t slot = slotOf(key);; slot = (slot + 1) & (kTableSize - 1)) {
            if (keys_[slot] == kEmpty)
                return kEmpty;
            if (keys_[slot] == key)
                return codes_[slot];
        }
    }
    void add(uint32_t prefix, uint8_t index, uint32_t code) {
        const uint32_t key = keyOf(prefix, index);
        uint32_t slot = slotOf(key);
        while (keys_[slot] != kEmpty)
            slot = (slot + 1) & (kTableSize - 1);
        keys_[slot] = key;
        codes_[slot] = uint16_t(code);
    }
    static constexpr uint32_t kEmpty = 0xffffffffu;

private:
    static uint32_t keyOf(uint32_t prefix, uint8_t index) { return prefix << 8 | index; }
    static uint32_t slotOf(uint32_t key) { return (key * 2654435761u) >> (32 - kTableBits); }
    std::vector<uint32_t> keys_ = std::vector<uint32_t>(kTableSize);
    std::vector<uint16_t> codes_ = std::vector<uint16_t>(kTableSize);
};

/// Writes codes least significant bit first, at the width a decoder reads them: it adds a
/// table entry for each code after the first since a clear, and reads one bit more once its
/// next free code reaches 2^width (at most 12 bits).
class CodeWriter {
public:
    void put(uint32_t code) {
        bits_ |= uint64_t(code) << bitCount_;
        bitCount_ += width_;
        while (bitCount_ >= 8) {
            bytes.push_back(uint8_t(bits_));
            bits_ >>= 8;
            bitCount_ -= 8;
        }
        if (code == kClear) {
            width_ = kMinCodeSize + 1;
            decoderNext_ = kFirstFree;
            firstAfterClear_ = true;
        } else if (firstAfterClear_) {
            firstAfterClear_ = false;
        } else if (decoderNext_ < kMaxCodes) {
            ++decoderNext_;
            if (decoderNext_ == (1u << width_) && width_ < 12)
                ++width_;
        }
    }
    void flush() {
        if (bitCount_ > 0)
            bytes.push_back(uint8_t(bits_));
        bits_ = 0;
        bitCount_ = 0;
    }
    std::vector<uint8_t> bytes;

private:
    uint64_t bits_ = 0;
    uint32_t bitCount_ = 0, width_ = kMinCodeSize + 1, decoderNext_ = kFirstFree;
    bool firstAfterClear_ = true;
};

} // namespace

void appendLzwImageData(std::vector<uint8_t>& out, std::span<const uint8_t> indices) {
    CodeWriter writer;
    writer.bytes.reserve(indices.size() / 4 + 16);
    CodeTable table;
    writer.put(kClear);
    if (!indices.empty()) {
        uint32_t next = kFirstFree;
        uint32_t prefix = indices[0];
        for (size_t i = 1; i < indices.size(); ++i) {
            const uint8_t index = indices[i];
            if (const uint32_t code = table.find(prefix, index); code != CodeTable::kEmpty) {
                prefix = code;
                continue;
            }
            writer.put(prefix);
            if (next < kMaxCodes) {
                table.add(prefix, index, next++);
            } else { // the table is full: start again
                writer.put(kClear);
                table.clear();
                next = kFirstFree;
            }
            prefix = index;
        }
        writer.put(prefix);
    }
    writer.put(kEnd);
    writer.flush();

    out.push_back(uint8_t(kMinCodeSize));
    for (size_t at = 0; at < writer.bytes.size(); at += 255) {
        const size_t length = std::min<size_t>(255, writer.bytes.size() - at);
        out.push_back(uint8_t(length));
        out.insert(out.end(), writer.bytes.begin() + ptrdiff_t(at),
                   writer.bytes.begin() + ptrdiff_t(at + length));
    }
    out.push_back(0); // block terminator
}

} // namespace hatch::render_cli
