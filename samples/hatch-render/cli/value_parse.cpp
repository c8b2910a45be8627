// The value parsers of value_parse.hpp, on std::from_chars.
#include "value_parse.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>

namespace hatch::render_cli {

namespace {

std::string formatNumber(float value) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%g", static_cast<double>(value));
    return buffer;
}

} // namespace

bool NumberRange::contains(float value) const {
    if (minOpen ? value <= min : value < min)
        return false;
    return value <= max;
}

std::string NumberRange::describe() const {
    const bool bottom = min > -kUnbounded;
    const bool top = max < kUnbounded;
    if (!bottom && !top)
        return "a number";
    if (!top)
        return "a number " + std::string(minOpen ? "> " : ">= ") + formatNumber(min);
    if (!bottom)
        return "a number <= " + formatNumber(max);
    return "a number in " + std::string(minOpen ? "(" : "[") + formatNumber(min) + ", " +
           formatNumber(max) + "]";
}

Result<float> parseNumber(std::string_view text, const NumberRange& range) {
    float value = 0;
    const char* end = text.data() + text.size();
    const auto [ptr, ec] = std::from_chars(text.data(), end, value);
    if (text.empty() || ec != std::errc() || ptr != end || !std::isfinite(value) ||
        !range.contains(value))
        return makeError("expected " + range.describe());
    return value;
}

Result<uint32_t> parseCount(std::string_view text, uint32_t min, uint32_t max) {
    uint32_t value = 0;
    const char* end = text.data() + text.size();
    const auto [ptr, ec] = std::from_chars(text.data(), end, value);
    if (text.empty() || ec != std::errc() || ptr != end || value < min || value > max)
        return makeError("expected an integer in " + std::to_string(min) + ".." +
                         std::to_string(max));
    return value;
}

std::vector<std::string_view> splitAt(std::string_view text, char separator) {
    std::vector<std::string_view> parts;
    size_t start = 0;
    while (true) {
        const size_t end = text.find(separator, start);
        if (end == std::string_view::npos) {
            parts.push_back(text.substr(start));
            return parts;
        }
        parts.push_back(text.substr(start, end - start));
        start = end + 1;
    }
}

Result<std::vector<float>> parseNumbers(std::string_view text, size_t count,
                                        const NumberRange& range) {
    const std::vector<std::string_view> parts = splitAt(text, ',');
    const auto expected = [&] {
        return makeError("expected " + std::to_string(count) + " comma-separated numbers" +
                         (range.min > -kUnbounded || range.max < kUnbounded
                              ? ", each " + range.describe().substr(2)
                              : std::string()));
    };
    if (parts.size() != count)
        return expected();
    std::vector<float> values;
    for (const std::string_view part : parts) {
        auto value = parseNumber(part, range);
        if (!value)
            return expected();
        values.push_back(*value);
    }
    return values;
}

Result<std::array<float, 3>> parseColor(std::string_view text) {
    auto values = parseNumbers(text, 3, {0.0f, 1.0f});
    if (!values)
        return makeError("expected R,G,B with each in [0, 1]");
    return std::array<float, 3>{(*values)[0], (*values)[1], (*values)[2]};
}

} // namespace hatch::render_cli
