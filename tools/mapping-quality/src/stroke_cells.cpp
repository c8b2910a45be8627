// measureCell: the structure tensor and the scan lines across the strokes.
#include "hatch/mapping_quality/stroke_cells.hpp"

#include "median.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace hatch::mapping_quality {

namespace {

constexpr double kStep = 0.5; // scan-line sample spacing, pixels

struct Tensor {
    double xx = 0, xy = 0, yy = 0;
};

bool coveredAt(const CoverageMask& mask, int64_t x, int64_t y) {
    return x >= 0 && y >= 0 && x < int64_t(mask.width) && y < int64_t(mask.height) &&
           mask.at(uint32_t(x), uint32_t(y));
}

bool neighbourhoodCovered(const CoverageMask& mask, uint32_t x, uint32_t y) {
    for (int64_t dy = -1; dy <= 1; ++dy)
        for (int64_t dx = -1; dx <= 1; ++dx)
            if (!coveredAt(mask, int64_t(x) + dx, int64_t(y) + dy))
                return false;
    return true;
}

/// Scharr's 3×3 derivative (weights 3, 10, 3 across the derivative): its gradient direction
/// is nearly free of the grid's bias, where central differences tilt thin lines by degrees.
Tensor structureTensor(const DarknessImage& image, const CoverageMask& mask, PixelRect cell) {
    Tensor t;
    for (uint32_t y = cell.y; y < cell.y + cell.height; ++y)
        for (uint32_t x = cell.x; x < cell.x + cell.width; ++x) {
            if (!neighbourhoodCovered(mask, x, y))
                continue;
            const auto d = [&](int dx, int dy) { return double(image.at(x + dx, y + dy)); };
            const double gx = (3 * (d(1, -1) - d(-1, -1)) + 10 * (d(1, 0) - d(-1, 0)) +
                               3 * (d(1, 1) - d(-1, 1))) /
                              32;
            const double gy = (3 * (d(-1, 1) - d(-1, -1)) + 10 * (d(0, 1) - d(0, -1)) +
                               3 * (d(1, 1) - d(1, -1))) /
                              32;
            t.xx += gx * gx;
            t.xy += gx * gy;
            t.yy += gy * gy;
        }
    return t;
}

/// Ink runs along one scan line of darkness samples `kStep` apart.
void scanLine(const std::vector<float>& samples, double threshold, std::vector<double>& widths,
              std::vector<double>& gaps) {
    double start = -1, lastCentre = -1;
    for (size_t i = 1; i < samples.size(); ++i) {
        const bool wasInk = samples[i - 1] > threshold, isInk = samples[i] > threshold;
        if (wasInk == isInk)
            continue;
        // Where the line crosses the threshold between samples i - 1 and i.
        const double t = (threshold - samples[i - 1]) / double(samples[i] - samples[i - 1]);
        const double at = (double(i - 1) + t) * kStep;
        if (isInk) {
            start = at;
        } else if (start >= 0) {
            widths.push_back(at - start);
            const double centre = 0.5 * (at + start);
            if (lastCentre >= 0)
                gaps.push_back(centre - lastCentre);
            lastCentre = centre;
            start = -1;
        }
    }
}

} // namespace

CellStrokes measureCell(const DarknessImage& image, const CoverageMask& mask, PixelRect cell,
                        size_t minRuns) {
    CellStrokes result;
    cell.width = std::min(cell.width, image.width - std::min(cell.x, image.width));
    cell.height = std::min(cell.height, image.height - std::min(cell.y, image.height));
    result.cell = cell;
    if (cell.width == 0 || cell.height == 0)
        return result;

    std::vector<double> values;
    for (uint32_t y = cell.y; y < cell.y + cell.height; ++y)
        for (uint32_t x = cell.x; x < cell.x + cell.width; ++x)
            if (mask.at(x, y))
                values.push_back(image.at(x, y));
    result.coverage = double(values.size()) / double(size_t(cell.width) * cell.height);
    if (values.empty())
        return result;
    // Half way between paper and ink (the 5th and 95th percentiles, robust to stray pixels):
    // a run is then the stroke's width at half its contrast, whatever the tone.
    const double threshold = 0.5 * (quantile(values, 0.05) + quantile(values, 0.95));
    result.inkThreshold = threshold;

    const Tensor t = structureTensor(image, mask, cell);
    const double across = 0.5 * std::atan2(2 * t.xy, t.xx - t.yy); // main eigenvector
    const double root = std::sqrt((t.xx - t.yy) * (t.xx - t.yy) + 4 * t.xy * t.xy);
    result.coherence = t.xx + t.yy > 0 ? root / (t.xx + t.yy) : 0;
    double along = across + std::numbers::pi / 2;
    along = std::fmod(along, std::numbers::pi);
    if (along < 0)
        along += std::numbers::pi;
    result.strokeAngle = along * 180.0 / std::numbers::pi;

    // Scan lines along `across`, offset along the strokes, clipped to the cell and the mask.
    const double gx = std::cos(across), gy = std::sin(across);
    const double sx = -gy, sy = gx;
    const double cx = cell.x + 0.5 * cell.width, cy = cell.y + 0.5 * cell.height;
    const double reach = 0.5 * std::hypot(double(cell.width), double(cell.height));
    const auto inside = [&](double x, double y) {
        if (x < cell.x || y < cell.y || x >= cell.x + cell.width || y >= cell.y + cell.height)
            return false;
        return mask.at(uint32_t(x), uint32_t(y));
    };
    std::vector<double> widths, gaps;
    std::vector<float> samples;
    for (double offset = -reach; offset <= reach; offset += 1.0) {
        samples.clear();
        for (double r = -reach; r <= reach; r += kStep) {
            const double x = cx + offset * sx + r * gx, y = cy + offset * sy + r * gy;
            if (inside(x, y)) {
                samples.push_back(image.sample(x, y));
            } else if (!samples.empty()) { // the line left the cell or the object
                scanLine(samples, threshold, widths, gaps);
                samples.clear();
            }
        }
        scanLine(samples, threshold, widths, gaps);
    }
    result.runs = widths.size();
    result.gaps = gaps.size();
    if (widths.size() >= std::max<size_t>(minRuns, 1) && !gaps.empty()) {
        result.width = median(widths);
        result.spacing = median(gaps);
        result.measured = true;
    }
    return result;
}

size_t countCoveredCells(const CoverageMask& mask, const CellOptions& options) {
    const uint32_t size = std::max(options.cellSize, 4u);
    size_t cells = 0;
    for (uint32_t y = 0; y + size <= mask.height; y += size)
        for (uint32_t x = 0; x + size <= mask.width; x += size) {
            size_t covered = 0;
            for (uint32_t j = y; j < y + size; ++j)
                for (uint32_t i = x; i < x + size; ++i)
                    covered += mask.at(i, j) ? 1 : 0;
            if (double(covered) >= options.minCoverage * double(size) * double(size))
                ++cells;
        }
    return cells;
}

std::vector<CellStrokes> measureCells(const DarknessImage& image, const CoverageMask& mask,
                                      const CellOptions& options) {
    std::vector<CellStrokes> cells;
    const uint32_t size = std::max(options.cellSize, 4u);
    for (uint32_t y = 0; y + size <= image.height; y += size)
        for (uint32_t x = 0; x + size <= image.width; x += size) {
            CellStrokes cell = measureCell(image, mask, {x, y, size, size}, options.minRuns);
            if (cell.coverage >= options.minCoverage && cell.measured)
                cells.push_back(cell);
        }
    return cells;
}

} // namespace hatch::mapping_quality
