#include "import_report.hpp"

#include "hatch/samples/message_text.hpp"

#include <climits>
#include <cstdio>

namespace hatch::render_cli {

namespace {

constexpr size_t kMaxName = 200;

std::string escaped(const std::string& text) {
    return samples::escapedText(text, kMaxName);
}

std::string format(const char* pattern, auto... values) {
    char line[512];
    std::snprintf(line, sizeof line, pattern, values...);
    return line;
}

const char* alphaName(assets::AlphaMode mode) {
    switch (mode) {
    case assets::AlphaMode::Mask:
        return "mask";
    case assets::AlphaMode::Blend:
        return "blend";
    case assets::AlphaMode::Opaque:
        break;
    }
    return "opaque";
}

std::string meshLine(const SceneDraw& draw) {
    const UvQuality q = measureUvQuality(draw.mesh);
    std::string line = "  mesh " + quoted(draw.part) + format(": %zu triangles", q.triangles);
    if (!draw.mesh.hasUvs) {
        line += ", no UVs (auto mapping: triplanar)";
    } else {
        line += format(", UVs: stretch median %.2f p90 %.2f, anisotropy median %.2f, "
                       "%.1f %% of area anisotropic > 2, %.1f %% off scale (not within 0.5-2x "
                       "the median), %.1f %% flipped (%zu triangles), %.1f %% degenerate (%zu); "
                       "auto mapping: %s",
                       q.medianStretch, q.p90Stretch, q.medianAnisotropy, 100.0 * q.anisotropicArea,
                       100.0 * q.offScaleArea, 100.0 * q.flippedArea, q.flipped,
                       100.0 * q.degenerateArea, q.degenerate,
                       q.fitForAuto ? "uv" : "triplanar (the UVs are unfit)");
    }
    line += draw.doubleSided ? ", double-sided" : ", single-sided";
    line += format(", alpha %s", alphaName(draw.alpha));
    if (draw.alpha != assets::AlphaMode::Opaque)
        line += format(" (cutoff %.2f)", draw.alphaCutoff);
    if (draw.vertexColors > 0)
        line += format(", per-vertex colours (%zu)", draw.vertexColors);
    if (draw.texture)
        line += ", textured";
    return line + "\n";
}

} // namespace

std::string importReport(const RenderOptions& options, const SceneContent& content) {
    std::string report;
    std::vector<bool> reported(content.draws.size(), false);
    for (const ImportedModel& model : content.models) {
        const SceneObject& object = options.objects[model.object];
        report += escaped(object.origin) + ": " + samples::escapedText(object.modelPath, PATH_MAX) +
                  format(": %zu mesh%s, up %s from %s", model.draws, model.draws == 1 ? "" : "es",
                         assets::upAxisName(model.up).c_str(),
                         model.upSource == "ImportOptions::up" ? "--up (or the scene's \"up\")"
                                                               : model.upSource.c_str());
        if (model.clip)
            report += format(", framed over clip %zu", *model.clip);
        report += "\n";
        for (size_t i = model.firstDraw; i < model.firstDraw + model.draws; ++i) {
            report += meshLine(content.draws[i]);
            reported[i] = true;
        }
    }
    for (size_t i = 0; i < content.draws.size(); ++i)
        if (!reported[i])
            report += escaped(options.objects[content.draws[i].object].origin) + ":\n" +
                      meshLine(content.draws[i]);
    for (const std::string& warning : content.warnings)
        report += "warning: " + escaped(warning) + "\n";
    return report;
}

} // namespace hatch::render_cli
