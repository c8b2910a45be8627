// outputPaths and checkOutputPaths: every output location is checked before baking, and
// nothing is created.
#include "output_files.hpp"

#include "hatch/samples/output_check.hpp"

#include <filesystem>

namespace fs = std::filesystem;

namespace hatch::cli {

OutputPaths outputPaths(const CliOptions& options) {
    const fs::path dir(options.outDir);
    const auto in = [&](const std::string& suffix) {
        return (dir / (options.name + suffix)).string();
    };
    return {options.outDir,    in(".ktx2"),        in("_sheet.png"),
            in("_report.txt"), in("_report.json"), in("_cells")};
}

std::optional<CliFailure> checkOutputPaths(const OutputPaths& paths, bool cells) {
    if (auto failure = samples::checkOutputFolder(paths.directory))
        return failure;
    for (const std::string* file :
         {&paths.ktx2, &paths.sheet, &paths.reportText, &paths.reportJson})
        if (auto failure = samples::checkOutputFile(*file))
            return failure;
    if (!cells)
        return std::nullopt;
    std::error_code ec;
    if (fs::exists(paths.cellsDir, ec) && !fs::is_directory(paths.cellsDir, ec))
        return badInput("cell directory " + quoted(paths.cellsDir) + " is not a directory");
    // The longest cell name: "tone63_level9_1024.png".
    return samples::checkOutputFile((fs::path(paths.cellsDir) / "tone00_level0_0000.png").string());
}

} // namespace hatch::cli
