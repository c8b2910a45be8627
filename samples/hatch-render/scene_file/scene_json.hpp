// --scene FILE.json: a scene file's objects, camera, lights, shading, TAM, image size,
// animation and output (the format: docs/scenes.md).
#pragma once

#include "render_options.hpp"

#include "hatch/result.hpp"

#include <string>
#include <string_view>

namespace hatch::render_cli {

/// Reads the scene file at `path` and applies it to `options` at the place of --scene among
/// the flags: it overrides what earlier flags set and later flags override it. Paths in the
/// file are relative to the file's folder. Unknown keys, wrong types and out-of-range values
/// are errors naming the value's place in the file, e.g. "objects[1].transform.scale:
/// expected a number > 0"; on error `options` may be partly changed (the run stops).
/// The file must be a regular file (a FIFO or a device is refused without reading) of at most
/// 16 MiB.
Result<void> applySceneFile(const std::string& path, RenderOptions& options);

/// The same for the file's text, read already; `path` places the file (its folder resolves
/// relative paths) and names it in messages.
Result<void> applySceneText(std::string_view text, const std::string& path, RenderOptions& options);

} // namespace hatch::render_cli
