// The files hatch-bake writes: their paths, the up-front check of the output directory, and
// the writing itself (all of them together or none, only after a successful bake).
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

/// Checks, creating nothing, that the output directory exists or can be created in a writable
/// directory of an ordinary file system, that every name fits NAME_MAX and PATH_MAX and that
/// no output path is taken by a directory. Fails with bad input.
std::optional<CliFailure> checkOutputPaths(const OutputPaths& paths, bool cells);

/// Writes the KTX2, the contact sheet, both reports and (with --cells) the cell PNGs as one
/// FileSet: the missing folders are created now, and on a failure every earlier file is left
/// as it was. Returns what was written, in order, for the "wrote ..." lines.
std::variant<std::vector<std::string>, CliFailure>
writeOutputs(const bake::Tam& tam, const CliOptions& options, const OutputPaths& paths);

} // namespace hatch::cli
