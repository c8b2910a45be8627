// measureUvQuality: per-triangle Jacobians of the UV-to-surface map, their singular values,
// and area-weighted statistics over them.
#include "hatch/mesh.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

namespace hatch {

namespace {

struct TriangleMap {
    double area = 0; ///< surface area
    double sigmaMax = 0, sigmaMin = 0;
    bool positiveUv = true; ///< the UV triangle is counter-clockwise
};

/// A UV triangle this much smaller (relative to its surface area times m²) is degenerate.
constexpr double kDegenerateRatio = 1e-4;
constexpr float kAnisotropic = 2.0f;
constexpr float kOffScale = 2.0f;

struct Weighted {
    float value;
    double weight;
};

/// The values below which `fractions` (ascending) of the weight lie, from one sort.
template <size_t N>
std::array<float, N> weightedPercentiles(std::vector<Weighted> values,
                                         const std::array<double, N>& fractions) {
    std::array<float, N> out{};
    if (values.empty())
        return out;
    std::sort(values.begin(), values.end(),
              [](const Weighted& a, const Weighted& b) { return a.value < b.value; });
    double total = 0;
    for (const Weighted& v : values)
        total += v.weight;
    double below = 0;
    size_t next = 0;
    for (const Weighted& v : values) {
        below += v.weight;
        while (next < N && below >= fractions[next] * total)
            out[next++] = v.value;
    }
    for (; next < N; ++next)
        out[next] = values.back().value;
    return out;
}

} // namespace

UvQuality measureUvQuality(const MeshData& mesh) {
    UvQuality q;
    q.triangles = triangleCount(mesh);
    if (!mesh.hasUvs)
        return q;
    std::vector<TriangleMap> maps;
    std::vector<double> degenerateAreas;
    maps.reserve(q.triangles);
    for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
        const uint32_t i0 = mesh.indices[t], i1 = mesh.indices[t + 1], i2 = mesh.indices[t + 2];
        if (i0 >= mesh.vertices.size() || i1 >= mesh.vertices.size() || i2 >= mesh.vertices.size())
            continue;
        const Vertex &a = mesh.vertices[i0], &b = mesh.vertices[i1], &c = mesh.vertices[i2];
        double e1[3], e2[3];
        for (int k = 0; k < 3; ++k) {
            e1[k] = double(b.position[k]) - a.position[k];
            e2[k] = double(c.position[k]) - a.position[k];
        }
        const double cross[3] = {e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2],
                                 e1[0] * e2[1] - e1[1] * e2[0]};
        const double area =
            0.5 * std::sqrt(cross[0] * cross[0] + cross[1] * cross[1] + cross[2] * cross[2]);
        if (!(area > 0) || !std::isfinite(area))
            continue;
        const double du1 = double(b.uv[0]) - a.uv[0], dv1 = double(b.uv[1]) - a.uv[1];
        const double du2 = double(c.uv[0]) - a.uv[0], dv2 = double(c.uv[1]) - a.uv[1];
        const double det = du1 * dv2 - du2 * dv1; // twice the signed UV area
        TriangleMap m;
        m.area = area;
        m.positiveUv = det > 0;
        if (!std::isfinite(det) || det == 0) {
            degenerateAreas.push_back(area);
            continue;
        }
        // J = E T^-1, T = [[du1, du2], [dv1, dv2]]: dP/du and dP/dv.
        double ju[3], jv[3];
        for (int k = 0; k < 3; ++k) {
            ju[k] = (e1[k] * dv2 - e2[k] * dv1) / det;
            jv[k] = (-e1[k] * du2 + e2[k] * du1) / det;
        }
        const double p = ju[0] * ju[0] + ju[1] * ju[1] + ju[2] * ju[2];
        const double r = jv[0] * jv[0] + jv[1] * jv[1] + jv[2] * jv[2];
        const double s = ju[0] * jv[0] + ju[1] * jv[1] + ju[2] * jv[2];
        const double root = std::sqrt((p - r) * (p - r) + 4 * s * s);
        m.sigmaMax = std::sqrt(std::max(0.0, (p + r + root) / 2));
        m.sigmaMin = std::sqrt(std::max(0.0, (p + r - root) / 2));
        if (!std::isfinite(m.sigmaMax) || !(m.sigmaMin > 0)) {
            degenerateAreas.push_back(area);
            continue;
        }
        maps.push_back(m);
    }

    std::vector<Weighted> scales;
    scales.reserve(maps.size());
    for (const TriangleMap& m : maps)
        scales.push_back({float(std::sqrt(m.sigmaMax * m.sigmaMin)), m.area});
    const double median = weightedPercentiles(std::move(scales), std::array{0.5})[0];
    q.medianScale = float(median);

    // Triangles whose UV area is tiny against what the median scale gives them are
    // degenerate too (their σmax is huge): a collapsed UV triangle.
    double total = 0, degenerate = 0;
    for (double a : degenerateAreas)
        total += a;
    degenerate = total;
    q.degenerate = degenerateAreas.size();
    std::vector<Weighted> stretch, anisotropy;
    double positive = 0, negative = 0, anisotropic = 0, offScale = 0;
    std::vector<const TriangleMap*> kept;
    for (const TriangleMap& m : maps) {
        total += m.area;
        const double uvArea = m.area / (m.sigmaMax * m.sigmaMin);
        if (median > 0 && uvArea * median * median < kDegenerateRatio * m.area) {
            ++q.degenerate;
            degenerate += m.area;
            continue;
        }
        kept.push_back(&m);
        (m.positiveUv ? positive : negative) += m.area;
    }
    const bool mostPositive = positive >= negative;
    for (const TriangleMap* m : kept) {
        const float aniso = float(m->sigmaMax / m->sigmaMin);
        const float scale = median > 0 ? float(std::sqrt(m->sigmaMax * m->sigmaMin) / median) : 1;
        const float l2 =
            median > 0
                ? float(std::sqrt((m->sigmaMax * m->sigmaMax + m->sigmaMin * m->sigmaMin) / 2) /
                        median)
                : 1;
        stretch.push_back({l2, m->area});
        anisotropy.push_back({aniso, m->area});
        if (aniso > kAnisotropic)
            anisotropic += m->area;
        if (scale > kOffScale || scale < 1 / kOffScale)
            offScale += m->area;
        if (m->positiveUv != mostPositive) {
            ++q.flipped;
            q.flippedArea += float(m->area);
        }
    }
    q.measured = kept.size();
    if (!(total > 0))
        return q;
    double bad = degenerate;
    for (const TriangleMap* m : kept) {
        const float aniso = float(m->sigmaMax / m->sigmaMin);
        const float scale = median > 0 ? float(std::sqrt(m->sigmaMax * m->sigmaMin) / median) : 1;
        if (aniso > kAnisotropic || scale > kOffScale || scale < 1 / kOffScale)
            bad += m->area;
    }
    const auto stretchAt = weightedPercentiles(std::move(stretch), std::array{0.5, 0.9});
    const auto anisotropyAt = weightedPercentiles(std::move(anisotropy), std::array{0.5, 0.9});
    q.medianStretch = stretchAt[0];
    q.p90Stretch = stretchAt[1];
    q.medianAnisotropy = anisotropyAt[0];
    q.p90Anisotropy = anisotropyAt[1];
    q.anisotropicArea = float(anisotropic / total);
    q.offScaleArea = float(offScale / total);
    q.flippedArea = float(double(q.flippedArea) / total);
    q.degenerateArea = float(degenerate / total);
    q.fitForAuto = q.measured > 0 && bad / total <= kUvAutoMaxBadArea;
    return q;
}

} // namespace hatch
