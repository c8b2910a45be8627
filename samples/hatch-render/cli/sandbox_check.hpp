// checkSandbox: with --base-dir, every path the options name stays under the base folder.
#pragma once

#include "render_failure.hpp"
#include "render_options.hpp"

#include <optional>

namespace hatch::render_cli {

/// Without --base-dir nothing to check. With it: the folder exists, and the TAM file, the
/// stroke image, every model and texture file and every output path lie under it (after
/// '..' and symlinks are resolved). The files that models name are checked when they load
/// (assets::LoadLimits::baseDir).
std::optional<RenderFailure> checkSandbox(const RenderOptions& options);

} // namespace hatch::render_cli
