// Flag values as text: numbers, counts, comma-separated lists, colours and named choices.
// Every parser takes the whole text (no trailing characters) and rejects inf and NaN; its
// error message says what was expected, e.g. "expected a number > 0".
#pragma once

#include "hatch/result.hpp"

#include <array>
#include <cstdint>
#include <limits>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace hatch::render_cli {

inline constexpr float kUnbounded = std::numeric_limits<float>::infinity();

/// A closed interval, or one open at the bottom (e.g. "> 0").
struct NumberRange {
    float min = -kUnbounded;
    float max = kUnbounded;
    bool minOpen = false;

    bool contains(float value) const;
    /// "a number", "a number > 0", "a number in [0, 1]", ...
    std::string describe() const;
};

/// Positions and translations: far beyond any scene's size, and small enough that the
/// renderer's float arithmetic (squares, products with matrices) cannot overflow.
inline constexpr float kMaxCoordinate = 1e6f;
inline constexpr NumberRange kCoordinateRange{-kMaxCoordinate, kMaxCoordinate};

/// A finite number in `range`.
Result<float> parseNumber(std::string_view text, const NumberRange& range = {});

/// An unsigned integer in min..max.
Result<uint32_t> parseCount(std::string_view text, uint32_t min, uint32_t max);

/// Exactly `count` comma-separated numbers, each in `range`.
Result<std::vector<float>> parseNumbers(std::string_view text, size_t count,
                                        const NumberRange& range = {});

/// "R,G,B", each in [0, 1].
Result<std::array<float, 3>> parseColor(std::string_view text);

/// `text` split at every `separator` (empty parts kept).
std::vector<std::string_view> splitAt(std::string_view text, char separator);

template <class T> using Choices = std::vector<std::pair<std::string_view, T>>;

/// One of the named values; the error lists the names as "a|b|c".
template <class T> Result<T> parseChoice(std::string_view text, const Choices<T>& choices) {
    std::string names;
    for (const auto& [name, value] : choices) {
        if (name == text)
            return value;
        // Appended piecewise: GCC 12 warns falsely (-Wrestrict, PR 105651) on "|" + string.
        if (!names.empty())
            names.push_back('|');
        names.append(name);
    }
    return makeError(std::string("expected one of ").append(names));
}

} // namespace hatch::render_cli
