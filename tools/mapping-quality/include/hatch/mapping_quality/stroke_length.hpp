// How long the strokes are on screen, and how often they end: the measure of "dashed" strokes
// where lapped patches cut them.
//
// Seeds: the centres of the ink runs on three scan lines across the strokes, through the
// cell's centre and a quarter of the cell either side of it (the cell's dominant direction,
// CellStrokes::strokeAngle, and its half-contrast ink threshold). From each seed a tracer follows
// the stroke both ways over the whole image in half-pixel steps: at each step it looks across the
// stroke (±1.25 px, quarter-pixel samples) and moves to the centroid of the ink there, so that it
// follows a curved stroke; the direction is the smoothed heading. The stroke ends where the darkest
// of those samples is paper (below the threshold) or the heading turns by more than
// StrokeLengthOptions::maxTurnDegrees within 4 px (two strokes that meet at an angle at a patch
// join are two strokes). It is cut, not ended, where it leaves the object or reaches maxLength:
// such an end is not counted as an end.
//
// Seeds on a scan line find a stroke with a probability proportional to its length, so the
// median of the traced lengths is the length of the stroke through a random point of ink (what
// an eye resting on the surface sees); the ends per unit length weight each trace by 1 / its
// length, which undoes that bias: it is the number of visible stroke ends per pixel of stroke.
#pragma once

#include "hatch/mapping_quality/screen_image.hpp"
#include "hatch/mapping_quality/stroke_cells.hpp"

#include <cstddef>
#include <vector>

namespace hatch::mapping_quality {

struct StrokeLengthOptions {
    double maxLength = 400;     ///< pixels: a trace is cut there
    double maxTurnDegrees = 30; ///< within 4 px: a sharper turn ends the stroke
};

struct StrokeTrace {
    double length = 0; ///< pixels along the traced path
    int ends = 0;      ///< 0 … 2: ends on paper or at a sharp turn (not cut by the object)
};

/// Traces the strokes seeded in `cell` (measured by measureCell on the same image and mask).
std::vector<StrokeTrace> traceCellStrokes(const DarknessImage& image, const CoverageMask& mask,
                                          const CellStrokes& cell,
                                          const StrokeLengthOptions& options = {});

/// One traced stroke from (x, y) along `angleDegrees` (image axes), both ways.
StrokeTrace traceStroke(const DarknessImage& image, const CoverageMask& mask, double x, double y,
                        double angleDegrees, double threshold,
                        const StrokeLengthOptions& options = {});

/// The summary of traces: median length, and visible ends per 1000 px of stroke.
struct StrokeLengthSummary {
    size_t strokes = 0;
    double medianLength = 0;
    double endsPer1000Px = 0;
};
StrokeLengthSummary summariseTraces(const std::vector<StrokeTrace>& traces);

} // namespace hatch::mapping_quality
