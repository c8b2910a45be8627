// Typed reads of scene-file values, each error naming the value's place in the file
// ("objects[1].transform.scale: expected a number > 0").
#pragma once

#include "value_parse.hpp"

#include "hatch/result.hpp"

#include <nlohmann/json.hpp>

#include <array>
#include <cstdint>
#include <initializer_list>
#include <string>
#include <string_view>
#include <vector>

namespace hatch::render_cli {

using Json = nlohmann::json;

/// "parent.key", or "key" at the top.
std::string childPath(const std::string& parent, std::string_view key);
/// "parent[index]".
std::string indexPath(const std::string& parent, size_t index);

/// "PATH: MESSAGE".
Error errorAt(const std::string& path, const std::string& message);

/// An object whose keys are all in `allowed`.
Result<void> checkObject(const Json& value, const std::string& path,
                         std::initializer_list<std::string_view> allowed);
/// The same with a runtime list of keys.
Result<void> checkObject(const Json& value, const std::string& path,
                         const std::vector<std::string>& allowed);

/// An array of min..max elements; `noun` names them in the message ("lights").
Result<void> checkArray(const Json& value, const std::string& path, size_t min, size_t max,
                        std::string_view noun);

Result<float> numberAt(const Json& value, const std::string& path, const NumberRange& range = {});
Result<uint32_t> countAt(const Json& value, const std::string& path, uint32_t min, uint32_t max);
/// An array of exactly N numbers, each in `range`.
template <size_t N>
Result<std::array<float, N>> numbersAt(const Json& value, const std::string& path,
                                       const NumberRange& range = {});
Result<std::string> textAt(const Json& value, const std::string& path);
Result<bool> boolAt(const Json& value, const std::string& path);

/// What a flag's value must be in the file.
enum class JsonType {
    Number,   ///< a number
    Integer,  ///< an integer
    Numbers2, ///< an array of 2 numbers
    Numbers3, ///< an array of 3 numbers
    Numbers,  ///< an array of numbers
    Text,     ///< a string
};

/// The value as the text its flag takes ("1.5", "8", "0.2,0.4,1"), after checking its type.
Result<std::string> flagTextAt(const Json& value, const std::string& path, JsonType type);

} // namespace hatch::render_cli
