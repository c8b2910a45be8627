// The parsed command line of hatch-bake.
#pragma once

#include "cli_failure.hpp"

#include "hatch/bake/tam_spec.hpp"

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <variant>

namespace hatch::cli {

struct CliOptions {
    bake::TamSpec spec;
    std::string outDir = "out";
    std::string name = "tam";    ///< file stem of every output
    std::string device = "auto"; ///< ContextOptions::device
    bool cpu = false;            ///< bake with the CPU reference baker
    bool cells = false;          ///< also write one PNG per cell
    uint32_t sheetTile = 1;      ///< ContactSheetOptions::tile
    bool validation = false;     ///< Vulkan validation layers
    bool quiet = false;          ///< no progress display
};

/// What the command line asks for.
enum class CliCommand { Bake, Help, Version };

struct ParsedCommandLine {
    CliCommand command = CliCommand::Bake;
    CliOptions options; ///< meaningful for CliCommand::Bake
};

/// Parses the arguments after the program name. Spec values are checked one by one
/// (setSpecField); the spec as a whole is not validated here.
std::variant<ParsedCommandLine, CliFailure>
parseCommandLine(std::span<const std::string_view> args);

/// The --help text: every flag with its value hint and help line.
std::string usageText();

} // namespace hatch::cli
