// The per-cell bake report (docs/baking.md) as a fixed-width text table and as JSON.
#pragma once

#include "hatch/bake/tam.hpp"

#include <string>
#include <string_view>

namespace hatch::bake {

/// A header, one row per CellReport (in report order: tone-major) with tone, level, size,
/// target, measured, |error|, strokes, added and "yes"/"NO" for within tolerance, then a
/// summary line: max |error| for cells >= 64 px and < 64 px, total strokes added, bake
/// seconds, device. Every line ends with '\n'.
std::string reportTable(const Tam& tam);

/// The spec, device, bake time and every cell as one JSON object (UTF-8, valid JSON:
/// strings escaped, non-finite numbers written as null). Ends with '\n'.
std::string reportJson(const Tam& tam);

/// `text` as a quoted JSON string literal (invalid UTF-8 bytes become U+FFFD).
std::string jsonString(std::string_view text);

} // namespace hatch::bake
