// hatch-viewer: meshes, models and scene files hatched with a Tonal Art Map in a GLFW window,
// with a Dear ImGui control panel drawn in the same render pass as the hatching.
#include "viewer_app.hpp"
#include "viewer_error.hpp"
#include "viewer_options.hpp"

#include "hatch/samples/main_guard.hpp"
#include "hatch/version.hpp"

#include <cstdio>

using namespace hatch;

namespace {

constexpr const char* kProgram = "hatch-viewer";

int run(const std::vector<std::string_view>& args) {
    auto parsed = viewer::parseViewerArgs(args);
    if (auto* failure = std::get_if<samples::Failure>(&parsed))
        return samples::reportFailure(kProgram, *failure);
    const viewer::ViewerOptions& options = std::get<viewer::ViewerOptions>(parsed);
    switch (options.command) {
    case viewer::ViewerCommand::Help:
        std::fputs(viewer::viewerUsage().c_str(), stdout);
        return samples::kExitOk;
    case viewer::ViewerCommand::Version:
        std::printf("%s %s\n", kProgram, versionString());
        return samples::kExitOk;
    case viewer::ViewerCommand::View:
        break;
    }
    try {
        return viewer::runViewer(options);
    } catch (const viewer::ViewerError& error) {
        return samples::reportFailure(kProgram, {error.exitCode(), error.what()});
    }
}

} // namespace

int main(int argc, char** argv) {
    return samples::runMain(kProgram, argc, argv, run);
}
