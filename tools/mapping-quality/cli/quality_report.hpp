// The table of hatch-mapping-quality: one row per model × mapping, as text and as JSON.
#pragma once

#include "hatch/mapping_quality/quality_summary.hpp"

#include <string>
#include <vector>

namespace hatch::mapping_quality {

struct QualityRow {
    std::string model;
    size_t triangles = 0;
    std::string mapping;
    std::string skipped; ///< not empty: why this mapping was not measured on this model
    std::string note;    ///< not empty: how it was measured (uv with some parts triplanar)
    QualitySummary summary;
    double preprocessSeconds = 0;   ///< field mapping: the stroke mapping's preprocessing
    std::vector<CellQuality> cells; ///< --per-cell: every measured cell
};

/// A fixed-width text table with a header line.
std::string textTable(const std::vector<QualityRow>& rows);

/// {"device": …, "tam": {…}, "rows": [{model, triangles, mapping, cells, width: {median, p10,
/// p90, ratio}, spacing: {…}, angle_to_field: {…} or null, curvature_cells,
/// angle_to_curvature: {…} or null, stroke_length: {…}, ends_per_1000px, coherence: {…},
/// mean_darkness, and with per-cell records "cell_records": [{x, y, coverage, stroke_angle,
/// coherence, width, spacing, stroke_length, strokes_traced, ends_per_1000px, field_angle,
/// angle_to_field, angle_to_curvature}]} …]}.
std::string jsonTable(const std::vector<QualityRow>& rows, const std::string& device,
                      const std::string& tamDescription, uint32_t cellSize);

} // namespace hatch::mapping_quality
