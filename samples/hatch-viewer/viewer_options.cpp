// parseViewerArgs: the viewer's own flags are taken out, hatch-render's that make no sense in a
// window are refused, and the rest goes to hatch-render's parser unchanged.
#include "viewer_options.hpp"

#include "render_flags.hpp"
#include "value_parse.hpp"
#include "viewer_actions.hpp"
#include "viewer_presets.hpp"

#include "hatch/bake/spec_text.hpp"
#include "hatch/samples/flag_split.hpp"
#include "hatch/samples/usage.hpp"

#include <algorithm>
#include <array>
#include <cstdlib>
#include <vector>

namespace hatch::viewer {

namespace {

using samples::badInput;
using samples::FlagValue;

constexpr uint32_t kMaxFrames = 1000000;

struct OwnFlag {
    const char* name;
    const char* hint; ///< empty: a switch
    const char* help;
};

constexpr std::array<OwnFlag, 10> kOwnFlags = {{
    {"frames", "N",
     "render N frames without waiting for input, then exit (non-interactive runs and tests)"},
    {"screenshot", "FILE.png", "with --frames: write the last frame (as presented) to FILE.png"},
    {"hide-ui", "", "start with the control panel and the frame-time overlay hidden (key: F1)"},
    {"action", "[@FRAME ]TEXT",
     "run a viewer action before frame FRAME (default 0), e.g. 'add-light spot', 'object 0 "
     "surface off', 'load-tam a.ktx2', 'rebake style=parallel' (repeatable; docs/viewer.md)"},
    {"stats", "", "print frame, UI and re-bake times at exit (median, longest, totals)"},
    {"stats-trace", "FILE.csv",
     "write each frame's times and re-bake slice (sub-steps, TAM level, GPU time) to FILE.csv "
     "at exit"},
    {"rebake-swap", "auto|device|upload",
     "how a live re-bake's TAM replaces the old one: packed on the GPU in the frame "
     "(updateTam(cmd, ...)), or uploaded from its read-back; auto: upload on CPU devices"},
    {"script", "FILE",
     "run the timed actions of FILE (one 'FRAME ACTION ...' a line; docs/viewer.md)"},
    {"msaa", "N",
     "samples a pixel, 1, 2, 4 or 8 as the device allows (multisample antialiasing of the "
     "hatching and the UI, resolved into the window; default: the scene's \"msaa\", else 1)"},
    {"preset", "NAME",
     "open a preset, a thesis figure's scene file (as --scene; the Presets menu lists them)"},
}};

/// hatch-render's flags that have no meaning in the viewer (yet).
constexpr std::array<const char*, 5> kRefused = {"out", "orbit", "zoom", "light-orbit", "fps"};

const OwnFlag* ownFlag(std::string_view name) {
    for (const OwnFlag& flag : kOwnFlags)
        if (name == flag.name)
            return &flag;
    return nullptr;
}

bool isSpecKey(std::string_view name) {
    const auto& fields = bake::specFields();
    return std::any_of(fields.begin(), fields.end(),
                       [&](const bake::SpecField& f) { return f.key == name; });
}

std::optional<bool> takesValue(std::string_view name) {
    if (const OwnFlag* flag = ownFlag(name))
        return std::string_view(flag->hint).size() > 0;
    if (isSpecKey(name))
        return true;
    if (const render_cli::RenderFlag* flag = render_cli::findFlag(name))
        return !flag->valueHint.empty();
    return std::nullopt;
}

} // namespace

std::variant<ViewerOptions, samples::Failure>
parseViewerArgs(std::span<const std::string_view> args) {
    auto split = samples::splitFlags(args, takesValue);
    if (auto* failure = std::get_if<samples::Failure>(&split))
        return *failure;
    const auto& flags = std::get<std::vector<FlagValue>>(split);
    ViewerOptions options;
    if (const auto meta = samples::metaCommand(flags); meta != samples::MetaCommand::None) {
        options.command =
            meta == samples::MetaCommand::Help ? ViewerCommand::Help : ViewerCommand::Version;
        return options;
    }

    std::vector<std::string> rest;
    for (const FlagValue& flag : flags) {
        if (flag.name == "frames") {
            auto frames = render_cli::parseCount(flag.value, 1, kMaxFrames);
            if (!frames)
                return badInput("--frames " + samples::quoted(flag.value) + ": " +
                                frames.error().message);
            options.frames = *frames;
        } else if (flag.name == "screenshot") {
            if (flag.value.empty())
                return badInput("--screenshot: expected a .png path");
            options.screenshot = flag.value;
        } else if (flag.name == "hide-ui") {
            options.hideUi = true;
        } else if (flag.name == "script") {
            auto script = readScript(flag.value);
            if (!script)
                return badInput("--script: " + script.error().message);
            options.script = std::move(*script);
        } else if (flag.name == "preset") {
            const Preset* preset = findPreset(flag.value);
            if (!preset)
                return badInput("--preset " + samples::quoted(flag.value) + ": no such preset (" +
                                presetNames() + ")");
            rest.push_back("--scene=" + presetPath(*preset));
        } else if (flag.name == "action") {
            auto action = parseScheduledAction(flag.value);
            if (!action)
                return badInput("--action " + samples::quoted(flag.value) + ": " +
                                action.error().message);
            options.actions.push_back(std::move(*action));
        } else if (flag.name == "stats") {
            options.stats = true;
        } else if (flag.name == "stats-trace") {
            if (flag.value.empty())
                return badInput("--stats-trace: expected a .csv path");
            options.statsTrace = flag.value;
        } else if (flag.name == "msaa") {
            auto samples = render_cli::parseCount(flag.value, 1, 8);
            if (!samples || (*samples & (*samples - 1)) != 0)
                return badInput("--msaa " + samples::quoted(flag.value) +
                                ": expected 1, 2, 4 or 8 samples a pixel");
            options.msaa = *samples;
        } else if (flag.name == "rebake-swap") {
            if (flag.value != "auto" && flag.value != "device" && flag.value != "upload")
                return badInput("--rebake-swap " + samples::quoted(flag.value) +
                                ": expected auto, device or upload");
            options.rebakeSwap = flag.value;
        } else if (std::find(kRefused.begin(), kRefused.end(), flag.name) != kRefused.end()) {
            return badInput("--" + flag.name + " is a hatch-render flag that hatch-viewer does " +
                            "not take");
        } else {
            rest.push_back(
                "--" + flag.name +
                (takesValue(flag.name).value_or(false) ? "=" + flag.value : std::string()));
        }
    }
    if (!options.screenshot.empty() && options.frames == 0)
        return badInput("--screenshot needs --frames N (the screenshot is of the last frame)");

    const std::vector<std::string_view> views(rest.begin(), rest.end());
    auto parsed = render_cli::parseCommandLine(views);
    if (auto* failure = std::get_if<samples::Failure>(&parsed))
        return *failure;
    options.scene = std::get<render_cli::ParsedCommandLine>(parsed).options;
    if (options.msaa)
        options.scene.samples = *options.msaa; // over a scene file's "msaa"
    if (options.scene.device == "auto")
        if (const char* device = std::getenv("HATCH_DEVICE"); device && *device)
            options.scene.device = device;
    return options;
}

std::string viewerUsage() {
    std::string text =
        "usage: hatch-viewer [--scene FILE.json] [--mesh NAME | --model FILE]\n"
        "                    [--tam FILE.ktx2 | --<spec key> VALUE ...] [OPTIONS]\n"
        "\n"
        "Shows meshes, models and scene files hatched with a Tonal Art Map in a window, with a\n"
        "control panel for each object's material, the lights and the TAMs (load, re-bake\n"
        "live, export). Drag with the left mouse button to orbit, with the middle or right one\n"
        "to pan, scroll to zoom; F12 writes a screenshot, Ctrl+Q closes the window; drop a\n"
        "scene or model file on the window to open it. It reads the same flags and scene files\n"
        "as hatch-render (and saves scenes in that format); --width and --height set the window\n"
        "size.\n";
    std::vector<samples::UsageLine> own;
    for (const OwnFlag& flag : kOwnFlags)
        own.push_back({samples::flagColumn(flag.name, flag.hint), flag.help});
    text += samples::usageSection("Viewer", own);
    for (const render_cli::FlagSection& section : render_cli::flagSections()) {
        std::vector<samples::UsageLine> lines;
        for (const render_cli::RenderFlag& flag : section.flags)
            if (!ownFlag(flag.name) &&
                std::find(kRefused.begin(), kRefused.end(), flag.name) == kRefused.end())
                lines.push_back({samples::flagColumn(flag.name, flag.valueHint), flag.help});
        if (!lines.empty())
            text += samples::usageSection(section.title + " (as in hatch-render)", lines);
    }
    text += "\nTAM spec flags (for the TAM baked when there is no --tam): as in hatch-render "
            "--help.\n"
            "\nExit status: 0 success, 1 runtime failure (no display or device, bake, Vulkan or "
            "validation\nerror, screenshot not written), 2 bad input (flags, values, files).\n";
    return text;
}

} // namespace hatch::viewer
