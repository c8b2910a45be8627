// escapedText.
#include "hatch/samples/message_text.hpp"

#include <cstdint>

namespace hatch::samples {

namespace {

/// The length of the valid UTF-8 sequence of a printable character at `at`, else 0.
size_t printableUtf8Length(std::string_view text, size_t at) {
    const auto byte = [&](size_t i) { return static_cast<uint8_t>(text[i]); };
    const uint8_t lead = byte(at);
    size_t length = 0;
    uint32_t code = 0;
    if (lead >= 0xC2 && lead <= 0xDF) {
        length = 2;
        code = lead & 0x1Fu;
    } else if (lead >= 0xE0 && lead <= 0xEF) {
        length = 3;
        code = lead & 0x0Fu;
    } else if (lead >= 0xF0 && lead <= 0xF4) {
        length = 4;
        code = lead & 0x07u;
    } else {
        return 0;
    }
    if (at + length > text.size())
        return 0;
    for (size_t i = 1; i < length; ++i) {
        if ((byte(at + i) & 0xC0) != 0x80)
            return 0;
        code = code << 6 | (byte(at + i) & 0x3Fu);
    }
    const uint32_t smallest[] = {0, 0, 0x80, 0x800, 0x10000};
    if (code < smallest[length] || code > 0x10FFFF || (code >= 0xD800 && code <= 0xDFFF))
        return 0; // overlong, beyond Unicode, or a surrogate
    if (code <= 0x9F || (code >= 0x2028 && code <= 0x202E) || (code >= 0x2066 && code <= 0x2069))
        return 0; // C1 controls, line separators and bidirectional overrides
    return length;
}

void appendHex(std::string& out, uint8_t byte) {
    static constexpr char kHex[] = "0123456789abcdef";
    out += "\\x";
    out.push_back(kHex[byte >> 4]);
    out.push_back(kHex[byte & 15]);
}

} // namespace

std::string escapedText(std::string_view text, size_t maxBytes) {
    std::string out;
    size_t at = 0;
    // The limit is on what is written: an escaped byte takes four.
    while (at < text.size() && out.size() < maxBytes) {
        const auto c = static_cast<uint8_t>(text[at]);
        if (c >= 0x20 && c < 0x7F) {
            out.push_back(char(c));
            ++at;
        } else if (c == '\n' || c == '\r' || c == '\t') {
            out += c == '\n' ? "\\n" : c == '\r' ? "\\r" : "\\t";
            ++at;
        } else if (const size_t length = printableUtf8Length(text, at);
                   length > 0 && out.size() + length <= maxBytes) {
            out.append(text.substr(at, length));
            at += length;
        } else if (length > 0) {
            break; // the character would pass the limit
        } else {
            appendHex(out, c);
            ++at;
        }
    }
    if (at < text.size())
        out += "...(" + std::to_string(text.size()) + " bytes)";
    return out;
}

} // namespace hatch::samples
