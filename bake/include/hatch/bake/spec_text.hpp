// TamSpec as text: one `key=value` line per field. The CLI's flags are the same keys
// (`--key value`), and the KTX2 key/value entry "hatch.spec" holds this text, so any TAM can
// be re-baked from its file.
#pragma once

#include "hatch/bake/tam_spec.hpp"
#include "hatch/result.hpp"

#include <string>
#include <string_view>
#include <vector>

namespace hatch::bake {

/// One settable field of TamSpec.
struct SpecField {
    std::string key;       ///< e.g. "tone-count"
    std::string valueHint; ///< e.g. "N", "linear|gamma|explicit", "F,F,..."
    std::string help;      ///< one line
};

/// Every field, in a stable order.
const std::vector<SpecField>& specFields();

/// Sets one field from text. Errors name the key and the bad value; the spec is unchanged
/// on error. Range checks that involve several fields are left to validate().
Result<void> setSpecField(TamSpec& spec, std::string_view key, std::string_view value);

/// The current value of one field as text (the form setSpecField accepts).
std::string getSpecField(const TamSpec& spec, std::string_view key);

/// All fields as "key=value\n" lines; doubles print with enough digits to round-trip.
std::string specToText(const TamSpec& spec);

/// Parses specToText() output (blank lines and '#' comments allowed). Unknown keys are errors.
Result<TamSpec> specFromText(std::string_view text);

} // namespace hatch::bake
