// The stroke measures of one screen cell: the dominant stroke direction (structure tensor of
// the image gradients), and the width of the strokes and the spacing between them, both
// measured across the strokes.
//
// Direction: the structure tensor J = sum of g gᵀ over the cell's pixels (g the darkness
// gradient, Scharr's 3×3 operator, only where the whole 3×3 neighbourhood is covered). Its main
// eigenvector is the direction across the strokes; the strokes run perpendicular to it.
// Coherence (λ1 - λ2) / (λ1 + λ2) says how clearly one direction dominates (1: parallel lines,
// 0: no preferred direction).
//
// Width and spacing: scan lines across the strokes (along the main eigenvector), one per pixel
// of offset along the strokes, sampled every half pixel (bilinear) over the part of the line
// inside the cell and on the object. Ink is darker than half way between the cell's paper and
// ink (its 5th and 95th darkness percentiles), so a run is the stroke's width at half its
// contrast, whatever the tone; the threshold crossings are placed by linear interpolation. A run
// counts only when both its ends lie on the line (its length is known). Width: the median run
// length; spacing: the median distance between the centres of neighbouring runs on a line.
#pragma once

#include "hatch/mapping_quality/screen_image.hpp"

#include <cstddef>
#include <vector>

namespace hatch::mapping_quality {

struct CellStrokes {
    PixelRect cell;
    double coverage = 0;     ///< fraction of the cell's pixels on the object
    double strokeAngle = 0;  ///< degrees in [0, 180), image axes (x right, y down)
    double coherence = 0;    ///< 0 … 1
    double width = 0;        ///< pixels, median over the cell's complete ink runs
    double spacing = 0;      ///< pixels, median distance between neighbouring runs
    double inkThreshold = 0; ///< darkness half way between the cell's paper and ink
    size_t runs = 0;         ///< complete ink runs measured
    size_t gaps = 0;         ///< neighbouring-run distances measured
    bool measured = false;   ///< enough runs for width and spacing (CellOptions::minRuns)
};

struct CellOptions {
    uint32_t cellSize = 32;    ///< pixels, square cells on a grid from the top left
    double minCoverage = 0.95; ///< cells less covered than this are left out
    size_t minRuns = 8;        ///< fewer complete runs: the cell is not measured
};

/// Measures one cell of `image`; pixels outside `mask` are ignored.
CellStrokes measureCell(const DarknessImage& image, const CoverageMask& mask, PixelRect cell,
                        size_t minRuns = 8);

/// Every cell of the grid whose coverage reaches options.minCoverage and that has at least
/// options.minRuns runs, in row-major order of the grid.
/// The cells of the grid whose coverage reaches options.minCoverage, measured or not.
size_t countCoveredCells(const CoverageMask& mask, const CellOptions& options = {});

std::vector<CellStrokes> measureCells(const DarknessImage& image, const CoverageMask& mask,
                                      const CellOptions& options = {});

} // namespace hatch::mapping_quality
