// textTable and jsonTable.
#include "quality_report.hpp"

#include <nlohmann/json.hpp>

#include <cstdio>

namespace hatch::mapping_quality {

namespace {

nlohmann::json spreadJson(const Spread& s) {
    return {{"median", s.median}, {"p10", s.p10}, {"p90", s.p90}, {"ratio", s.ratio}};
}

} // namespace

std::string textTable(const std::vector<QualityRow>& rows) {
    std::string text;
    char line[320];
    std::snprintf(line, sizeof line,
                  "%-24s %8s %-9s %7s | %6s %6s %5s | %6s %6s %5s | %6s %6s | %6s %6s %7s | %6s "
                  "%6s\n",
                  "model", "tris", "mapping", "cells", "w.med", "w.p90", "ratio", "s.med", "s.p90",
                  "ratio", "a.med", "a.p90", "l.med", "l.p10", "ends/1k", "k.med", "k.p90");
    text += line;
    for (const QualityRow& row : rows) {
        const std::string model = row.model.size() > 24 ? row.model.substr(0, 24) : row.model;
        if (!row.skipped.empty()) {
            std::snprintf(line, sizeof line, "%-24s %8zu %-9s skipped: %s\n", model.c_str(),
                          row.triangles, row.mapping.c_str(), row.skipped.c_str());
            text += line;
            continue;
        }
        const QualitySummary& s = row.summary;
        const std::string note = row.note.empty() ? "" : "  (" + row.note + ")\n";
        if (s.cells == 0) {
            std::snprintf(
                line, sizeof line, "%-24s %8zu %-9s %3zu/%-3zu no cell with resolved strokes\n",
                model.c_str(), row.triangles, row.mapping.c_str(), s.cells, s.coveredCells);
            text += line + note;
            continue;
        }
        char cells[32];
        std::snprintf(cells, sizeof cells, "%zu/%zu", s.cells, s.coveredCells);
        char angles[32] = "     -      -";
        if (s.fieldCells > 0)
            std::snprintf(angles, sizeof angles, "%6.1f %6.1f", s.angleToField.median,
                          s.angleToField.p90);
        char curvature[32] = "     -      -";
        if (s.curvatureCells > 0)
            std::snprintf(curvature, sizeof curvature, "%6.1f %6.1f", s.angleToCurvature.median,
                          s.angleToCurvature.p90);
        std::snprintf(line, sizeof line,
                      "%-24s %8zu %-9s %7s | %6.2f %6.2f %5.2f | %6.2f %6.2f %5.2f | %s | %6.1f "
                      "%6.1f %7.2f | %s\n",
                      model.c_str(), row.triangles, row.mapping.c_str(), cells, s.width.median,
                      s.width.p90, s.width.ratio, s.spacing.median, s.spacing.p90, s.spacing.ratio,
                      angles, s.strokeLength.median, s.strokeLength.p10, s.endsPer1000Px,
                      curvature);
        text += line + note;
    }
    return text;
}

std::string jsonTable(const std::vector<QualityRow>& rows, const std::string& device,
                      const std::string& tamDescription, uint32_t cellSize) {
    nlohmann::json out;
    out["device"] = device;
    out["tam"] = tamDescription;
    out["cell_size"] = cellSize;
    out["rows"] = nlohmann::json::array();
    for (const QualityRow& row : rows) {
        nlohmann::json r = {
            {"model", row.model}, {"triangles", row.triangles}, {"mapping", row.mapping}};
        if (!row.note.empty())
            r["note"] = row.note;
        if (!row.skipped.empty()) {
            r["skipped"] = row.skipped;
        } else {
            const QualitySummary& s = row.summary;
            r["cells"] = s.cells;
            r["covered_cells"] = s.coveredCells;
            r["width"] = spreadJson(s.width);
            r["spacing"] = spreadJson(s.spacing);
            r["coherence"] = spreadJson(s.coherence);
            r["field_cells"] = s.fieldCells;
            r["angle_to_field"] = s.fieldCells ? spreadJson(s.angleToField) : nlohmann::json();
            r["curvature_cells"] = s.curvatureCells;
            r["angle_to_curvature"] =
                s.curvatureCells ? spreadJson(s.angleToCurvature) : nlohmann::json();
            r["stroke_length"] = spreadJson(s.strokeLength);
            r["ends_per_1000px"] = s.endsPer1000Px;
            r["mean_darkness"] = s.meanDarkness;
            if (!row.cells.empty()) {
                nlohmann::json records = nlohmann::json::array();
                for (const CellQuality& cell : row.cells) {
                    const CellStrokes& c = cell.strokes;
                    records.push_back(
                        {{"x", c.cell.x},
                         {"y", c.cell.y},
                         {"coverage", c.coverage},
                         {"stroke_angle", c.strokeAngle},
                         {"coherence", c.coherence},
                         {"width", c.width},
                         {"spacing", c.spacing},
                         {"stroke_length", cell.strokeLength.medianLength},
                         {"strokes_traced", cell.strokeLength.strokes},
                         {"ends_per_1000px", cell.strokeLength.endsPer1000Px},
                         {"angle_to_curvature", cell.angleToCurvature
                                                    ? nlohmann::json(*cell.angleToCurvature)
                                                    : nlohmann::json()},
                         {"field_angle",
                          cell.fieldAngle ? nlohmann::json(*cell.fieldAngle) : nlohmann::json()},
                         {"angle_to_field", cell.angleToField ? nlohmann::json(*cell.angleToField)
                                                              : nlohmann::json()}});
                }
                r["cell_records"] = std::move(records);
            }
            if (row.mapping == "field")
                r["preprocess_seconds"] = row.preprocessSeconds;
        }
        out["rows"].push_back(std::move(r));
    }
    return out.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
}

} // namespace hatch::mapping_quality
