// hatch-render: renders meshes and models hatched with a Tonal Art Map, headless, to PNG
// (and, for an animation, numbered PNGs and a GIF). Every input is checked, and every model
// and texture file loaded, before the device work; files are written only after every frame
// has rendered.
#include "import_report.hpp"
#include "output_plan.hpp"
#include "render_options.hpp"
#include "render_session.hpp"
#include "scene_objects.hpp"
#include "tam_source.hpp"

#include "hatch/samples/main_guard.hpp"
#include "hatch/samples/message_text.hpp"
#include "hatch/version.hpp"

#include <algorithm>
#include <climits>
#include <cstdio>
#include <numeric>
#include <string>
#include <string_view>
#include <vector>

using namespace hatch;
using namespace hatch::render_cli;

namespace {

int fail(const RenderFailure& failure) {
    return samples::reportFailure("hatch-render", failure);
}

void printSummary(const RenderedFrames& frames, const RenderOptions& options,
                  const SceneContent& scene, const std::vector<std::string>& written) {
    std::printf("device: %s\n", frames.device.c_str());
    std::printf("scene: %zu object%s, %zu mesh%s, %zu triangles, %zu texture%s, %zu light%s\n",
                options.objects.size(), options.objects.size() == 1 ? "" : "s", scene.draws.size(),
                scene.draws.size() == 1 ? "" : "es", scene.triangles, scene.textures.size(),
                scene.textures.size() == 1 ? "" : "s", options.lights.size(),
                options.lights.size() == 1 ? "" : "s");
    std::string source = samples::escapedText(options.tamPath, PATH_MAX);
    if (!frames.cachedTam.empty()) {
        source = "cached bake " + samples::escapedText(frames.cachedTam, PATH_MAX);
    } else if (frames.bakeSeconds) {
        char baked[64];
        std::snprintf(baked, sizeof baked, "baked in %.3f s", *frames.bakeSeconds);
        source = baked;
    }
    std::printf("tam: %s (%u tones, %u px, %u levels)\n", source.c_str(), frames.toneCount,
                frames.finestSize, frames.levelCount);
    const std::vector<double>& seconds = frames.frameSeconds;
    const double total = std::accumulate(seconds.begin(), seconds.end(), 0.0);
    const double fastest = *std::min_element(seconds.begin(), seconds.end());
    std::printf("frame time: %.2f ms (mean of %zu frame%s at %ux%u, fastest %.2f ms)\n",
                1000.0 * total / double(seconds.size()), seconds.size(),
                seconds.size() == 1 ? "" : "s", options.width, options.height, 1000.0 * fastest);
    for (const std::string& path : written)
        std::printf("wrote %s\n", samples::escapedText(path, PATH_MAX).c_str());
}

int renderAndWrite(const RenderOptions& options) {
    auto tam = prepareTam(options);
    if (auto* failure = std::get_if<RenderFailure>(&tam))
        return fail(*failure);
    auto plan = planOutputs(options);
    if (auto* failure = std::get_if<RenderFailure>(&plan))
        return fail(*failure);

    auto scene = buildScene(options);
    if (auto* failure = std::get_if<RenderFailure>(&scene))
        return fail(*failure);
    const SceneContent& content = std::get<SceneContent>(scene);
    if (options.importing.info) {
        std::fputs(importReport(options, content).c_str(), stdout);
        return kExitOk;
    }
    for (const std::string& warning : content.warnings)
        std::fprintf(stderr, "hatch-render: warning: %s\n",
                     samples::escapedText(warning, PATH_MAX).c_str());

    auto rendered = renderFrames(options, std::move(std::get<TamInput>(tam)), content);
    if (auto* failure = std::get_if<RenderFailure>(&rendered))
        return fail(*failure);
    const RenderedFrames& frames = std::get<RenderedFrames>(rendered);

    auto written =
        writeOutputs(std::get<OutputPlan>(plan), frames.images, options.animation.framesPerSecond);
    if (auto* failure = std::get_if<RenderFailure>(&written))
        return fail(*failure);
    printSummary(frames, options, content, std::get<std::vector<std::string>>(written));
    return kExitOk; // runMain checks that stdout was written
}

int run(const std::vector<std::string_view>& args) {
    auto parsed = parseCommandLine(args);
    if (auto* failure = std::get_if<RenderFailure>(&parsed))
        return fail(*failure);
    const ParsedCommandLine& commandLine = std::get<ParsedCommandLine>(parsed);
    switch (commandLine.command) {
    case RenderCommand::Help:
        std::fputs(usageText().c_str(), stdout);
        return kExitOk;
    case RenderCommand::Version:
        std::printf("hatch-render %s\n", versionString());
        return kExitOk;
    case RenderCommand::Render:
        break;
    }
    return renderAndWrite(commandLine.options);
}

} // namespace

int main(int argc, char** argv) {
    return samples::runMain("hatch-render", argc, argv, run);
}
