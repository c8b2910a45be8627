// hatch-mapping-quality: renders models at one constant mid tone with each texture mapping and
// measures the strokes on screen (width, spacing, angle to the surface's direction field), as a
// table on stdout and optionally as JSON and images. Every flag and model is checked before the
// device work; files are written only after every measurement has run.
#include "quality_options.hpp"
#include "quality_report.hpp"

#include "hatch/bake/baker.hpp"
#include "hatch/bake/contact_sheet.hpp"
#include "hatch/bake/file_set.hpp"
#include "hatch/mapping_quality/field_directions.hpp"
#include "hatch/mapping_quality/measure_rendering.hpp"
#include "hatch/samples/context.hpp"
#include "hatch/samples/main_guard.hpp"
#include "hatch/samples/message_text.hpp"
#include "hatch/version.hpp"

#include <algorithm>
#include <cctype>
#include <climits>
#include <cmath>
#include <cstdio>
#include <filesystem>

using namespace hatch;
using namespace hatch::mapping_quality;

namespace {

constexpr const char* kProgram = "hatch-mapping-quality";
/// The UV mapping is measured on a model whose parts do not all have UVs (those drawn
/// triplanar) when at least this share of its triangles have them.
constexpr double kLeastUvShare = 0.9;

int fail(const samples::Failure& failure) {
    return samples::reportFailure(kProgram, failure);
}

std::optional<TextureMapping> libraryMapping(MappingChoice choice) {
    switch (choice) {
    case MappingChoice::Uv:
        return TextureMapping::Uv;
    case MappingChoice::Triplanar:
        return TextureMapping::Triplanar;
    case MappingChoice::Field:
        return TextureMapping::Field;
    }
    return std::nullopt;
}

struct LoadedModel {
    MeasureScene scene;
    PreparedField field;
};

/// A file name piece for the images: letters, digits, '-' and '_' only.
std::string fileStem(const std::string& name) {
    std::string stem;
    for (char c : std::filesystem::path(name).stem().string())
        stem += std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' ? c : '_';
    return stem.empty() ? "model" : stem;
}

int measure(const QualityOptions& options) {
    // Every model is loaded (and its field computed) before any device work.
    std::vector<LoadedModel> models;
    const bool withField = std::find(options.mappings.begin(), options.mappings.end(),
                                     MappingChoice::Field) != options.mappings.end();
    for (const std::string& source : options.models) {
        auto scene = loadMeasureScene(source);
        if (!scene)
            return fail(samples::badInput(scene.error().message));
        LoadedModel model{std::move(*scene), {}};
        form::StrokeMappingOptions mappingOptions;
        mappingOptions.patchSpacing = options.patchSpacing;
        mappingOptions.fieldAlignedPatches = !options.expMapPatches;
        mappingOptions.phaseMatchedPatches = !options.expMapPatches;
        mappingOptions.seed = options.seed;
        auto field = prepareField(model.scene.meshes, withField, mappingOptions);
        if (!field)
            return fail(samples::runtimeError(model.scene.name + ": " + field.error().message));
        model.field = std::move(*field);
        models.push_back(std::move(model));
    }

    auto context = samples::createContext(options.device, options.validation);
    if (!context)
        return fail(samples::runtimeError("no Vulkan device: " + context.error().message));
    const bake::TamSpec spec = measureTamSpec();
    auto profile = bake::resolveProfile(spec);
    if (!profile)
        return fail(samples::runtimeError("stroke profile: " + profile.error().message));
    auto tam = bake::bakeCpu(spec, *profile);
    if (!tam)
        return fail(samples::runtimeError("bake: " + tam.error().message));
    auto renderer = ToneRenderer::create(*context, *tam);
    if (!renderer)
        return fail(samples::runtimeError("renderer: " + renderer.error().message));

    const MeasureTone tone = measureTone(spec);
    CellOptions cells;
    cells.cellSize = options.cellSize;
    cells.minCoverage = options.minCoverage;
    std::vector<QualityRow> rows;
    std::vector<bake::NamedBytes> images;
    for (const LoadedModel& model : models) {
        if (auto uploaded = renderer->setScene(model.scene.meshes); !uploaded)
            return fail(samples::runtimeError(model.scene.name + ": " + uploaded.error().message));
        for (MappingChoice choice : options.mappings) {
            QualityRow row{model.scene.name, model.scene.triangles, mappingName(choice), {}, {}};
            if (choice == MappingChoice::Field)
                row.preprocessSeconds = model.field.seconds;
            const std::optional<TextureMapping> mapping = libraryMapping(choice);
            if (*mapping == TextureMapping::Uv && !model.scene.hasUvs) {
                // Parts without UVs are drawn triplanar: measured where that is a small share.
                const double share = double(model.scene.uvTriangles) /
                                     double(std::max<size_t>(model.scene.triangles, 1));
                if (model.scene.uvTriangles == 0) {
                    row.skipped = "no UVs";
                } else if (share < kLeastUvShare) {
                    char why[96];
                    std::snprintf(why, sizeof why,
                                  "too few UVs (%.1f %% of the triangles have UVs)", 100.0 * share);
                    row.skipped = why;
                } else {
                    char note[96];
                    std::snprintf(note, sizeof note,
                                  "uv on %.1f %% of the triangles, triplanar on the parts without",
                                  100.0 * share);
                    row.note = note;
                }
            }
            if (!row.skipped.empty()) {
                rows.push_back(row);
                continue;
            }
            ToneRequest request;
            request.mapping = *mapping;
            request.tiling = *mapping == TextureMapping::Uv ? options.tiling : options.objectTiling;
            request.triplanarTiling = options.objectTiling;
            request.width = options.width;
            request.height = options.height;
            request.camera = orbitCamera(options.view, options.width, options.height);
            auto measured = measureRendering(*renderer, model.scene.meshes, model.field.fields,
                                             request, cells, model.field.curvature);
            if (!measured)
                return fail(samples::runtimeError(model.scene.name + " (" + row.mapping +
                                                  "): " + measured.error().message));
            row.summary = measured->quality.summary;
            if (options.perCell)
                row.cells = measured->quality.cells;
            rows.push_back(row);
            if (!options.imageDir.empty()) {
                // One grey channel: the measured darkness, as it was measured.
                bake::Image8 image{options.width, options.height, 1, {}};
                const DarknessImage darkness =
                    darknessFromRgba(measured->rgba, options.width, options.height);
                for (float d : darkness.darkness)
                    image.pixels.push_back(uint8_t(std::lround(255.0f * (1.0f - d))));
                const std::string name = fileStem(model.scene.name) + "_" + row.mapping + ".png";
                auto png = bake::encodePng(image, name);
                if (!png)
                    return fail(samples::runtimeError(png.error().message));
                images.push_back({name, std::move(*png)});
            }
        }
    }
    if (options.validation) {
        const ValidationCounts counts = context->validation();
        if (counts.errors + counts.warnings > 0)
            return fail(samples::runtimeError(
                "validation reported " + std::to_string(counts.errors) + " error(s) and " +
                std::to_string(counts.warnings) + " warning(s); first: " +
                (counts.messages.empty() ? std::string() : counts.messages.front())));
    }

    char tamText[160];
    std::snprintf(tamText, sizeof tamText,
                  "parallel strokes, %u tones, %u px, stroke width %.1f px; tone %u alone "
                  "(target darkness %.3f, lookup %.3f)",
                  spec.toneCount, spec.finestSize, spec.strokeWidth, tone.tone, tone.targetDarkness,
                  double(tone.lookup));
    // Every output file together, or none (a failure leaves earlier files as they were).
    bake::FileSet outputs;
    for (bake::NamedBytes& image : images)
        if (auto added =
                outputs.add((std::filesystem::path(options.imageDir) / image.name).string(),
                            std::move(image.bytes));
            !added)
            return fail(samples::runtimeError(added.error().message));
    const std::string json = jsonTable(rows, context->deviceName(), tamText, options.cellSize);
    if (!options.jsonPath.empty())
        if (auto added = outputs.add(options.jsonPath, std::string_view(json)); !added)
            return fail(samples::runtimeError(added.error().message));
    if (auto written = outputs.commit(); !written)
        return fail(samples::runtimeError(written.error().message));
    std::printf("device: %s\n", context->deviceName().c_str());
    std::printf("tam: %s\n", tamText);
    std::printf("size: %ux%u, cells of %u px covered at least %.0f %%\n", options.width,
                options.height, options.cellSize, 100 * options.minCoverage);
    std::printf("%s", textTable(rows).c_str());
    return samples::kExitOk;
}

} // namespace

int main(int argc, char** argv) {
    return samples::runMain(kProgram, argc, argv, [](const std::vector<std::string_view>& args) {
        auto parsed = parseQualityCommandLine(args);
        if (auto* failure = std::get_if<samples::Failure>(&parsed))
            return fail(*failure);
        const ParsedQuality& quality = std::get<ParsedQuality>(parsed);
        if (quality.command == QualityCommand::Help) {
            std::printf("%s", qualityUsage().c_str());
            return samples::kExitOk;
        }
        if (quality.command == QualityCommand::Version) {
            std::printf("%s %s\n", kProgram, versionString());
            return samples::kExitOk;
        }
        return measure(quality.options);
    });
}
