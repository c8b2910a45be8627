// traceStroke, traceCellStrokes and summariseTraces.
#include "hatch/mapping_quality/stroke_length.hpp"

#include "median.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

namespace hatch::mapping_quality {

namespace {

constexpr double kStep = 0.5;    // along the stroke, pixels
constexpr double kSearch = 1.25; // across the stroke, either way, pixels
constexpr double kAcrossStep = 0.25;
constexpr size_t kTurnSteps = 8; // the turn is measured over 4 px

bool onObject(const CoverageMask& mask, double x, double y) {
    if (!(x >= 0 && y >= 0 && x < double(mask.width) && y < double(mask.height)))
        return false;
    return mask.at(uint32_t(x), uint32_t(y));
}

struct HalfTrace {
    double length = 0;
    bool ended = false; ///< on paper or at a sharp turn (not cut)
};

HalfTrace follow(const DarknessImage& image, const CoverageMask& mask, double x, double y,
                 double dx, double dy, double threshold, const StrokeLengthOptions& options) {
    HalfTrace trace;
    const double cosMaxTurn = std::cos(options.maxTurnDegrees * std::numbers::pi / 180);
    // The heading kTurnSteps steps back, to tell a turn from the re-centring's wobble.
    std::array<std::array<double, 2>, kTurnSteps> history;
    history.fill({dx, dy});
    size_t step = 0;
    while (trace.length < options.maxLength) {
        const double qx = x + kStep * dx, qy = y + kStep * dy;
        if (!onObject(mask, qx, qy))
            return trace; // cut by the object's outline
        // Across the stroke: the darkest sample, and the centroid of the ink above the
        // threshold, where the tracer moves.
        const double ax = -dy, ay = dx;
        double peak = 0, weight = 0, moment = 0;
        for (double s = -kSearch; s <= kSearch + 1e-9; s += kAcrossStep) {
            if (!onObject(mask, qx + s * ax, qy + s * ay))
                continue;
            const double d = image.sample(qx + s * ax, qy + s * ay);
            peak = std::max(peak, d);
            weight += std::max(0.0, d - threshold);
            moment += std::max(0.0, d - threshold) * s;
        }
        if (peak <= threshold || weight <= 0) {
            trace.ended = true; // paper
            return trace;
        }
        const double offset = moment / weight;
        const double px = qx + offset * ax, py = qy + offset * ay;
        double hx = px - x, hy = py - y;
        const double length = std::hypot(hx, hy);
        hx /= length;
        hy /= length;
        // Smoothed heading: the re-centring wobbles by a fraction of a pixel.
        dx = 0.75 * dx + 0.25 * hx;
        dy = 0.75 * dy + 0.25 * hy;
        const double n = std::hypot(dx, dy);
        dx /= n;
        dy /= n;
        const std::array<double, 2>& before = history[step % kTurnSteps];
        if (dx * before[0] + dy * before[1] < cosMaxTurn) {
            trace.ended = true; // a sharp turn: another stroke
            return trace;
        }
        history[step % kTurnSteps] = {dx, dy};
        ++step;
        trace.length += length;
        x = px;
        y = py;
    }
    return trace; // cut at maxLength
}

} // namespace

StrokeTrace traceStroke(const DarknessImage& image, const CoverageMask& mask, double x, double y,
                        double angleDegrees, double threshold, const StrokeLengthOptions& options) {
    const double a = angleDegrees * std::numbers::pi / 180;
    const double dx = std::cos(a), dy = std::sin(a);
    StrokeLengthOptions half = options;
    half.maxLength = options.maxLength / 2;
    const HalfTrace forward = follow(image, mask, x, y, dx, dy, threshold, half);
    const HalfTrace backward = follow(image, mask, x, y, -dx, -dy, threshold, half);
    return {forward.length + backward.length, int(forward.ended) + int(backward.ended)};
}

std::vector<StrokeTrace> traceCellStrokes(const DarknessImage& image, const CoverageMask& mask,
                                          const CellStrokes& cell,
                                          const StrokeLengthOptions& options) {
    std::vector<StrokeTrace> traces;
    if (!cell.measured)
        return traces;
    const double along = cell.strokeAngle * std::numbers::pi / 180;
    const double gx = -std::sin(along), gy = std::cos(along); // across the strokes
    const PixelRect& r = cell.cell;
    const double cx = r.x + 0.5 * r.width, cy = r.y + 0.5 * r.height;
    const double reach = 0.5 * std::hypot(double(r.width), double(r.height));
    const auto inCell = [&](double x, double y) {
        return x >= r.x && y >= r.y && x < r.x + r.width && y < r.y + r.height &&
               onObject(mask, x, y);
    };
    // Runs of ink on three scan lines across the strokes (through the centre and a quarter of
    // the cell either side of it along the strokes); a seed at the middle of each run that
    // starts and ends inside the cell.
    const double sx = std::cos(along), sy = std::sin(along);
    for (const double shift : {-0.25 * r.width, 0.0, 0.25 * r.width}) {
        const double ox = cx + shift * sx, oy = cy + shift * sy;
        bool inRun = false, previousInside = false;
        double start = 0;
        for (double t = -reach; t <= reach; t += 0.25) {
            const double x = ox + t * gx, y = oy + t * gy;
            const bool inside = inCell(x, y);
            const bool ink = inside && image.sample(x, y) > cell.inkThreshold;
            if (!inside) {
                inRun = false;
            } else if (ink && !inRun) {
                inRun = previousInside; // a run cut by the cell's edge is not a seed
                start = t;
            } else if (!ink && inRun) {
                const double middle = 0.5 * (start + t);
                traces.push_back(traceStroke(image, mask, ox + middle * gx, oy + middle * gy,
                                             cell.strokeAngle, cell.inkThreshold, options));
                inRun = false;
            }
            previousInside = inside;
        }
    }
    return traces;
}

StrokeLengthSummary summariseTraces(const std::vector<StrokeTrace>& traces) {
    StrokeLengthSummary summary;
    summary.strokes = traces.size();
    if (traces.empty())
        return summary;
    std::vector<double> lengths;
    double endsPerPixel = 0;
    for (const StrokeTrace& t : traces) {
        lengths.push_back(t.length);
        endsPerPixel += double(t.ends) / std::max(t.length, kStep);
    }
    summary.medianLength = median(lengths);
    summary.endsPer1000Px = 1000 * endsPerPixel / double(traces.size());
    return summary;
}

} // namespace hatch::mapping_quality
