// The files hatch-bake writes: their paths, the up-front check of the output directory, and
// the writing itself (each file atomically, only after a successful bake).
#pragma once

#include "cli_failure.hpp"
#include "cli_options.hpp"

#include "hatch/bake/tam.hpp"

#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace hatch::cli {

struct OutputPaths {
    std::string directory;
    std::string ktx2;       ///< DIR/NAME.ktx2
    std::string sheet;      ///< DIR/NAME_sheet.png
    std::string reportText; ///< DIR/NAME_report.txt
    std::string reportJson; ///< DIR/NAME_report.json
    std::string cellsDir;   ///< DIR/NAME_cells (only with --cells)
};

OutputPaths outputPaths(const CliOptions& options);

/// Creates the output directory if missing and proves it writable by creating and removing
/// a probe file. Fails (bad input) when the directory cannot be created or written, or when
/// an output path is taken by something that cannot be replaced.
std::optional<CliFailure> prepareOutputDirectory(const OutputPaths& paths, bool cells);

/// Writes the KTX2, the contact sheet, both reports and (with --cells) the cell PNGs.
/// Returns what was written, in order, for the "wrote ..." lines.
std::variant<std::vector<std::string>, CliFailure>
writeOutputs(const bake::Tam& tam, const CliOptions& options, const OutputPaths& paths);

} // namespace hatch::cli
