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
/// directory cannot be created or written, or when a directory sits at an output path.
/// Creates nothing.
std::variant<OutputPlan, RenderFailure> planOutputs(const RenderOptions& options);

/// Creates the directory if missing and writes every PNG and the GIF, each atomically. On a
/// failure removes what it wrote (and the directories it created). Returns the paths written.
std::variant<std::vector<std::string>, RenderFailure>
writeOutputs(const OutputPlan& plan, const std::vector<bake::Image8>& frames,
             uint32_t framesPerSecond);

} // namespace hatch::render_cli
