// parseCommandLine: flags to RenderOptions. The arguments are split into (name, value) pairs
// first, then applied in order; the checks that involve several flags come last.
#include "object_materials.hpp"
#include "render_flags.hpp"
#include "render_options.hpp"
#include "sandbox_check.hpp"

#include "hatch/bake/spec_text.hpp"
#include "hatch/samples/flag_split.hpp"

#include <optional>

namespace hatch::render_cli {

namespace {

/// All frames are kept in memory until every one has rendered (nothing is written on error).
constexpr uint64_t kMaxFrameBytes = uint64_t(1) << 30;

using samples::FlagValue;

bool isSpecKey(std::string_view name) {
    for (const bake::SpecField& field : bake::specFields())
        if (field.key == name)
            return true;
    return false;
}

/// nullopt: not a flag of hatch-render; true: takes a value; false: a switch.
std::optional<bool> takesValue(std::string_view name) {
    if (isSpecKey(name))
        return true;
    if (const RenderFlag* flag = findFlag(name))
        return !flag->valueHint.empty();
    return std::nullopt;
}

std::optional<RenderFailure> applyFlag(const FlagValue& flag, RenderOptions& options) {
    if (isSpecKey(flag.name)) {
        if (options.sources.tamFromScene) { // the command line's spec replaces the scene's file
            options.tamPath.clear();
            options.sources.tamFromScene = false;
        }
        if (auto set = bake::setSpecField(options.spec, flag.name, flag.value); !set)
            return badInput("--" + set.error().message);
        options.specFlagsGiven = true;
        return std::nullopt;
    }
    const RenderFlag* renderFlag = findFlag(flag.name);
    if (auto applied = renderFlag->apply(flag.value, options); !applied)
        return badInput("--" + flag.name + " " + quoted(flag.value) + ": " +
                        applied.error().message);
    return std::nullopt;
}

/// --animation needs a model to play, --animation-time a clip.
std::optional<RenderFailure> checkModelClip(const RenderOptions& options) {
    bool anyModel = false, anyClip = false;
    for (const SceneObject& object : options.objects) {
        anyModel = anyModel || object.mesh == MeshKind::Model;
        anyClip = anyClip || object.animation.has_value();
    }
    if (options.modelClip && !anyModel)
        return badInput(options.modelClip->origin + ": only for a model (--model, or a scene's)");
    if (options.modelClipTime && !options.modelClip && !anyClip)
        return badInput("--animation-time: no model plays an animation (see --animation)");
    return std::nullopt;
}

/// What the renderer would refuse in a material, refused here as bad input before any work:
/// a specular lookup without a specular strength draws everything at the darkest tone.
std::optional<RenderFailure> checkMaterials(const RenderOptions& options) {
    auto materials = objectMaterials(options, 0, std::vector<TamId>(options.tams.size(), 0));
    if (auto* failure = std::get_if<RenderFailure>(&materials))
        return *failure;
    const auto& list = std::get<std::vector<Material>>(materials);
    for (size_t i = 0; i < list.size(); ++i)
        if (list[i].lookup == LookupSource::Specular && list[i].specularStrength == 0.0f)
            return badInput(options.objects[i].origin +
                            ": --lookup specular with --specular 0 would draw every pixel at "
                            "the darkest tone; give a specular strength above 0");
    return std::nullopt;
}

/// The checks that involve more than one flag.
std::optional<RenderFailure> checkCombination(RenderOptions& options) {
    if (!options.tamPath.empty() && options.specFlagsGiven)
        return badInput("TAM spec flags cannot be combined with --tam (the file holds its TAM)");
    if (options.tamPath.empty())
        if (const std::string problem = bake::validate(options.spec); !problem.empty())
            return badInput(options.sources.specFromScene
                                ? "--scene " + quoted(options.scenePath) + ": tam: " + problem
                                : problem);
    const uint64_t bytes = uint64_t(options.width) * options.height * 3 * options.animation.frames;
    if (bytes > kMaxFrameBytes)
        return badInput(std::to_string(options.animation.frames) + " frames of " +
                        std::to_string(options.width) + "x" + std::to_string(options.height) +
                        " need more than " + std::to_string(kMaxFrameBytes >> 20) +
                        " MiB; render fewer or smaller frames");
    if (options.lights.empty())
        options.lights.push_back(defaultLight());
    if (options.objects.empty()) {
        SceneObject knot;
        knot.origin = "--mesh";
        options.objects.push_back(knot);
    }
    if (auto failure = checkMaterials(options))
        return *failure;
    if (auto failure = checkModelClip(options))
        return failure;
    return checkSandbox(options);
}

} // namespace

std::variant<ParsedCommandLine, RenderFailure>
parseCommandLine(std::span<const std::string_view> args) {
    return samples::parseCommandLineWith<ParsedCommandLine>(
        args, takesValue, RenderCommand::Help, RenderCommand::Version,
        [](std::span<const FlagValue> flags,
           RenderOptions& options) -> std::optional<RenderFailure> {
            for (const FlagValue& flag : flags)
                if (auto failure = applyFlag(flag, options))
                    return failure;
            return std::nullopt;
        },
        [](RenderOptions& options) { return checkCombination(options); });
}

} // namespace hatch::render_cli
