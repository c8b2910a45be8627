// importScene: file checks, then assimp with a fixed set of post-processing steps.
#include "scene_import.hpp"

#include "checked_io.hpp"
#include "import_probe.hpp"
#include "mapped_file.hpp"
#include "model_prescan.hpp"

#include <assimp/config.h>
#include <assimp/postprocess.h>

#include "hatch/assets/confine.hpp"

#include <algorithm>
#include <cctype>
#include <span>
#include <string_view>
#include <system_error>

namespace fs = std::filesystem;

namespace hatch::assets {

namespace {

// Every format assimp imports comes out with v = 0 at the bottom of the image (the OpenGL
// convention): the glTF importer already turns glTF's top-left origin into that. Flipping
// once more gives the top-left origin Vulkan samples with, for every format alike.
// aiProcess_PopulateArmatureData binds each bone to its node (aiBone::mNode), never to a node
// that holds meshes: a mesh and a bone of the same name (Blender exports) stay apart.
constexpr unsigned kPostProcess = aiProcess_Triangulate | aiProcess_JoinIdenticalVertices |
                                  aiProcess_FlipUVs | aiProcess_ValidateDataStructure |
                                  aiProcess_PopulateArmatureData;

std::string oneLine(std::string text) {
    for (char& c : text)
        if (c == '\n' || c == '\r')
            c = ' ';
    while (!text.empty() && text.back() == ' ')
        text.pop_back();
    return text;
}

/// The importer's properties and file access, the same for the check and the import. No
/// logger is attached: assimp's default logger is the silent NullLogger.
void configure(Assimp::Importer& importer, const LoadLimits& limits, const ImportOptions& options) {
    importer.SetPropertyBool(AI_CONFIG_IMPORT_NO_SKELETON_MESHES, true);
    // The caller's up axis replaces the file's: assimp must not turn the root first.
    importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, options.up.has_value());
    importer.SetIOHandler(new CheckedIOSystem(limits.baseDir)); // the importer owns it
}

/// The <up_axis> of a Collada file (it sits in <asset>, near the start): X_UP, Y_UP or Z_UP.
std::optional<UpAxis> colladaUpAxis(std::span<const uint8_t> bytes) {
    constexpr size_t kSearched = 1 << 16;
    const std::string_view text(reinterpret_cast<const char*>(bytes.data()),
                                std::min(bytes.size(), kSearched));
    const size_t tag = text.find("<up_axis>");
    if (tag == std::string_view::npos)
        return std::nullopt;
    size_t at = tag + 9;
    while (at < text.size() && std::isspace(static_cast<unsigned char>(text[at])))
        ++at;
    if (at + 4 > text.size() || text.substr(at + 1, 3) != "_UP")
        return std::nullopt;
    const char axis = text[at];
    if (axis < 'X' || axis > 'Z')
        return std::nullopt;
    return UpAxis{uint32_t(axis - 'X'), false};
}

} // namespace

Error modelError(const fs::path& path, const std::string& what) {
    return makeError(path.string().append(": ").append(what));
}

Result<ImportedScene> importScene(const fs::path& path, const LoadLimits& limits,
                                  const ImportOptions& options) {
    std::error_code ec;
    const fs::file_status status = fs::status(path, ec);
    if (!fs::exists(status))
        return modelError(path, "no such file");
    if (!fs::is_regular_file(status))
        return modelError(path, "not a regular file");
    const uintmax_t bytes = fs::file_size(path, ec);
    if (ec)
        return modelError(path, "cannot read: " + ec.message());
    if (bytes == 0)
        return modelError(path, "the file is empty");
    if (bytes > limits.maxFileBytes)
        return modelError(path, std::to_string(bytes) + " bytes is larger than the limit of " +
                                    std::to_string(limits.maxFileBytes));

    if (!limits.baseDir.empty() && !pathIsUnder(limits.baseDir, path))
        return modelError(path, "outside the base folder " + limits.baseDir.string());

    // Limits that assimp itself does not keep (depth, claimed counts), checked first.
    std::optional<UpAxis> colladaUp;
    {
        auto mapped = MappedFile::open(path.string());
        if (!mapped)
            return modelError(path, mapped.error().message);
        const PrescanFormat format = prescanFormat(path, mapped->bytes());
        if (format == PrescanFormat::Unknown && !limits.baseDir.empty())
            return modelError(path, "with a base folder only glTF, Collada, .x, OBJ, PLY and STL "
                                    "files are read");
        if (auto scanned = prescanModel(format, mapped->bytes()); !scanned)
            return modelError(path, "cannot read the model: " + scanned.error().message);
        if (format == PrescanFormat::Collada)
            colladaUp = colladaUpAxis(mapped->bytes());
    }

    // assimp's parsers have bugs no pre-scan knows: the import runs in a child process first.
    if (auto probed = probeImport([&] {
            Assimp::Importer importer;
            configure(importer, limits, options);
            return importer.ReadFile(path.string(), kPostProcess) != nullptr;
        });
        !probed)
        return modelError(path, "cannot read the model: " + probed.error().message);

    ImportedScene imported{std::make_unique<Assimp::Importer>(), nullptr, colladaUp};
    configure(*imported.importer, limits, options);
    try {
        imported.scene = imported.importer->ReadFile(path.string(), kPostProcess);
    } catch (const std::exception& e) {
        return modelError(path, std::string("cannot read the model: ").append(e.what()));
    } catch (...) {
        return modelError(path, "cannot read the model");
    }
    if (!imported.scene) {
        const std::string reason = oneLine(imported.importer->GetErrorString());
        return modelError(path, std::string("cannot read the model: ")
                                    .append(reason.empty() ? "unknown error" : reason));
    }
    return imported;
}

} // namespace hatch::assets
