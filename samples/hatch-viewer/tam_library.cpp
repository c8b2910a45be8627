#include "tam_library.hpp"

#include "hatch/bake/contact_sheet.hpp"
#include "hatch/bake/ktx2.hpp"
#include "hatch/bake/tam_file.hpp"

#include <filesystem>

namespace hatch::viewer {

namespace {

/// The TAM's texels must match its spec, or the writers would describe another TAM.
Result<void> checkExportable(const SceneTam& tam) {
    if (tam.tam.texels.empty())
        return Error{ErrorCode::InvalidArgument, "TAM '" + tam.name + "' has no texels on the CPU"};
    return {};
}

} // namespace

Result<size_t> loadTamFile(ViewerScene& scene, const std::string& path) {
    if (path.empty())
        return Error{ErrorCode::InvalidArgument, "no TAM file given"};
    auto tam = bake::loadTamKtx2(path);
    if (!tam)
        return tam.error();
    auto id = scene.renderer.createTam(bake::toTamTexture(*tam));
    if (!id)
        return id.error();
    SceneTam entry;
    entry.name = std::filesystem::path(path).filename().string();
    entry.id = *id;
    entry.source = path;
    entry.tam = std::move(*tam);
    scene.tams.push_back(std::move(entry));
    return scene.tams.size() - 1;
}

Result<void> exportTamKtx2(const SceneTam& tam, const std::string& path) {
    if (auto ok = checkExportable(tam); !ok)
        return ok;
    return bake::writeKtx2(tam.tam, path);
}

Result<void> exportTamSheet(const SceneTam& tam, const std::string& path) {
    if (auto ok = checkExportable(tam); !ok)
        return ok;
    const bake::Image8 sheet = bake::makeContactSheet(tam.tam);
    if (sheet.width == 0)
        return Error{ErrorCode::InvalidArgument,
                     "TAM '" + tam.name + "': its texels do not match its spec"};
    return bake::writePng(sheet, path);
}

} // namespace hatch::viewer
