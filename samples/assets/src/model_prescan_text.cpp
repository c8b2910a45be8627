// prescanXml / prescanDirectX / prescanObj / prescanPly / prescanStl: one linear pass each
// over a text (or STL) model file.
#include "model_prescan.hpp"

#include <algorithm>
#include <cstring>
#include <map>
#include <optional>
#include <string>
#include <vector>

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

/// The value of `name="..."` in a tag's text, if there.
std::optional<std::string_view> attribute(std::string_view tag, std::string_view name) {
    for (size_t at = tag.find(name); at != std::string_view::npos; at = tag.find(name, at + 1)) {
        const bool starts = at > 0 && (tag[at - 1] == ' ' || tag[at - 1] == '\t' ||
                                       tag[at - 1] == '\n' || tag[at - 1] == '\r');
        const size_t quote = at + name.size() + 1;
        if (!starts || quote >= tag.size() || tag[at + name.size()] != '=' || tag[quote] != '"')
            continue;
        const size_t end = tag.find('"', quote + 1);
        if (end == std::string_view::npos)
            return std::nullopt;
        return tag.substr(quote + 1, end - quote - 1);
    }
    return std::nullopt;
}

/// Whitespace-separated items in `text`.
uint64_t itemCount(std::string_view text) {
    uint64_t items = 0;
    bool inItem = false;
    for (char c : text) {
        const bool space = c == ' ' || c == '\t' || c == '\n' || c == '\r';
        items += !space && !inItem ? 1 : 0;
        inItem = !space;
    }
    return items;
}

/// Collada arrays and the accessors that read them: assimp reads count × stride values of
/// the array an accessor names without checking that the array holds them.
class ColladaArrays {
public:
    void array(std::string_view tag, std::string_view content) {
        const auto id = attribute(tag, "id");
        if (!id)
            return;
        const uint64_t declared = leadingNumber(attribute(tag, "count").value_or("0"));
        arrays_[std::string(*id)] = std::min(declared, itemCount(content));
    }
    void accessor(std::string_view tag) {
        std::string_view source = attribute(tag, "source").value_or("");
        if (source.starts_with("#"))
            source.remove_prefix(1);
        const uint64_t count = leadingNumber(attribute(tag, "count").value_or("0"));
        const uint64_t stride =
            std::max<uint64_t>(1, leadingNumber(attribute(tag, "stride").value_or("1")));
        const uint64_t offset = leadingNumber(attribute(tag, "offset").value_or("0"));
        const uint64_t need = count == 0                                  ? 0
                              : count > UINT32_MAX || stride > UINT32_MAX ? UINT64_MAX
                                                                          : offset + count * stride;
        accessors_.push_back({std::string(source), need});
    }
    Result<void> check() const {
        for (const auto& [source, need] : accessors_) {
            const auto found = arrays_.find(source);
            const uint64_t has = found == arrays_.end() ? 0 : found->second;
            if (need > has)
                return makeError("an accessor reads " + std::to_string(need) +
                                 " values of the array '" + source + "', which holds " +
                                 std::to_string(has));
        }
        return {};
    }

private:
    std::map<std::string, uint64_t> arrays_; ///< id -> values it really holds
    std::vector<std::pair<std::string, uint64_t>> accessors_;
};

bool isArrayTag(std::string_view tag) {
    const std::string_view name = tag.substr(0, tag.find_first_of(" \t\r\n/"));
    return name.ends_with("_array");
}

Error tooDeep(const char* what, uint32_t limit) {
    return makeError(std::string(what) + " are nested deeper than " + std::to_string(limit));
}

} // namespace

Result<void> prescanXml(std::string_view text, const PrescanLimits& limits) {
    ColladaArrays arrays;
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
        if (tag.starts_with("accessor") && (tag.size() == 8 || tag[8] == ' ' || tag[8] == '\t' ||
                                            tag[8] == '\n' || tag[8] == '\r'))
            arrays.accessor(tag);
        if (tag.back() == '/') {
            if (isArrayTag(tag))
                arrays.array(tag, {});
            continue;
        }
        if (isArrayTag(tag)) {
            const size_t next = text.find('<', at);
            arrays.array(tag, text.substr(at, next == std::string_view::npos ? next : next - at));
        }
        if (++depth > limits.maxDepth)
            return tooDeep("XML elements", limits.maxDepth);
    }
    return arrays.check();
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
