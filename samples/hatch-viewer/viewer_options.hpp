// The parsed command line of hatch-viewer: the scene (hatch-render's scene, mesh, model, TAM,
// camera, light and shading flags, parsed by hatch-render's own parser, so a scene file means
// the same in both programs) and the viewer's own flags for non-interactive runs.
#pragma once

#include "render_options.hpp"
#include "viewer_script.hpp"

#include "hatch/samples/failure.hpp"

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace hatch::viewer {

enum class ViewerCommand { View, Help, Version };

struct ScheduledAction {
    uint64_t frame = 0;
    std::string text;
};

struct ViewerOptions {
    ViewerCommand command = ViewerCommand::View;
    render_cli::RenderOptions scene;
    /// 0: interactive, until the window closes; N: render N frames and exit.
    uint32_t frames = 0;
    std::string screenshot;       ///< with frames: the PNG of the last frame
    bool hideUi = false;          ///< start with the control panel and overlay hidden
    std::optional<Script> script; ///< --script FILE: timed actions, parsed before any window
    /// --action [@FRAME ]TEXT: viewer actions (viewer_actions.hpp) run before frame FRAME
    /// (default 0), in the order given.
    std::vector<ScheduledAction> actions;
    bool stats = false;     ///< --stats: frame, UI and re-bake statistics at exit
    std::string statsTrace; ///< --stats-trace FILE: the per-frame times and slices as CSV
    /// --rebake-swap: how a live re-bake's TAM goes into the renderer (live_rebake.hpp).
    std::string rebakeSwap = "auto";
    /// --msaa N (1, 2, 4, 8): the samples a pixel of the viewer's pass, in scene.samples too.
    std::optional<uint32_t> msaa;
};

std::variant<ViewerOptions, samples::Failure>
parseViewerArgs(std::span<const std::string_view> args);

/// The --help text.
std::string viewerUsage();

} // namespace hatch::viewer
