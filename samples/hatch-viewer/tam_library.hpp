// The viewer's TAMs at run time: loading another KTX2 TAM while the viewer runs (the thesis keeps
// four at once; objects choose theirs through Material::tam), and exporting one as KTX2 or as a
// contact-sheet PNG with the bake library's atomic writers.
#pragma once

#include "viewer_scene.hpp"

#include "hatch/result.hpp"

#include <string>

namespace hatch::viewer {

/// Reads a TAM file (bake::loadTamKtx2) and creates it in the scene's renderer, appended to
/// scene.tams under the file's name. Returns its index in scene.tams. On any error (unreadable
/// or invalid file, the renderer refusing it) the scene is unchanged.
Result<size_t> loadTamFile(ViewerScene& scene, const std::string& path);

/// Writes the TAM (texels and spec) as KTX2, atomically: on error nothing is left at `path`.
Result<void> exportTamKtx2(const SceneTam& tam, const std::string& path);

/// Writes the TAM's contact sheet (tones across, levels down) as a PNG, atomically.
Result<void> exportTamSheet(const SceneTam& tam, const std::string& path);

} // namespace hatch::viewer
