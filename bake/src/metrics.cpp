#include "hatch/bake/metrics.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace hatch::bake {
namespace {

double darknessOf(uint8_t intensity) {
    return 1.0 - intensity / 255.0;
}

/// Normalised Gaussian taps, radius ceil(3 sigma) capped at 4 * size (an absurd sigma must
/// not allocate without bound; the blurred image is flat long before that).
std::vector<double> gaussianKernel(double sigma, uint32_t size) {
    if (!(sigma > 0))
        return {1.0};
    const auto radius = static_cast<int>(std::min(std::ceil(3.0 * sigma), 4.0 * size));
    std::vector<double> kernel(size_t(2 * radius + 1));
    double sum = 0;
    for (int k = -radius; k <= radius; ++k) {
        const double w = std::exp(-double(k) * k / (2.0 * sigma * sigma));
        kernel[size_t(k + radius)] = w;
        sum += w;
    }
    for (double& w : kernel)
        w /= sum;
    return kernel;
}

/// One toroidal pass along rows (stride 1) or columns (stride size).
std::vector<double> blurPass(const std::vector<double>& src, uint32_t size,
                             const std::vector<double>& kernel, bool alongRows) {
    const auto n = static_cast<int64_t>(size);
    const auto radius = static_cast<int64_t>(kernel.size() / 2);
    std::vector<double> dst(src.size(), 0.0);
    for (int64_t y = 0; y < n; ++y)
        for (int64_t x = 0; x < n; ++x) {
            double acc = 0;
            for (int64_t k = -radius; k <= radius; ++k) {
                const double w = kernel[size_t(k + radius)];
                if (alongRows) {
                    const int64_t sx = ((x + k) % n + n) % n;
                    acc += w * src[size_t(y * n + sx)];
                } else {
                    const int64_t sy = ((y + k) % n + n) % n;
                    acc += w * src[size_t(sy * n + x)];
                }
            }
            dst[size_t(y * n + x)] = acc;
        }
    return dst;
}

/// Pearson correlation; 0 when either series has zero variance.
double pearson(const std::vector<double>& a, const std::vector<double>& b) {
    const auto n = static_cast<double>(a.size());
    if (a.empty() || a.size() != b.size())
        return 0;
    double meanA = 0, meanB = 0;
    for (size_t i = 0; i < a.size(); ++i) {
        meanA += a[i];
        meanB += b[i];
    }
    meanA /= n;
    meanB /= n;
    double cov = 0, varA = 0, varB = 0;
    for (size_t i = 0; i < a.size(); ++i) {
        const double da = a[i] - meanA, db = b[i] - meanB;
        cov += da * db;
        varA += da * da;
        varB += db * db;
    }
    constexpr double kTiny = 1e-18;
    if (varA <= kTiny || varB <= kTiny)
        return 0;
    return cov / std::sqrt(varA * varB);
}

double measureTone(const Tam& tam, std::span<const uint8_t> img) {
    return tam.spec.toneMeasure == ToneMeasure::NonWhiteFraction ? nonWhiteFraction(img)
                                                                 : meanDarkness(img);
}

} // namespace

double meanDarkness(std::span<const uint8_t> img) {
    if (img.empty())
        return 0;
    uint64_t inkSum = 0;
    for (uint8_t v : img)
        inkSum += 255u - v;
    return static_cast<double>(inkSum) / (255.0 * static_cast<double>(img.size()));
}

double nonWhiteFraction(std::span<const uint8_t> img) {
    if (img.empty())
        return 0;
    const auto count = std::count_if(img.begin(), img.end(), [](uint8_t v) { return v < 255; });
    return static_cast<double>(count) / static_cast<double>(img.size());
}

double uniformityCv(std::span<const uint8_t> img, uint32_t size, double sigma) {
    if (size == 0 || img.size() != size_t(size) * size)
        return 0;
    std::vector<double> dark(img.size());
    std::transform(img.begin(), img.end(), dark.begin(), darknessOf);
    const auto kernel = gaussianKernel(sigma, size);
    const auto blurred = blurPass(blurPass(dark, size, kernel, true), size, kernel, false);

    const auto n = static_cast<double>(blurred.size());
    double mean = 0;
    for (double d : blurred)
        mean += d;
    mean /= n;
    if (mean <= 1e-12)
        return 0;
    double var = 0;
    for (double d : blurred)
        var += (d - mean) * (d - mean);
    return std::sqrt(var / n) / mean;
}

double levelCoherence(std::span<const uint8_t> coarse, uint32_t coarseSize,
                      std::span<const uint8_t> fine, uint32_t fineSize) {
    if (coarseSize == 0 || fineSize < coarseSize || fineSize % coarseSize != 0 ||
        coarse.size() != size_t(coarseSize) * coarseSize ||
        fine.size() != size_t(fineSize) * fineSize)
        return 0;
    const uint32_t factor = fineSize / coarseSize;
    std::vector<double> coarseDark(coarse.size());
    std::transform(coarse.begin(), coarse.end(), coarseDark.begin(), darknessOf);
    std::vector<double> fineDark(coarse.size(), 0.0);
    for (uint32_t y = 0; y < fineSize; ++y)
        for (uint32_t x = 0; x < fineSize; ++x)
            fineDark[size_t(y / factor) * coarseSize + x / factor] +=
                darknessOf(fine[size_t(y) * fineSize + x]);
    const double area = double(factor) * factor;
    for (double& d : fineDark)
        d /= area;
    return pearson(coarseDark, fineDark);
}

TamQuality measureQuality(const Tam& tam) {
    TamQuality q;
    const TamSpec& spec = tam.spec;
    if (tam.report.size() != size_t(tam.toneCount) * spec.levelCount ||
        tam.texels.size() < tam.mipOffset(tam.mipCount) || spec.levelCount > tam.mipCount)
        return q;

    double cvSum = 0, coherenceSum = 0;
    uint32_t coherencePairs = 0;
    for (uint32_t tone = 0; tone < tam.toneCount; ++tone)
        for (uint32_t level = 0; level < spec.levelCount; ++level) {
            const uint32_t size = tam.mipSize(tam.mipOfLevel(level));
            const auto img = tam.image(tone, tam.mipOfLevel(level));
            const double target = tam.cell(tone, level).target;
            const double error = std::abs(measureTone(tam, img) - target);
            double& maxError = size >= 64 ? q.maxErrorLarge : q.maxErrorSmall;
            maxError = std::max(maxError, error);
            if (size >= 64 && target < 0.5) {
                cvSum += uniformityCv(img, size, size / 16.0);
                ++q.uniformityCells;
            }
            if (level + 1 < spec.levelCount) {
                const uint32_t fineMip = tam.mipOfLevel(level + 1);
                coherenceSum +=
                    levelCoherence(img, size, tam.image(tone, fineMip), tam.mipSize(fineMip));
                ++coherencePairs;
            }
        }
    if (q.uniformityCells > 0)
        q.meanUniformityCv = cvSum / q.uniformityCells;
    if (coherencePairs > 0)
        q.meanLevelCoherence = coherenceSum / coherencePairs;
    return q;
}

} // namespace hatch::bake
