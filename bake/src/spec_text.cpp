// TamSpec <-> text: the field table, strict number parsing and the "key=value" format.
#include "hatch/bake/spec_text.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <functional>
#include <limits>
#include <system_error>

namespace hatch::bake {

namespace {

// --- parsing of single values; messages omit the key, setSpecField prefixes it ---

std::string quoted(std::string_view value) {
    // Built by appending: GCC 12 warns falsely (-Wrestrict, PR 105651) on "'" + string at -O3.
    std::string out;
    out.reserve(value.size() + 2);
    out.push_back('\'');
    out.append(value);
    out.push_back('\'');
    return out;
}

std::string_view trimmed(std::string_view s) {
    const auto isSpace = [](char c) { return c == ' ' || c == '\t' || c == '\r'; };
    while (!s.empty() && isSpace(s.front()))
        s.remove_prefix(1);
    while (!s.empty() && isSpace(s.back()))
        s.remove_suffix(1);
    return s;
}

template <class T> Result<T> parseUnsigned(std::string_view text) {
    T value = 0;
    const char* end = text.data() + text.size();
    const auto [ptr, ec] = std::from_chars(text.data(), end, value);
    if (ec == std::errc::result_out_of_range)
        return makeError(quoted(text) + " is out of range for a " +
                         std::to_string(std::numeric_limits<T>::digits) + "-bit unsigned integer");
    if (ec != std::errc() || ptr != end || text.empty())
        return makeError(quoted(text) + " is not an unsigned integer");
    return value;
}

Result<double> parseDouble(std::string_view text) {
    double value = 0;
    const char* end = text.data() + text.size();
    const auto [ptr, ec] = std::from_chars(text.data(), end, value);
    if (ec == std::errc::result_out_of_range)
        return makeError(quoted(text) + " is out of the range of a double");
    if (ec != std::errc() || ptr != end || text.empty())
        return makeError(quoted(text) + " is not a number");
    if (!std::isfinite(value))
        return makeError(quoted(text) + " is not a finite number");
    return value;
}

/// Comma-separated list; an empty text is an empty list, items may have spaces around them.
template <class T, class Parse>
Result<std::vector<T>> parseList(std::string_view text, Parse parse) {
    std::vector<T> values;
    if (trimmed(text).empty())
        return values;
    for (;;) {
        const size_t comma = text.find(',');
        auto item = parse(trimmed(text.substr(0, comma)));
        if (!item)
            return makeError("item " + std::to_string(values.size() + 1) + ": " +
                             item.error().message);
        values.push_back(*item);
        if (comma == std::string_view::npos)
            return values;
        text.remove_prefix(comma + 1);
    }
}

template <class E, size_t N>
Result<E> parseEnum(std::string_view text, const std::array<E, N>& values) {
    std::string names;
    for (E v : values) {
        if (text == toString(v))
            return v;
        names += names.empty() ? "" : "|";
        names += toString(v);
    }
    return makeError(quoted(text) + " is not one of " + names);
}

// --- printing ---

std::string formatDouble(double v) {
    std::array<char, 64> buffer{};
    const auto [ptr, ec] = std::to_chars(buffer.data(), buffer.data() + buffer.size(), v);
    return ec == std::errc() ? std::string(buffer.data(), ptr) : std::string("nan");
}

template <class T> std::string formatList(const std::vector<T>& values) {
    std::string text;
    for (size_t i = 0; i < values.size(); ++i) {
        if (i > 0)
            text += ',';
        if constexpr (std::is_floating_point_v<T>)
            text += formatDouble(values[i]);
        else
            text += std::to_string(values[i]);
    }
    return text;
}

// --- the field table ---

using Setter = std::function<Result<void>(TamSpec&, std::string_view)>;
using Getter = std::function<std::string(const TamSpec&)>;

struct Field {
    SpecField info;
    Setter set;
    Getter get;
};

template <class T> Field unsignedField(SpecField info, T TamSpec::*member) {
    return {std::move(info),
            [member](TamSpec& s, std::string_view v) -> Result<void> {
                auto parsed = parseUnsigned<T>(v);
                if (!parsed)
                    return parsed.error();
                s.*member = *parsed;
                return {};
            },
            [member](const TamSpec& s) { return std::to_string(s.*member); }};
}

Field doubleField(SpecField info, double TamSpec::*member) {
    return {std::move(info),
            [member](TamSpec& s, std::string_view v) -> Result<void> {
                auto parsed = parseDouble(v);
                if (!parsed)
                    return parsed.error();
                s.*member = *parsed;
                return {};
            },
            [member](const TamSpec& s) { return formatDouble(s.*member); }};
}

template <class T, class Parse>
Field listField(SpecField info, std::vector<T> TamSpec::*member, Parse parse) {
    return {std::move(info),
            [member, parse](TamSpec& s, std::string_view v) -> Result<void> {
                auto parsed = parseList<T>(v, parse);
                if (!parsed)
                    return parsed.error();
                s.*member = std::move(*parsed);
                return {};
            },
            [member](const TamSpec& s) { return formatList(s.*member); }};
}

template <class E, size_t N>
Field enumField(SpecField info, E TamSpec::*member, std::array<E, N> values) {
    return {std::move(info),
            [member, values](TamSpec& s, std::string_view v) -> Result<void> {
                auto parsed = parseEnum(v, values);
                if (!parsed)
                    return parsed.error();
                s.*member = *parsed;
                return {};
            },
            [member](const TamSpec& s) { return std::string(toString(s.*member)); }};
}

Field stringField(SpecField info, std::string TamSpec::*member) {
    return {std::move(info),
            [member](TamSpec& s, std::string_view v) -> Result<void> {
                if (v.find_first_of("\r\n") != std::string_view::npos)
                    return makeError("a path must not contain line breaks");
                s.*member = std::string(v);
                return {};
            },
            [member](const TamSpec& s) { return s.*member; }};
}

std::vector<Field> makeFields() {
    const auto u32 = [](std::string_view v) { return parseUnsigned<uint32_t>(v); };
    std::vector<Field> f;
    f.push_back(unsignedField<uint32_t>(
        {"tone-count", "N", "tone columns, lightest to darkest (1..64)"}, &TamSpec::toneCount));
    f.push_back(enumField({"tone-curve", "linear|gamma|explicit",
                           "how the tone targets are derived: evenly spaced in darkness, in "
                           "display light, or tone-targets as given"},
                          &TamSpec::toneCurve,
                          std::array{ToneCurve::Linear, ToneCurve::Gamma, ToneCurve::Explicit}));
    f.push_back(doubleField({"gamma", "F", "display gamma of the gamma tone curve (0.1..10)"},
                            &TamSpec::gamma));
    f.push_back(listField<double>({"tone-targets", "F,F,...",
                                   "explicit darkness targets, strictly increasing in (0,1), "
                                   "one per tone; only with tone-curve=explicit"},
                                  &TamSpec::toneTargets, parseDouble));
    f.push_back(unsignedField<uint32_t>(
        {"finest-size", "N", "size in pixels of the finest TAM level (power of two, 16..1024)"},
        &TamSpec::finestSize));
    f.push_back(unsignedField<uint32_t>(
        {"level-count", "N",
         "TAM levels finest, finest/2, ...; the coarsest must be at least 8 px, smaller mips are "
         "box-filtered"},
        &TamSpec::levelCount));
    f.push_back(doubleField(
        {"stroke-width", "F", "stroke width in pixels, the same at every level (0.5..16)"},
        &TamSpec::strokeWidth));
    f.push_back(
        doubleField({"length-min", "F", "shortest stroke as a fraction of the image width (0..1]"},
                    &TamSpec::lengthMin));
    f.push_back(doubleField(
        {"length-max", "F", "longest stroke as a fraction of the image width (length-min..1]"},
        &TamSpec::lengthMax));
    f.push_back(doubleField({"jitter", "F", "orientation jitter, +-degrees (0..45)"},
                            &TamSpec::jitterDegrees));
    f.push_back(stringField(
        {"stroke-image", "PATH", "grayscale stroke image, dark = ink; empty = the built-in pen"},
        &TamSpec::strokeImage));
    f.push_back(enumField(
        {"style", "parallel|cross90|cross45|cross25|custom|stipple",
         "stroke direction layers: one, a second at +90/+45/+25 degrees, layer-angles, or dots"},
        &TamSpec::style,
        std::array{HatchStyle::Parallel, HatchStyle::Cross90, HatchStyle::Cross45,
                   HatchStyle::Cross25, HatchStyle::Custom, HatchStyle::Stipple}));
    f.push_back(doubleField(
        {"base-angle", "F", "direction of the first layer in degrees, 0 = +x, counter-clockwise"},
        &TamSpec::baseAngle));
    f.push_back(listField<double>(
        {"layer-angles", "F,F,...", "layer directions in degrees (1..8); only with style=custom"},
        &TamSpec::layerAngles, parseDouble));
    f.push_back(listField<uint32_t>({"column-layers", "N,N,...",
                                     "per tone, a bit mask of the layers strokes may come from; "
                                     "empty = the thesis schedule"},
                                    &TamSpec::columnLayers, u32));
    f.push_back(unsignedField<uint32_t>(
        {"candidates", "N", "candidate strokes per step for the lightest tone (1..4096)"},
        &TamSpec::candidates));
    f.push_back(unsignedField<uint32_t>(
        {"candidates-dark", "N",
         "candidate strokes per step for the darkest tone, linear in between (1..4096)"},
        &TamSpec::candidatesDark));
    f.push_back(doubleField(
        {"tone-tolerance", "F", "accepted |measured - target| for cells of 64 px and more"},
        &TamSpec::toneTolerance));
    f.push_back(doubleField(
        {"coarse-tone-tolerance", "F", "accepted |measured - target| for cells smaller than 64 px"},
        &TamSpec::coarseToneTolerance));
    f.push_back(enumField({"tone-measure", "darkness|nonwhite",
                           "tone of an image: mean ink darkness, or the fraction of non-white "
                           "pixels (thesis)"},
                          &TamSpec::toneMeasure,
                          std::array{ToneMeasure::Darkness, ToneMeasure::NonWhiteFraction}));
    f.push_back(unsignedField<uint64_t>(
        {"seed", "N", "random seed; the same spec and seed bake the same bytes"}, &TamSpec::seed));

    // Every help line ends with the default value.
    const TamSpec defaults;
    for (Field& field : f) {
        const std::string value = field.get(defaults);
        field.info.help += " (default: " + (value.empty() ? std::string("empty") : value) + ")";
    }
    return f;
}

const std::vector<Field>& fields() {
    static const std::vector<Field> table = makeFields();
    return table;
}

const Field* findField(std::string_view key) {
    for (const Field& field : fields())
        if (field.info.key == key)
            return &field;
    return nullptr;
}

} // namespace

const std::vector<SpecField>& specFields() {
    static const std::vector<SpecField> infos = [] {
        std::vector<SpecField> list;
        for (const Field& field : fields())
            list.push_back(field.info);
        return list;
    }();
    return infos;
}

Result<void> setSpecField(TamSpec& spec, std::string_view key, std::string_view value) {
    const Field* field = findField(key);
    if (!field)
        return makeError("unknown spec key " + quoted(key));
    TamSpec changed = spec;
    Result<void> result = field->set(changed, value);
    if (!result)
        return makeError(std::string(key) + ": " + result.error().message);
    spec = std::move(changed);
    return {};
}

std::string getSpecField(const TamSpec& spec, std::string_view key) {
    const Field* field = findField(key);
    return field ? field->get(spec) : std::string();
}

std::string specToText(const TamSpec& spec) {
    std::string text;
    for (const Field& field : fields())
        text += field.info.key + "=" + field.get(spec) + "\n";
    return text;
}

Result<TamSpec> specFromText(std::string_view text) {
    TamSpec spec;
    std::vector<std::string_view> seen;
    size_t lineNumber = 0;
    while (!text.empty()) {
        const size_t newline = text.find('\n');
        const std::string_view line = trimmed(text.substr(0, newline));
        text.remove_prefix(newline == std::string_view::npos ? text.size() : newline + 1);
        ++lineNumber;
        if (line.empty() || line.front() == '#')
            continue;
        const std::string where = "line " + std::to_string(lineNumber) + ": ";
        const size_t equals = line.find('=');
        if (equals == std::string_view::npos)
            return makeError(where + "expected key=value, got " + quoted(line));
        const std::string_view key = trimmed(line.substr(0, equals));
        for (std::string_view previous : seen)
            if (previous == key)
                return makeError(where + "duplicate key " + quoted(key));
        seen.push_back(key);
        Result<void> set = setSpecField(spec, key, trimmed(line.substr(equals + 1)));
        if (!set)
            return makeError(where + set.error().message);
    }
    return spec;
}

} // namespace hatch::bake
