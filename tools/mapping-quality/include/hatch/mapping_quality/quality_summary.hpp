// Per-cell measures against the projected field, and their summary over the visible surface:
// medians, 90th percentiles and their ratio (the spread across cells).
#pragma once

#include "hatch/mapping_quality/screen_field.hpp"
#include "hatch/mapping_quality/stroke_cells.hpp"
#include "hatch/mapping_quality/stroke_length.hpp"

#include <optional>
#include <span>
#include <vector>

namespace hatch::mapping_quality {

struct CellQuality {
    CellStrokes strokes;
    /// Degrees in [0, 90]: the angle between the cell's stroke direction and the nearer arm of
    /// the projected cross field (the field's arms averaged over the cell's pixels, each pixel
    /// contributing the arm nearer the strokes). nullopt where no field covers the cell.
    std::optional<double> angleToField;
    std::optional<double> fieldAngle; ///< degrees in [0, 180), the averaged arm
    /// The same angle against the raw (unsmoothed) principal curvature directions, where the
    /// surface is clearly anisotropic (see prepareField); nullopt elsewhere.
    std::optional<double> angleToCurvature;
    /// The strokes traced from the cell (stroke_length.hpp): their median length in pixels
    /// and visible ends per 1000 px of stroke; 0 strokes where the cell is not measured.
    StrokeLengthSummary strokeLength;
};

/// The angle to the field of one cell (see CellQuality::angleToField).
CellQuality compareWithField(const CellStrokes& strokes, const ScreenField& field);

/// Median, 10th and 90th percentiles and p90 / median (0 when the median is 0) of a sample.
struct Spread {
    double median = 0;
    double p90 = 0;
    double ratio = 0;
    double p10 = 0;
};
Spread spreadOf(const std::vector<double>& values);

struct QualitySummary {
    size_t cells = 0; ///< measured cells (enough complete stroke runs)
    /// Cells covered enough by the object, measured or not: where many are not measured, the
    /// strokes there are not resolved (grey) or too sparse.
    size_t coveredCells = 0;
    Spread width;              ///< of the cells' median stroke widths, pixels
    Spread spacing;            ///< of the cells' median spacings, pixels
    Spread coherence;          ///< of the cells' structure-tensor coherence
    size_t fieldCells = 0;     ///< cells with a field angle
    Spread angleToField;       ///< degrees
    size_t curvatureCells = 0; ///< cells with an angle to the raw curvature directions
    Spread angleToCurvature;   ///< degrees
    /// Of the cells' median traced stroke lengths, pixels (read its median and p10).
    Spread strokeLength;
    /// Visible stroke ends per 1000 px of stroke, over every traced stroke of every cell.
    double endsPer1000Px = 0;
    double meanDarkness = 0; ///< over the covered pixels
};

QualitySummary summarise(std::span<const CellQuality> cells, double meanDarkness);

/// The whole measure of one rendered image: cells, their field angles and the summary.
struct ImageQuality {
    std::vector<CellQuality> cells;
    QualitySummary summary;
};
/// `curvature`, where given, holds the raw principal directions (only where the surface is
/// clearly anisotropic) and gives CellQuality::angleToCurvature.
ImageQuality measureImage(const DarknessImage& image, const ScreenField& field,
                          const CellOptions& options = {}, const ScreenField* curvature = nullptr);

} // namespace hatch::mapping_quality
