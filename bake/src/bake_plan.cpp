#include "bake_plan.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace hatch::bake::detail {

uint32_t log2u(uint32_t v) {
    uint32_t n = 0;
    while ((1u << (n + 1)) <= v)
        ++n;
    return n;
}

TamTables makeTables(const StrokeProfile& profile) {
    TamTables t;
    t.trig.resize(2 * HATCH_ANGLE_STEPS);
    for (uint32_t i = 0; i < HATCH_ANGLE_STEPS; ++i) {
        const double a = 2.0 * std::numbers::pi * double(i) / HATCH_ANGLE_STEPS;
        t.trig[2 * i] = static_cast<int32_t>(std::lround(std::cos(a) * 4096.0));
        t.trig[2 * i + 1] = static_cast<int32_t>(std::lround(std::sin(a) * 4096.0));
    }
    // Resample the profile (area average over each table cell) to the fixed table size.
    t.profile.resize(HATCH_PROFILE_W * HATCH_PROFILE_H);
    for (uint32_t v = 0; v < HATCH_PROFILE_H; ++v)
        for (uint32_t u = 0; u < HATCH_PROFILE_W; ++u) {
            const double x0 = double(u) * profile.width / HATCH_PROFILE_W;
            const double x1 = double(u + 1) * profile.width / HATCH_PROFILE_W;
            const double y0 = double(v) * profile.height / HATCH_PROFILE_H;
            const double y1 = double(v + 1) * profile.height / HATCH_PROFILE_H;
            double sum = 0, area = 0;
            for (uint32_t y = uint32_t(y0); y < profile.height && double(y) < y1; ++y)
                for (uint32_t x = uint32_t(x0); x < profile.width && double(x) < x1; ++x) {
                    const double wx = std::min(x1, double(x + 1)) - std::max(x0, double(x));
                    const double wy = std::min(y1, double(y + 1)) - std::max(y0, double(y));
                    sum += wx * wy * profile.darkness[y * profile.width + x];
                    area += wx * wy;
                }
            const double ink = area > 0 ? sum / area / 255.0 : 0.0;
            t.profile[v * HATCH_PROFILE_W + u] = static_cast<uint32_t>(std::lround(ink * 256.0));
        }
    return t;
}

CellParams makeCellParams(const TamSpec& spec, uint32_t tone, uint32_t level) {
    CellParams p{};
    p.seedLo = static_cast<uint32_t>(spec.seed);
    p.seedHi = static_cast<uint32_t>(spec.seed >> 32);
    p.tone = tone;
    p.level = level;
    p.levelCount = spec.levelCount;
    p.coarsestLog = log2u(levelSize(spec, 0));
    p.candidateCount = candidatesForTone(spec, tone);
    p.layerMask = columnLayerMasks(spec)[tone];
    p.measure = spec.toneMeasure == ToneMeasure::Darkness ? 0u : 1u;
    p.lenMinQ16 = static_cast<uint32_t>(std::lround(spec.lengthMin * 65536.0));
    p.lenMaxQ16 = static_cast<uint32_t>(std::lround(spec.lengthMax * 65536.0));
    p.jitterSteps =
        static_cast<uint32_t>(std::lround(spec.jitterDegrees / 360.0 * HATCH_ANGLE_STEPS));
    p.halfWidthQ8 = static_cast<int32_t>(std::lround(spec.strokeWidth * 128.0));
    p.stipple = spec.style == HatchStyle::Stipple ? 1u : 0u;
    p.maxSteps = 20000;
    const auto angles = layerAngles(spec);
    for (size_t k = 0; k < angles.size(); ++k) {
        const double turns = angles[k] / 360.0 - std::floor(angles[k] / 360.0);
        p.layerAngle[k] =
            static_cast<uint32_t>(std::lround(turns * HATCH_ANGLE_STEPS)) & (HATCH_ANGLE_STEPS - 1);
    }
    const double target = toneTargets(spec)[tone];
    for (uint32_t l = 0; l < spec.levelCount; ++l) {
        const uint32_t size = levelSize(spec, l);
        const double tol = toleranceForSize(spec, size);
        const double full = 65535.0 * double(size) * double(size);
        auto sum = [&](double tone01) {
            return static_cast<uint64_t>(std::ceil(std::clamp(tone01, 0.0, 1.0) * full));
        };
        p.stopAt[l] = sum(target - 0.5 * tol);
        p.nearAt[l] = sum(target - tol);
        p.rejectAbove[l] = sum(target + 0.75 * tol);
    }
    return p;
}

CellState initialState() {
    return CellState{};
}

void beginCell(CellState& s, const CellParams& p) {
    s.step = 0;
    s.failedRun = 0;
    s.added = 0;
    s.hasStroke = 0;
    s.done = s.measureSum[p.level] >= p.stopAt[p.level] ? 1u : 0u;
}

uint32_t estimateSteps(const TamSpec& spec, const CellParams& p, const CellState& s) {
    if (s.done)
        return 0;
    const uint32_t size = levelSize(spec, p.level);
    const double remaining =
        double(p.stopAt[p.level] - std::min(p.stopAt[p.level], s.measureSum[p.level]));
    const double meanLength = 0.5 * (spec.lengthMin + spec.lengthMax) * size;
    const double perStroke = spec.style == HatchStyle::Stipple
                                 ? 0.785 * spec.strokeWidth * spec.strokeWidth * 65535.0
                                 : meanLength * (spec.strokeWidth + 0.5) * 65535.0 * 0.6;
    const double strokes = std::ceil(remaining / std::max(perStroke, 1.0));
    return static_cast<uint32_t>(std::clamp(strokes * 1.1 + 1.0, 1.0, 128.0));
}

void reportTone(Tam& tam, uint32_t tone, const std::vector<uint32_t>& addedPerLevel,
                const std::vector<uint32_t>& stepsPerLevel) {
    const TamSpec& spec = tam.spec;
    const double target = toneTargets(spec)[tone];
    for (uint32_t l = 0; l < spec.levelCount; ++l) {
        CellReport& r = tam.report[tone * spec.levelCount + l];
        const auto img = tam.image(tone, tam.mipOfLevel(l));
        double dark = 0;
        size_t nonWhite = 0;
        for (uint8_t v : img) {
            dark += 255 - v;
            nonWhite += v < 255;
        }
        r.tone = tone;
        r.level = l;
        r.size = levelSize(spec, l);
        r.target = target;
        r.darkness = dark / 255.0 / double(img.size());
        r.measured = spec.toneMeasure == ToneMeasure::Darkness
                         ? r.darkness
                         : double(nonWhite) / double(img.size());
        r.added = addedPerLevel[l];
        r.steps = stepsPerLevel[l];
        uint32_t strokes = 0;
        for (const Stroke& s : tam.strokes)
            strokes += (s.tone <= tone && s.level <= l);
        r.strokes = strokes;
        r.withinTolerance = std::abs(r.measured - target) <= toleranceForSize(spec, r.size);
    }
}

} // namespace hatch::bake::detail
