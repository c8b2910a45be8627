#include "hatch/bake/tam_spec.hpp"

#include <cmath>
#include <sstream>

namespace hatch::bake {

namespace {

bool isPowerOfTwo(uint32_t v) {
    return v != 0 && (v & (v - 1)) == 0;
}

std::string describe(double v) {
    std::ostringstream s;
    s << v;
    return s.str();
}

} // namespace

const char* toString(ToneCurve v) {
    switch (v) {
    case ToneCurve::Linear:
        return "linear";
    case ToneCurve::Gamma:
        return "gamma";
    case ToneCurve::Explicit:
        return "explicit";
    }
    return "?";
}

const char* toString(HatchStyle v) {
    switch (v) {
    case HatchStyle::Parallel:
        return "parallel";
    case HatchStyle::Cross90:
        return "cross90";
    case HatchStyle::Cross45:
        return "cross45";
    case HatchStyle::Cross25:
        return "cross25";
    case HatchStyle::Custom:
        return "custom";
    case HatchStyle::Stipple:
        return "stipple";
    }
    return "?";
}

const char* toString(ToneMeasure v) {
    switch (v) {
    case ToneMeasure::Darkness:
        return "darkness";
    case ToneMeasure::NonWhiteFraction:
        return "nonwhite";
    }
    return "?";
}

std::string validate(const TamSpec& s) {
    if (s.toneCount < 1 || s.toneCount > kMaxToneCount)
        return "tone count " + std::to_string(s.toneCount) + " is out of range 1.." +
               std::to_string(kMaxToneCount);
    if (!isPowerOfTwo(s.finestSize))
        return "finest size " + std::to_string(s.finestSize) + " is not a power of two";
    if (s.finestSize < kMinFinestSize || s.finestSize > kMaxFinestSize)
        return "finest size " + std::to_string(s.finestSize) + " is out of range " +
               std::to_string(kMinFinestSize) + ".." + std::to_string(kMaxFinestSize);
    // The range of the count is checked before it is used as a shift (a shift by 32 or more
    // is undefined).
    if (s.levelCount < 1 || s.levelCount > 32 ||
        (s.finestSize >> (s.levelCount - 1)) < kMinLevelSize)
        return "level count " + std::to_string(s.levelCount) + " makes the coarsest level " +
               "smaller than " + std::to_string(kMinLevelSize) + " px for finest size " +
               std::to_string(s.finestSize);
    if (s.toneCurve == ToneCurve::Gamma && !(s.gamma > 0.1 && s.gamma < 10))
        return "gamma " + describe(s.gamma) + " is out of range (0.1, 10)";
    if (s.toneCurve == ToneCurve::Explicit) {
        if (s.toneTargets.size() != s.toneCount)
            return "explicit tone targets: " + std::to_string(s.toneTargets.size()) +
                   " values for tone count " + std::to_string(s.toneCount);
        double previous = 0;
        for (double t : s.toneTargets) {
            if (!(t > 0 && t < 1))
                return "tone target " + describe(t) + " is out of range (0, 1)";
            if (!(t > previous))
                return "tone targets must increase strictly (" + describe(t) + " after " +
                       describe(previous) + ")";
            previous = t;
        }
    } else if (!s.toneTargets.empty()) {
        return "tone targets are given but the tone curve is not 'explicit'";
    }
    if (!(s.strokeWidth >= 0.5 && s.strokeWidth <= 16))
        return "stroke width " + describe(s.strokeWidth) + " px is out of range 0.5..16";
    if (s.strokeWidth * 4 > double(s.finestSize >> (s.levelCount - 1)))
        return "stroke width " + describe(s.strokeWidth) + " px is more than a quarter of the " +
               "coarsest level (" + std::to_string(s.finestSize >> (s.levelCount - 1)) + " px)";
    if (!(s.lengthMin > 0 && s.lengthMin <= s.lengthMax && s.lengthMax <= 1))
        return "stroke length range " + describe(s.lengthMin) + ".." + describe(s.lengthMax) +
               " must satisfy 0 < min <= max <= 1";
    if (!(s.jitterDegrees >= 0 && s.jitterDegrees <= 45))
        return "orientation jitter " + describe(s.jitterDegrees) + "° is out of range 0..45";
    if (!std::isfinite(s.baseAngle))
        return "base angle is not a finite number";
    if (s.style == HatchStyle::Custom) {
        if (s.layerAngles.empty() || s.layerAngles.size() > kMaxLayers)
            return "custom style needs 1.." + std::to_string(kMaxLayers) + " layer angles, got " +
                   std::to_string(s.layerAngles.size());
        for (double a : s.layerAngles)
            if (!std::isfinite(a))
                return "layer angle is not a finite number";
    } else if (!s.layerAngles.empty()) {
        return "layer angles are given but the style is not 'custom'";
    }
    if (!s.columnLayers.empty()) {
        if (s.columnLayers.size() != s.toneCount)
            return "column layer schedule has " + std::to_string(s.columnLayers.size()) +
                   " entries for tone count " + std::to_string(s.toneCount);
        const uint32_t layers = static_cast<uint32_t>(layerAngles(s).size());
        for (uint32_t mask : s.columnLayers)
            if (mask == 0 || (mask >> layers) != 0)
                return "column layer mask " + std::to_string(mask) + " names no layer or a " +
                       "layer beyond the style's " + std::to_string(layers);
    }
    if (s.candidates < 1 || s.candidates > kMaxCandidates)
        return "candidates " + std::to_string(s.candidates) + " is out of range 1.." +
               std::to_string(kMaxCandidates);
    if (s.candidatesDark < 1 || s.candidatesDark > kMaxCandidates)
        return "dark candidates " + std::to_string(s.candidatesDark) + " is out of range 1.." +
               std::to_string(kMaxCandidates);
    if (!(s.toneTolerance > 0 && s.toneTolerance < 0.5))
        return "tone tolerance " + describe(s.toneTolerance) + " is out of range (0, 0.5)";
    if (!(s.coarseToneTolerance > 0 && s.coarseToneTolerance < 0.5))
        return "coarse tone tolerance " + describe(s.coarseToneTolerance) +
               " is out of range (0, 0.5)";
    return {};
}

std::vector<double> toneTargets(const TamSpec& s) {
    if (s.toneCurve == ToneCurve::Explicit)
        return s.toneTargets;
    std::vector<double> targets(s.toneCount);
    for (uint32_t i = 0; i < s.toneCount; ++i) {
        const double light = 1.0 - double(i + 1) / double(s.toneCount + 1);
        targets[i] =
            s.toneCurve == ToneCurve::Linear ? 1.0 - light : 1.0 - std::pow(light, 1.0 / s.gamma);
    }
    return targets;
}

std::vector<double> layerAngles(const TamSpec& s) {
    switch (s.style) {
    case HatchStyle::Parallel:
    case HatchStyle::Stipple:
        return {s.baseAngle};
    case HatchStyle::Cross90:
        return {s.baseAngle, s.baseAngle + 90};
    case HatchStyle::Cross45:
        return {s.baseAngle, s.baseAngle + 45};
    case HatchStyle::Cross25:
        return {s.baseAngle, s.baseAngle + 25};
    case HatchStyle::Custom:
        return s.layerAngles;
    }
    return {s.baseAngle};
}

std::vector<uint32_t> columnLayerMasks(const TamSpec& s) {
    if (!s.columnLayers.empty())
        return s.columnLayers;
    const uint32_t layers = static_cast<uint32_t>(layerAngles(s).size());
    const uint32_t all = (1u << layers) - 1u;
    std::vector<uint32_t> masks(s.toneCount, 1u);
    if (layers == 1)
        return masks;
    // Thesis schedule for 16 columns: 1–7 layer 0, 8–11 layer 1, 12–16 either. Generalised:
    // columns below 7/16 of the count use layer 0; up to 11/16 the remaining layers in turn,
    // each for an equal share; the rest any layer.
    for (uint32_t c = 0; c < s.toneCount; ++c) {
        const double x = double(c) * 16.0 / double(s.toneCount); // column position in 16ths
        if (x < 7.0 - 1e-9) {
            masks[c] = 1u;
        } else if (x < 11.0 - 1e-9) {
            const double share = 4.0 / double(layers - 1);
            const uint32_t k = 1 + std::min(layers - 2, uint32_t((x - 7.0) / share));
            masks[c] = 1u << k;
        } else {
            masks[c] = all;
        }
    }
    return masks;
}

uint32_t candidatesForTone(const TamSpec& s, uint32_t tone) {
    if (s.toneCount <= 1)
        return s.candidates;
    const double t = double(tone) / double(s.toneCount - 1);
    return static_cast<uint32_t>(
        std::lround(double(s.candidates) * (1 - t) + double(s.candidatesDark) * t));
}

uint32_t mipCount(const TamSpec& s) {
    uint32_t n = 1;
    for (uint32_t size = s.finestSize; size > 1; size >>= 1)
        ++n;
    return n;
}

} // namespace hatch::bake
