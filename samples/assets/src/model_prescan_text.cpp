// prescanXml / prescanDirectX / prescanObj / prescanPly / prescanStl: one linear pass each
// over a text (or STL) model file.
#include "model_prescan.hpp"

#include <algorithm>
#include <cstring>

namespace hatch::assets {

namespace {

bool isDigit(char c) {
    return c >= '0' && c <= '9';
}

/// The unsigned integer at the start of `text` (after spaces), if any; saturates.
uint64_t leadingNumber(std::string_view text) {
    size_t at = 0;
    while (at < text.size() && (text[at] == ' ' || text[at] == '\t'))
        ++at;
    uint64_t value = 0;
    for (; at < text.size() && isDigit(text[at]); ++at)
        value = value > (UINT64_MAX - 9) / 10 ? UINT64_MAX : value * 10 + uint64_t(text[at] - '0');
    return value;
}

Error tooDeep(const char* what, uint32_t limit) {
    return makeError(std::string(what) + " are nested deeper than " + std::to_string(limit));
}

} // namespace

Result<void> prescanXml(std::string_view text, const PrescanLimits& limits) {
    uint64_t depth = 0;
    size_t at = 0;
    while ((at = text.find('<', at)) != std::string_view::npos) {
        const std::string_view rest = text.substr(at);
        if (rest.starts_with("<!--")) {
            const size_t end = text.find("-->", at + 4);
            at = end == std::string_view::npos ? text.size() : end + 3;
            continue;
        }
        if (rest.starts_with("<![CDATA[")) {
            const size_t end = text.find("]]>", at + 9);
            at = end == std::string_view::npos ? text.size() : end + 3;
            continue;
        }
        const size_t close = text.find('>', at);
        if (close == std::string_view::npos)
            break;
        const std::string_view tag = text.substr(at + 1, close - at - 1);
        at = close + 1;
        if (tag.empty() || tag[0] == '?' || tag[0] == '!')
            continue;
        if (tag[0] == '/') {
            depth -= depth > 0 ? 1 : 0;
            continue;
        }
        // count="N" claims N elements of an array that follows in the file.
        for (size_t c = tag.find("count=\""); c != std::string_view::npos;
             c = tag.find("count=\"", c + 7))
            if (leadingNumber(tag.substr(c + 7)) > text.size())
                return makeError("an element claims a count of " +
                                 std::to_string(leadingNumber(tag.substr(c + 7))) +
                                 ", more than the file's size");
        if (tag.back() == '/')
            continue;
        if (++depth > limits.maxDepth)
            return tooDeep("XML elements", limits.maxDepth);
    }
    return {};
}

Result<void> prescanDirectX(std::string_view text, const PrescanLimits& limits) {
    if (text.size() < 16 || !text.starts_with("xof "))
        return makeError("not a DirectX .x file (no 'xof ' header)");
    if (text.substr(8, 4) != "txt ")
        return makeError("only text .x files are read (this one is binary or compressed)");
    uint64_t depth = 0;
    for (size_t at = 16; at < text.size(); ++at) {
        const char c = text[at];
        if (c == '{') {
            if (++depth > limits.maxDepth)
                return tooDeep(".x blocks", limits.maxDepth);
        } else if (c == '}') {
            depth -= depth > 0 ? 1 : 0;
        } else if (isDigit(c) && !isDigit(text[at - 1]) && text[at - 1] != '.' &&
                   text[at - 1] != 'e' && text[at - 1] != 'E' && text[at - 1] != '-') {
            // An array size (nVertices; ...) is allocated as claimed: no integer in a text
            // .x file may exceed the file's size.
            const uint64_t value = leadingNumber(text.substr(at));
            while (at + 1 < text.size() && isDigit(text[at + 1]))
                ++at;
            const char next = at + 1 < text.size() ? text[at + 1] : ';';
            const bool isFloat = next == '.' || next == 'e' || next == 'E';
            if (!isFloat && value > text.size())
                return makeError("a count of " + std::to_string(value) +
                                 " is more than the file's size");
        } else if (c == '/' && at + 1 < text.size() && text[at + 1] == '/') {
            at = text.find('\n', at);
            if (at == std::string_view::npos)
                break;
        } else if (c == '#') {
            at = text.find('\n', at);
            if (at == std::string_view::npos)
                break;
        }
    }
    return {};
}

Result<void> prescanObj(std::string_view text, const PrescanLimits& limits) {
    uint64_t groups = 0;
    size_t at = 0;
    while (at < text.size()) {
        size_t end = text.find('\n', at);
        if (end == std::string_view::npos)
            end = text.size();
        std::string_view line = text.substr(at, end - at);
        at = end + 1;
        while (!line.empty() && (line.front() == ' ' || line.front() == '\t'))
            line.remove_prefix(1);
        if (line.starts_with("o ") || line.starts_with("g ") || line.starts_with("o\t") ||
            line.starts_with("g\t") || line.starts_with("usemtl"))
            if (++groups > limits.maxObjGroups)
                return makeError("more than " + std::to_string(limits.maxObjGroups) +
                                 " objects, groups and material switches");
    }
    return {};
}

Result<void> prescanPly(std::string_view text) {
    const size_t headerEnd = text.find("end_header");
    if (!text.starts_with("ply") || headerEnd == std::string_view::npos)
        return makeError("not a PLY file (no ply header ending in end_header)");
    const bool ascii = text.substr(0, headerEnd).find("format ascii") != std::string_view::npos;
    const uint64_t body = text.size() - headerEnd;
    std::string_view header = text.substr(0, headerEnd);
    // element NAME COUNT, followed by its property lines: each element of it takes at least
    // one byte per property in binary, two (a digit and a separator) in ASCII.
    uint64_t claimed = 0;
    uint64_t pendingCount = 0, pendingProperties = 0;
    const auto settle = [&]() -> Result<void> {
        const uint64_t each = std::max<uint64_t>(1, pendingProperties) * (ascii ? 2 : 1);
        if (pendingCount > body || pendingCount * each > body || claimed + pendingCount > body)
            return makeError("the header claims " + std::to_string(pendingCount) +
                             " elements, more than the file holds");
        claimed += pendingCount;
        return {};
    };
    size_t at = 0;
    while (at < header.size()) {
        size_t end = header.find('\n', at);
        if (end == std::string_view::npos)
            end = header.size();
        const std::string_view line = header.substr(at, end - at);
        at = end + 1;
        if (line.starts_with("element ")) {
            if (auto ok = settle(); !ok)
                return ok;
            const size_t space = line.find(' ', 8);
            pendingCount = space == std::string_view::npos ? 0 : leadingNumber(line.substr(space));
            pendingProperties = 0;
        } else if (line.starts_with("property ")) {
            ++pendingProperties;
        }
    }
    return settle();
}

Result<void> prescanStl(std::span<const uint8_t> bytes) {
    const std::string_view text(reinterpret_cast<const char*>(bytes.data()), bytes.size());
    if (text.starts_with("solid") && text.find("facet") != std::string_view::npos)
        return {}; // ASCII: counts are not claimed up front
    if (bytes.size() < 84)
        return makeError("a binary STL file needs an 84-byte header");
    uint32_t triangles = 0;
    std::memcpy(&triangles, bytes.data() + 80, 4);
    if (uint64_t(triangles) * 50 > bytes.size() - 84)
        return makeError("the header claims " + std::to_string(triangles) +
                         " triangles, more than the file holds");
    return {};
}

} // namespace hatch::assets
