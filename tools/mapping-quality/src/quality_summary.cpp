// compareWithField, spreadOf, summarise, measureImage.
#include "hatch/mapping_quality/quality_summary.hpp"

#include "median.hpp"

#include <cmath>
#include <numbers>

namespace hatch::mapping_quality {

namespace {

constexpr double kDegrees = 180.0 / std::numbers::pi;

/// |a - b| between two line directions (radians, period π), in [0, π/2].
double lineAngleBetween(double a, double b) {
    double d = std::fmod(std::abs(a - b), std::numbers::pi);
    return d > std::numbers::pi / 2 ? std::numbers::pi - d : d;
}

} // namespace

CellQuality compareWithField(const CellStrokes& strokes, const ScreenField& field) {
    CellQuality quality{strokes, std::nullopt, std::nullopt, std::nullopt, {}};
    const double stroke = strokes.strokeAngle / kDegrees;
    double sumCos = 0, sumSin = 0;
    size_t pixels = 0;
    const PixelRect& cell = strokes.cell;
    for (uint32_t y = cell.y; y < cell.y + cell.height && y < field.mask.height; ++y)
        for (uint32_t x = cell.x; x < cell.x + cell.width && x < field.mask.width; ++x) {
            if (!field.mask.at(x, y) || !field.hasField(x, y))
                continue;
            const size_t i = size_t(y) * field.mask.width + x;
            const double a = field.angleA[i], b = field.angleB[i];
            const double arm = lineAngleBetween(a, stroke) <= lineAngleBetween(b, stroke) ? a : b;
            sumCos += std::cos(2 * arm); // doubled angles: a line direction, sign-free
            sumSin += std::sin(2 * arm);
            ++pixels;
        }
    if (pixels == 0 || (sumCos == 0 && sumSin == 0))
        return quality;
    double mean = 0.5 * std::atan2(sumSin, sumCos);
    if (mean < 0)
        mean += std::numbers::pi;
    quality.fieldAngle = mean * kDegrees;
    quality.angleToField = lineAngleBetween(mean, stroke) * kDegrees;
    return quality;
}

Spread spreadOf(const std::vector<double>& values) {
    Spread s;
    s.median = quantile(values, 0.5);
    s.p90 = quantile(values, 0.9);
    s.p10 = quantile(values, 0.1);
    s.ratio = s.median > 0 ? s.p90 / s.median : 0;
    return s;
}

QualitySummary summarise(std::span<const CellQuality> cells, double meanDarkness) {
    std::vector<double> widths, spacings, coherences, angles, curvatureAngles, lengths;
    double ends = 0;
    size_t strokes = 0;
    for (const CellQuality& cell : cells) {
        widths.push_back(cell.strokes.width);
        spacings.push_back(cell.strokes.spacing);
        coherences.push_back(cell.strokes.coherence);
        if (cell.angleToField)
            angles.push_back(*cell.angleToField);
        if (cell.angleToCurvature)
            curvatureAngles.push_back(*cell.angleToCurvature);
        if (cell.strokeLength.strokes > 0) {
            lengths.push_back(cell.strokeLength.medianLength);
            ends += cell.strokeLength.endsPer1000Px * double(cell.strokeLength.strokes);
            strokes += cell.strokeLength.strokes;
        }
    }
    QualitySummary summary;
    summary.cells = cells.size();
    summary.width = spreadOf(widths);
    summary.spacing = spreadOf(spacings);
    summary.coherence = spreadOf(coherences);
    summary.fieldCells = angles.size();
    summary.angleToField = spreadOf(angles);
    summary.curvatureCells = curvatureAngles.size();
    summary.angleToCurvature = spreadOf(curvatureAngles);
    summary.strokeLength = spreadOf(lengths);
    summary.endsPer1000Px = strokes ? ends / double(strokes) : 0;
    summary.meanDarkness = meanDarkness;
    return summary;
}

ImageQuality measureImage(const DarknessImage& image, const ScreenField& field,
                          const CellOptions& options, const ScreenField* curvature) {
    ImageQuality result;
    for (const CellStrokes& strokes : measureCells(image, field.mask, options)) {
        CellQuality cell = compareWithField(strokes, field);
        if (curvature)
            cell.angleToCurvature = compareWithField(strokes, *curvature).angleToField;
        cell.strokeLength = summariseTraces(traceCellStrokes(image, field.mask, strokes));
        result.cells.push_back(cell);
    }
    double sum = 0;
    size_t covered = 0;
    for (uint32_t y = 0; y < image.height && y < field.mask.height; ++y)
        for (uint32_t x = 0; x < image.width && x < field.mask.width; ++x)
            if (field.mask.at(x, y)) {
                sum += image.at(x, y);
                ++covered;
            }
    result.summary = summarise(result.cells, covered ? sum / double(covered) : 0);
    result.summary.coveredCells = countCoveredCells(field.mask, options);
    return result;
}

} // namespace hatch::mapping_quality
