// writeOutputs: the bake's files, each written atomically.
#include "output_files.hpp"

#include "hatch/bake/atomic_file.hpp"
#include "hatch/bake/contact_sheet.hpp"
#include "hatch/bake/ktx2.hpp"
#include "hatch/bake/report.hpp"

#include <filesystem>
#include <system_error>

namespace hatch::cli {

std::variant<std::vector<std::string>, CliFailure>
writeOutputs(const bake::Tam& tam, const CliOptions& options, const OutputPaths& paths) {
    std::vector<std::string> written;
    const auto record = [&](const Result<void>& result,
                            const std::string& path) -> std::optional<CliFailure> {
        if (!result)
            return runtimeError(result.error().message);
        written.push_back(path);
        return std::nullopt;
    };

    if (auto failure = record(bake::writeKtx2(tam, paths.ktx2), paths.ktx2))
        return *failure;

    bake::ContactSheetOptions sheetOptions;
    sheetOptions.tile = options.sheetTile;
    const bake::Image8 sheet = bake::makeContactSheet(tam, sheetOptions);
    if (sheet.width == 0)
        return runtimeError("the baked TAM does not match its spec; no contact sheet");
    if (auto failure = record(bake::writePng(sheet, paths.sheet), paths.sheet))
        return *failure;

    if (auto failure = record(bake::writeFileAtomically(paths.reportText, bake::reportTable(tam)),
                              paths.reportText))
        return *failure;
    if (auto failure = record(bake::writeFileAtomically(paths.reportJson, bake::reportJson(tam)),
                              paths.reportJson))
        return *failure;

    if (options.cells) {
        std::error_code ec;
        std::filesystem::create_directories(paths.cellsDir, ec);
        if (ec)
            return runtimeError("cannot create '" + paths.cellsDir + "': " + ec.message());
        if (auto failure = record(bake::writeCellPngs(tam, paths.cellsDir), paths.cellsDir + "/"))
            return *failure;
    }
    return written;
}

} // namespace hatch::cli
