// The flags of hatch-bake that are not TamSpec fields (those come from specFields()).
#pragma once

#include <string>
#include <vector>

namespace hatch::cli {

struct CliFlag {
    std::string name;      ///< without the leading "--"
    std::string valueHint; ///< empty for a switch
    std::string help;      ///< one line
};

/// Output, device and display flags, in the order --help lists them.
const std::vector<CliFlag>& cliFlags();

} // namespace hatch::cli
