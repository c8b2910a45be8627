// The files hatch-render writes: their paths, checked before any device work, and the writing
// itself after every frame has rendered (all or nothing).
#pragma once

#include "render_failure.hpp"
#include "render_options.hpp"

#include "hatch/bake/contact_sheet.hpp"

#include <string>
#include <variant>
#include <vector>

namespace hatch::render_cli {

struct OutputPlan {
    std::string directory;         ///< where the files go ("." for a bare file name)
    std::vector<std::string> pngs; ///< one per frame: FILE.png, or FILE_0000.png ... (--frames)
    std::string gif;               ///< FILE.gif for more than one frame, else empty
};

/// The output paths of `options`. Fails (bad input) when --out is not a .png path, when its
/// directory cannot be created or written or is on a kernel file system, when a name is
/// longer than NAME_MAX or a path than PATH_MAX, or when a directory sits at an output path.
/// Creates nothing.
std::variant<OutputPlan, RenderFailure> planOutputs(const RenderOptions& options);

/// Writes every PNG and the GIF as one FileSet (hatch/bake/file_set.hpp): the directory is
/// created now if missing, and on a failure every earlier file is left byte-identical and
/// nothing new is left behind. Returns the paths written.
std::variant<std::vector<std::string>, RenderFailure>
writeOutputs(const OutputPlan& plan, const std::vector<bake::Image8>& frames,
             uint32_t framesPerSecond);

} // namespace hatch::render_cli
