// The flags of hatch-render other than the TAM spec fields (those come from specFields()):
// each with its value hint, its help line and how it applies its value to RenderOptions.
#pragma once

#include "render_options.hpp"

#include "hatch/result.hpp"

#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace hatch::render_cli {

/// Checks `value` and stores it; the error says what was expected (the caller names the flag).
using ApplyFlag = std::function<Result<void>(std::string_view value, RenderOptions& options)>;

struct RenderFlag {
    std::string name;      ///< without the leading "--"
    std::string valueHint; ///< empty for a switch
    std::string help;      ///< one line
    ApplyFlag apply;       ///< a switch gets an empty value
};

struct FlagSection {
    std::string title;
    std::vector<RenderFlag> flags;
};

/// Every flag in --help order, by section.
const std::vector<FlagSection>& flagSections();

/// The flag called `name`, or nullptr.
const RenderFlag* findFlag(std::string_view name);

/// The shading flags that are switches, with the material field each sets (a scene file can
/// also turn them off): to true, or to false when `inverted` ("phong" clears `hatching`).
struct ShadingSwitch {
    std::string name;
    bool Material::*field;
    bool inverted = false;
};
const std::vector<ShadingSwitch>& shadingSwitches();

// The sections, one file each.
std::vector<RenderFlag> outputFlags();
std::vector<RenderFlag> cameraFlags();
std::vector<RenderFlag> lightFlags();
std::vector<RenderFlag> shadingFlags();
std::vector<RenderFlag> importFlags();

} // namespace hatch::render_cli
