// The typed reads of json_value.hpp.
#include "json_value.hpp"

#include <cmath>
#include <cstdio>

namespace hatch::render_cli {

namespace {

std::string typeName(const Json& value) {
    if (value.is_null())
        return "null";
    if (value.is_boolean())
        return "a boolean";
    if (value.is_number())
        return "a number";
    if (value.is_string())
        return "a string";
    if (value.is_array())
        return "an array";
    return "an object";
}

Error expected(const std::string& path, const std::string& what, const Json& value) {
    return errorAt(path,
                   std::string("expected ").append(what).append(", got ").append(typeName(value)));
}

/// A number as from_chars reads it back: enough digits for a float.
std::string numberText(const Json& value) {
    if (value.is_number_unsigned())
        return std::to_string(value.get<uint64_t>());
    if (value.is_number_integer())
        return std::to_string(value.get<int64_t>());
    char buffer[40];
    std::snprintf(buffer, sizeof buffer, "%.9g", value.get<double>());
    return buffer;
}

std::string joined(const std::vector<std::string_view>& names) {
    std::string text;
    for (const std::string_view name : names) {
        if (!text.empty())
            text.append(", ");
        text.append(name);
    }
    return text;
}

Result<void> checkKeys(const Json& value, const std::string& path,
                       const std::vector<std::string_view>& allowed) {
    if (!value.is_object())
        return expected(path.empty() ? "the scene" : path, "an object", value);
    for (const auto& [key, member] : value.items()) {
        bool known = false;
        for (const std::string_view name : allowed)
            known = known || name == key;
        if (!known)
            return errorAt(
                childPath(path, key),
                std::string("unknown key (expected one of ").append(joined(allowed)).append(")"));
    }
    return {};
}

} // namespace

std::string childPath(const std::string& parent, std::string_view key) {
    if (parent.empty())
        return std::string(key);
    return std::string(parent).append(".").append(key);
}

std::string indexPath(const std::string& parent, size_t index) {
    return std::string(parent).append("[").append(std::to_string(index)).append("]");
}

Error errorAt(const std::string& path, const std::string& message) {
    return makeError(std::string(path).append(": ").append(message));
}

Result<void> checkObject(const Json& value, const std::string& path,
                         std::initializer_list<std::string_view> allowed) {
    return checkKeys(value, path, std::vector<std::string_view>(allowed));
}

Result<void> checkObject(const Json& value, const std::string& path,
                         const std::vector<std::string>& allowed) {
    return checkKeys(value, path, std::vector<std::string_view>(allowed.begin(), allowed.end()));
}

Result<void> checkArray(const Json& value, const std::string& path, size_t min, size_t max,
                        std::string_view noun) {
    const std::string what = std::string("an array of ")
                                 .append(std::to_string(min))
                                 .append("..")
                                 .append(std::to_string(max))
                                 .append(" ")
                                 .append(noun);
    if (!value.is_array())
        return expected(path, what, value);
    if (value.size() < min || value.size() > max)
        return errorAt(path, std::string("expected ")
                                 .append(what)
                                 .append(", got ")
                                 .append(std::to_string(value.size())));
    return {};
}

Result<float> numberAt(const Json& value, const std::string& path, const NumberRange& range) {
    if (!value.is_number())
        return expected(path, range.describe(), value);
    const double number = value.get<double>();
    const auto narrowed = static_cast<float>(number);
    if (!std::isfinite(number) || !std::isfinite(narrowed) || !range.contains(narrowed))
        return errorAt(path, std::string("expected ").append(range.describe()));
    return narrowed;
}

Result<uint32_t> countAt(const Json& value, const std::string& path, uint32_t min, uint32_t max) {
    const std::string what = "an integer in " + std::to_string(min) + ".." + std::to_string(max);
    if (!value.is_number_integer())
        return expected(path, what, value);
    const bool inRange =
        value.is_number_unsigned()
            ? value.get<uint64_t>() >= min && value.get<uint64_t>() <= max
            : value.get<int64_t>() >= int64_t(min) && value.get<int64_t>() <= int64_t(max);
    if (!inRange)
        return errorAt(path, std::string("expected ").append(what));
    return static_cast<uint32_t>(value.get<uint64_t>());
}

template <size_t N>
Result<std::array<float, N>> numbersAt(const Json& value, const std::string& path,
                                       const NumberRange& range) {
    if (!value.is_array() || value.size() != N)
        return expected(path, "an array of " + std::to_string(N) + " numbers", value);
    std::array<float, N> numbers{};
    for (size_t i = 0; i < N; ++i) {
        auto number = numberAt(value[i], indexPath(path, i), range);
        if (!number)
            return number.error();
        numbers[i] = *number;
    }
    return numbers;
}

template Result<std::array<float, 2>> numbersAt<2>(const Json&, const std::string&,
                                                   const NumberRange&);
template Result<std::array<float, 3>> numbersAt<3>(const Json&, const std::string&,
                                                   const NumberRange&);
template Result<std::array<float, 4>> numbersAt<4>(const Json&, const std::string&,
                                                   const NumberRange&);

Result<std::string> textAt(const Json& value, const std::string& path) {
    if (!value.is_string())
        return expected(path, "a string", value);
    return value.get<std::string>();
}

Result<bool> boolAt(const Json& value, const std::string& path) {
    if (!value.is_boolean())
        return expected(path, "true or false", value);
    return value.get<bool>();
}

Result<std::string> flagTextAt(const Json& value, const std::string& path, JsonType type) {
    switch (type) {
    case JsonType::Number:
        if (!value.is_number())
            return expected(path, "a number", value);
        return numberText(value);
    case JsonType::Integer:
        if (!value.is_number_integer())
            return expected(path, "an integer", value);
        return numberText(value);
    case JsonType::Text:
        return textAt(value, path);
    case JsonType::Numbers2:
    case JsonType::Numbers3:
    case JsonType::Numbers:
        break;
    }
    const size_t count = type == JsonType::Numbers2 ? 2 : type == JsonType::Numbers3 ? 3 : 0;
    const std::string what = count ? "an array of " + std::to_string(count) + " numbers"
                                   : std::string("an array of numbers");
    if (!value.is_array() || (count && value.size() != count) || value.empty())
        return expected(path, what, value);
    std::string text;
    for (size_t i = 0; i < value.size(); ++i) {
        if (!value[i].is_number())
            return expected(indexPath(path, i), "a number", value[i]);
        if (i)
            text.push_back(',');
        text.append(numberText(value[i]));
    }
    return text;
}

} // namespace hatch::render_cli
