// writeOutputs: the bake's files as one FileSet, all replaced together or none.
#include "output_files.hpp"

#include "hatch/bake/contact_sheet.hpp"
#include "hatch/bake/file_set.hpp"
#include "hatch/bake/ktx2.hpp"
#include "hatch/bake/report.hpp"

#include <filesystem>

namespace hatch::cli {

std::variant<std::vector<std::string>, CliFailure>
writeOutputs(const bake::Tam& tam, const CliOptions& options, const OutputPaths& paths) {
    bake::FileSet files;
    const auto add = [&](const std::string& path, auto bytes) -> std::optional<CliFailure> {
        if (auto added = files.add(path, std::move(bytes)); !added)
            return runtimeError(added.error().message);
        return std::nullopt;
    };

    if (auto failure = add(paths.ktx2, bake::encodeKtx2(tam)))
        return *failure;
    bake::ContactSheetOptions sheetOptions;
    sheetOptions.tile = options.sheetTile;
    const bake::Image8 sheet = bake::makeContactSheet(tam, sheetOptions);
    if (sheet.width == 0)
        return runtimeError("the baked TAM does not match its spec; no contact sheet");
    auto sheetPng = bake::encodePng(sheet, paths.sheet);
    if (!sheetPng)
        return runtimeError(sheetPng.error().message);
    if (auto failure = add(paths.sheet, std::move(*sheetPng)))
        return *failure;
    if (auto failure = add(paths.reportText, std::string_view(bake::reportTable(tam))))
        return *failure;
    if (auto failure = add(paths.reportJson, std::string_view(bake::reportJson(tam))))
        return *failure;
    if (options.cells) {
        auto cells = bake::encodeCellPngs(tam);
        if (!cells)
            return runtimeError(cells.error().message);
        for (bake::NamedBytes& cell : *cells)
            if (auto failure = add((std::filesystem::path(paths.cellsDir) / cell.name).string(),
                                   std::move(cell.bytes)))
                return *failure;
    }
    if (auto committed = files.commit(); !committed)
        return runtimeError(committed.error().message);

    std::vector<std::string> written = {paths.ktx2, paths.sheet, paths.reportText,
                                        paths.reportJson};
    if (options.cells)
        written.push_back(paths.cellsDir + "/");
    return written;
}

} // namespace hatch::cli
