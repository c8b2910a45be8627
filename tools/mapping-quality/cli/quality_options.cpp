// parseQualityCommandLine and the --help text.
#include "quality_options.hpp"

#include "hatch/samples/flag_split.hpp"
#include "hatch/samples/output_check.hpp"
#include "hatch/samples/usage.hpp"

#include <charconv>
#include <cmath>
#include <filesystem>
#include <optional>
#include <sstream>

namespace hatch::mapping_quality {

namespace {

using samples::badInput;
using samples::Failure;
using samples::quoted;

std::optional<double> parseNumber(const std::string& text) {
    double value = 0;
    const char* end = text.data() + text.size();
    const auto [at, ec] = std::from_chars(text.data(), end, value);
    if (ec != std::errc() || at != end || !std::isfinite(value))
        return std::nullopt;
    return value;
}

std::optional<Failure> numberIn(const samples::FlagValue& flag, double low, double high,
                                double& out) {
    const std::optional<double> value = parseNumber(flag.value);
    if (!value || *value < low || *value > high) {
        std::ostringstream message;
        message << "--" << flag.name << " " << quoted(flag.value) << ": expected a number from "
                << low << " to " << high;
        return badInput(message.str());
    }
    out = *value;
    return std::nullopt;
}

std::optional<Failure> parseSize(const std::string& text, uint32_t& width, uint32_t& height) {
    const size_t x = text.find('x');
    const auto w = x == std::string::npos ? std::nullopt : parseNumber(text.substr(0, x));
    const auto h = x == std::string::npos ? std::nullopt : parseNumber(text.substr(x + 1));
    if (!w || !h || *w != std::floor(*w) || *h != std::floor(*h) || *w < 64 || *h < 64 ||
        *w > 4096 || *h > 4096)
        return badInput("--size " + quoted(text) + ": expected WxH, each 64 to 4096");
    width = uint32_t(*w);
    height = uint32_t(*h);
    return std::nullopt;
}

std::optional<Failure> parseMappings(const std::string& text, std::vector<MappingChoice>& out) {
    out.clear();
    std::stringstream list(text);
    std::string name;
    while (std::getline(list, name, ',')) {
        if (name == "uv")
            out.push_back(MappingChoice::Uv);
        else if (name == "triplanar")
            out.push_back(MappingChoice::Triplanar);
        else if (name == "field")
            out.push_back(MappingChoice::Field);
        else
            return badInput("--mapping " + quoted(text) +
                            ": expected a comma-separated list of uv, triplanar, field");
    }
    if (out.empty())
        return badInput("--mapping: expected at least one of uv, triplanar, field");
    return std::nullopt;
}

std::optional<Failure> checkModel(const std::string& model) {
    if (model.starts_with("builtin:"))
        return std::nullopt; // the name is checked when the scene loads, before any device work
    std::error_code error;
    if (!std::filesystem::is_regular_file(model, error))
        return badInput("--model " + quoted(model) + ": not a readable regular file");
    return std::nullopt;
}

std::optional<Failure> apply(const samples::FlagValue& flag, QualityOptions& o) {
    double number = 0;
    if (flag.name == "model") {
        if (auto failure = checkModel(flag.value))
            return failure;
        o.models.push_back(flag.value);
    } else if (flag.name == "mapping") {
        return parseMappings(flag.value, o.mappings);
    } else if (flag.name == "size") {
        return parseSize(flag.value, o.width, o.height);
    } else if (flag.name == "cell") {
        if (auto failure = numberIn(flag, 8, 256, number))
            return failure;
        if (number != std::floor(number))
            return badInput("--cell " + quoted(flag.value) + ": expected a whole number");
        o.cellSize = uint32_t(number);
    } else if (flag.name == "min-coverage") {
        if (auto failure = numberIn(flag, 0.05, 1, number))
            return failure;
        o.minCoverage = number;
    } else if (flag.name == "tiling") {
        if (auto failure = numberIn(flag, 0.01, 1000, number))
            return failure;
        o.tiling = float(number);
    } else if (flag.name == "object-tiling") {
        if (auto failure = numberIn(flag, 0.01, 1000, number))
            return failure;
        o.objectTiling = float(number);
    } else if (flag.name == "patch-spacing") {
        if (auto failure = numberIn(flag, 0.01, 1, number))
            return failure;
        o.patchSpacing = float(number);
    } else if (flag.name == "seed") {
        if (auto failure = numberIn(flag, 0, 4294967295.0, number))
            return failure;
        if (number != std::floor(number))
            return badInput("--seed " + quoted(flag.value) + ": expected a whole number");
        o.seed = uint32_t(number);
    } else if (flag.name == "distance") {
        if (auto failure = numberIn(flag, 1.8, 100, number))
            return failure;
        o.view.distance = float(number);
    } else if (flag.name == "azimuth") {
        if (auto failure = numberIn(flag, -360, 360, number))
            return failure;
        o.view.azimuthDegrees = float(number);
    } else if (flag.name == "elevation") {
        if (auto failure = numberIn(flag, -89, 89, number))
            return failure;
        o.view.elevationDegrees = float(number);
    } else if (flag.name == "json") {
        if (auto failure = samples::checkOutputFile(flag.value))
            return failure;
        o.jsonPath = flag.value;
    } else if (flag.name == "images") {
        if (auto failure = samples::checkOutputFolder(flag.value))
            return failure;
        o.imageDir = flag.value;
    } else if (flag.name == "device") {
        if (flag.value.empty())
            return badInput("--device: expected a device name");
        o.device = flag.value;
    } else if (flag.name == "validation") {
        o.validation = true;
    } else if (flag.name == "per-cell") {
        o.perCell = true;
    } else if (flag.name == "exp-map-patches") {
        o.expMapPatches = true;
    }
    return std::nullopt;
}

std::optional<bool> takesValue(std::string_view name) {
    for (const char* flag :
         {"model", "mapping", "size", "cell", "min-coverage", "tiling", "object-tiling",
          "patch-spacing", "seed", "distance", "azimuth", "elevation", "json", "images", "device"})
        if (name == flag)
            return true;
    if (name == "validation" || name == "per-cell" || name == "exp-map-patches" || name == "help" ||
        name == "version")
        return false;
    return std::nullopt;
}

} // namespace

const char* mappingName(MappingChoice mapping) {
    switch (mapping) {
    case MappingChoice::Uv:
        return "uv";
    case MappingChoice::Triplanar:
        return "triplanar";
    case MappingChoice::Field:
        return "field";
    }
    return "?";
}

std::variant<ParsedQuality, Failure>
parseQualityCommandLine(const std::vector<std::string_view>& args) {
    return samples::parseCommandLineWith<ParsedQuality>(
        args, takesValue, QualityCommand::Help, QualityCommand::Version,
        [](const std::vector<samples::FlagValue>& flags,
           QualityOptions& options) -> std::optional<Failure> {
            for (const samples::FlagValue& flag : flags)
                if (auto failure = apply(flag, options))
                    return failure;
            return std::nullopt;
        },
        [](const QualityOptions& options) -> std::optional<Failure> {
            if (options.models.empty())
                return badInput("no --model given (a model file or builtin:NAME)");
            if (options.perCell && options.jsonPath.empty())
                return badInput("--per-cell needs --json FILE");
            return std::nullopt;
        });
}

std::string qualityUsage() {
    using samples::flagColumn;
    std::string text =
        "usage: hatch-mapping-quality --model FILE [--model FILE ...] [options]\n\n"
        "Renders each model at one constant mid tone with each mapping and measures, in screen\n"
        "cells on the object, the stroke width, the stroke spacing and the angle between the\n"
        "strokes and the projected direction field (docs/real_models.md).\n";
    text += samples::usageSection(
        "Scene",
        {{flagColumn("model", "FILE"),
          "a model file (glTF, OBJ, Collada, PLY, ...) or builtin:sphere|torus|knot|plane; "
          "repeat for more models"},
         {flagColumn("mapping", "LIST"),
          "comma-separated uv, triplanar, field (uv,triplanar,field)"},
         {flagColumn("tiling", "N"), "uv: TAM repetitions per UV unit (4)"},
         {flagColumn("object-tiling", "N"),
          "triplanar and field: TAM repetitions across the object's bounding size (8)"},
         {flagColumn("patch-spacing", "F"),
          "field: lapped patch spacing, fraction of the object's size (the library's default)"},
         {flagColumn("exp-map-patches", ""),
          "field: the patches before field-aligned flattening and phase matching"},
         {flagColumn("seed", "N"), "field: the patches' random seed (the library's default)"},
         {flagColumn("size", "WxH"), "image size (512x512)"},
         {flagColumn("distance", "D"), "camera distance from the origin (3)"},
         {flagColumn("azimuth", "DEG"), "camera azimuth from +Z towards +X (0)"},
         {flagColumn("elevation", "DEG"), "camera elevation (20)"}});
    text += samples::usageSection("Measure",
                                  {{flagColumn("cell", "PX"), "cell size in pixels (32)"},
                                   {flagColumn("min-coverage", "F"),
                                    "cells less covered by the object are left out (0.95)"}});
    text += samples::usageSection(
        "Output", {{flagColumn("json", "FILE"), "also write the table as JSON"},
                   {flagColumn("per-cell", ""), "with --json: every measured cell as well"},
                   {flagColumn("images", "DIR"), "write each rendering as MODEL_MAPPING.png"},
                   {flagColumn("device", "NAME"), "auto, lavapipe, gpu or a device name (auto)"},
                   {flagColumn("validation", ""),
                    "enable the Vulkan validation layers; any message fails the run (exit 1)"},
                   {flagColumn("help", ""), "this text"},
                   {flagColumn("version", ""), "the version"}});
    text += "\nExit status: 0 measured, 1 runtime failure, 2 bad input.\n";
    return text;
}

} // namespace hatch::mapping_quality
