// importScene: a model file through assimp's importer, with the post-processing hatch needs
// (triangles, shared vertices, UVs flipped to v = 0 at the top row) and the checks that
// come before it (the file exists, is a regular file, is not too large).
#pragma once

#include "hatch/assets/model.hpp"

#include <assimp/Importer.hpp>
#include <assimp/scene.h>

#include <filesystem>
#include <memory>
#include <optional>

namespace hatch::assets {

/// The scene belongs to the importer: it lives as long as `importer`.
struct ImportedScene {
    std::unique_ptr<Assimp::Importer> importer;
    const aiScene* scene = nullptr;
    /// A Collada file's <up_axis>, which assimp has already applied to the root node (unless
    /// ImportOptions::up replaced it: then assimp was told to ignore it).
    std::optional<UpAxis> colladaUp;
};

Result<ImportedScene> importScene(const std::filesystem::path& path, const LoadLimits& limits,
                                  const ImportOptions& options = {});

/// "PATH: WHAT", the form of every loadModel error.
Error modelError(const std::filesystem::path& path, const std::string& what);

} // namespace hatch::assets
