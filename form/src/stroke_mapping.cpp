#include "hatch/form/stroke_mapping.hpp"

#include "lapped_patches.hpp"
#include "welded_mesh.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <unordered_map>
#include <unordered_set>

namespace hatch::form {

using detail::kNoPatch;
using detail::Vec3;

namespace {

constexpr double kFieldConfidence = 2.0;
// At most half way from the carried frame to the field: following it fully bent the strokes of
// thin parts (the camel's legs and neck) into a width spread of 1.75 (p90 / median, target
// 1.5); half keeps 1.37 there (docs/form_mapping.md has the measurements).
constexpr double kMaxFieldFollowing = 0.5;

/// The two patches a triangle draws with (slot order) and where each corner's values come
/// from.
struct TriangleSlots {
    uint32_t patch[2] = {kNoPatch, kNoPatch};
};

TriangleSlots chooseSlots(const std::array<const detail::VertexPatches*, 3>& corners) {
    // Each patch's score: the sum of its weights at the corners.
    std::array<std::pair<uint32_t, float>, 3 * detail::kPatchesPerVertex> scores{};
    size_t count = 0;
    for (const detail::VertexPatches* c : corners) {
        if (!c)
            continue;
        for (const detail::PatchSample& s : *c) {
            if (s.patch == kNoPatch)
                continue;
            auto it = std::find_if(scores.begin(), scores.begin() + count,
                                   [&](const auto& e) { return e.first == s.patch; });
            if (it == scores.begin() + count)
                scores[count++] = {s.patch, s.weight};
            else
                it->second += s.weight;
        }
    }
    std::sort(scores.begin(), scores.begin() + count, [](const auto& a, const auto& b) {
        return a.second != b.second ? a.second > b.second : a.first < b.first;
    });
    TriangleSlots slots;
    for (size_t k = 0; k < std::min<size_t>(count, 2); ++k)
        slots.patch[k] = scores[k].first;
    // The lower patch id in slot 0, so that neighbouring triangles with the same pair agree
    // and share split vertices.
    if (slots.patch[1] != kNoPatch && slots.patch[1] < slots.patch[0])
        std::swap(slots.patch[0], slots.patch[1]);
    return slots;
}

const detail::PatchSample* find(const detail::VertexPatches* v, uint32_t patch) {
    if (!v || patch == kNoPatch)
        return nullptr;
    for (const detail::PatchSample& s : *v)
        if (s.patch == patch)
            return &s;
    return nullptr;
}

/// The share that the fragment shader's blend (weights to the 16th power, normalised) gives
/// weight `other` against `kept`.
double blendShare(double kept, double other) {
    const double r = other / kept;
    const double r2 = r * r, r4 = r2 * r2, r8 = r4 * r4, r16 = r8 * r8;
    return r16 / (1.0 + r16);
}

/// Drops the second slot of a triangle whose one slot has a blend share below `maxShare` at
/// all three corners, keeping the other slot alone (in slot 0). Both weights are linear over
/// the triangle, so where other <= r kept holds at the corners (kept > 0) it holds everywhere
/// on it, and the share, increasing in other / kept, stays below the bound at every fragment.
TriangleSlots dropNegligibleSlot(TriangleSlots slots,
                                 const std::array<const detail::VertexPatches*, 3>& corners,
                                 float maxShare) {
    if (slots.patch[1] == kNoPatch || !(maxShare > 0))
        return slots;
    for (int kept = 0; kept < 2; ++kept) {
        bool negligible = true;
        for (const detail::VertexPatches* c : corners) {
            const detail::PatchSample* k = find(c, slots.patch[kept]);
            const detail::PatchSample* o = find(c, slots.patch[1 - kept]);
            const double keptWeight = k ? k->weight : 0.0, otherWeight = o ? o->weight : 0.0;
            if (!(keptWeight > 0) || !(blendShare(keptWeight, otherWeight) < maxShare)) {
                negligible = false;
                break;
            }
        }
        if (negligible)
            return TriangleSlots{{slots.patch[kept], kNoPatch}};
    }
    return slots;
}

/// The second slot's weight at a vertex of a two-slot triangle where that patch has none: not
/// 0, which marks single-slot triangles, and so small that its 16th power is 0 in the shader.
constexpr float kAbsentSecondWeight = 1e-30f;

struct SplitKey {
    uint32_t vertex, patch0, patch1;
    bool operator==(const SplitKey& o) const {
        return vertex == o.vertex && patch0 == o.patch0 && patch1 == o.patch1;
    }
};
struct SplitHash {
    size_t operator()(const SplitKey& k) const {
        uint64_t h = 1469598103934665603ull;
        for (uint32_t b : {k.vertex, k.patch0, k.patch1})
            h = (h ^ b) * 1099511628211ull;
        return size_t(h);
    }
};

uint64_t pairKey(uint32_t vertex, uint32_t patch) {
    return uint64_t(vertex) << 32 | patch;
}

} // namespace

Result<StrokeMapping> buildStrokeMapping(const MeshData& mesh,
                                         const StrokeMappingOptions& options) {
    if (std::string problem = validateMesh(mesh); !problem.empty())
        return makeError("buildStrokeMapping: " + problem);
    if (!(options.patchSpacing > 0 && options.patchSpacing <= 1))
        return makeError("buildStrokeMapping: patchSpacing must lie in (0, 1]");
    if (!(options.maxNormalAngleDegrees > 0 && options.maxNormalAngleDegrees < 90))
        return makeError("buildStrokeMapping: maxNormalAngleDegrees must lie in (0, 90)");
    if (!(options.singleSlotShare >= 0 && options.singleSlotShare < 0.5f))
        return makeError("buildStrokeMapping: singleSlotShare must lie in [0, 0.5)");
    auto field = computeDirectionField(mesh, options.field);
    if (!field)
        return field.error();

    const detail::WeldedMesh welded = detail::weldMesh(mesh);
    std::vector<Vec3> weldedField(welded.positions.size(), Vec3::Zero());
    // How far field-aligned patches follow the field: kMaxFieldFollowing where the surface is
    // clearly anisotropic (|k1 - k2| × size at least kFieldConfidence), not at all where it is
    // flat or spherical.
    std::vector<double> confidence(welded.positions.size(), 0.0);
    for (size_t v = 0; v < mesh.vertices.size(); ++v)
        if (const uint32_t w = welded.weldOf[v]; w != detail::kNotWelded) {
            const auto& d = field->directions[v];
            weldedField[w] = Vec3(d[0], d[1], d[2]);
            confidence[w] =
                kMaxFieldFollowing * std::min(1.0, double(field->anisotropy[v]) / kFieldConfidence);
        }
    detail::PatchParameters params;
    params.spacing = double(options.patchSpacing) * welded.boundingSize;
    params.cosMaxNormalAngle =
        std::cos(double(options.maxNormalAngleDegrees) * std::numbers::pi / 180.0);
    params.seed = options.seed;
    params.fieldAligned = options.fieldAlignedPatches;
    params.matchPhase = options.phaseMatchedPatches;
    const detail::PatchLayout layout = detail::layPatches(welded, weldedField, confidence, params);

    StrokeMapping out;
    out.patchCount = layout.patchCount;
    MeshData& result = out.mesh;
    result.hasUvs = mesh.hasUvs;
    result.jointCount = mesh.jointCount;
    result.indices.reserve(mesh.indices.size());
    std::unordered_map<SplitKey, uint32_t, SplitHash> splits;
    splits.reserve(mesh.vertices.size() * 2);
    // A corner's coordinates in a patch that does not reach it, extrapolated once per (vertex,
    // patch) from a triangle neighbour that has it, so every triangle sees the same value.
    std::unordered_map<uint64_t, Eigen::Vector2d> extrapolated;
    auto patchesOf = [&](uint32_t inputVertex) -> const detail::VertexPatches* {
        const uint32_t w = welded.weldOf[inputVertex];
        return w == detail::kNotWelded ? nullptr : &layout.vertices[w];
    };
    // Corner k's coordinates in `patch`, which does not reach it (cached, see above).
    auto extrapolate = [&](const std::array<uint32_t, 3>& corner,
                           const std::array<const detail::VertexPatches*, 3>& patches, int k,
                           uint32_t patch) -> const Eigen::Vector2d& {
        const uint64_t pk = pairKey(welded.weldOf[corner[k]], patch);
        auto cached = extrapolated.find(pk);
        if (cached != extrapolated.end())
            return cached->second;
        Eigen::Vector2d uv = Eigen::Vector2d::Zero();
        for (int o = 0; o < 3; ++o)
            if (const detail::PatchSample* known = find(patches[o], patch)) {
                const Vec3 n = welded.normals[welded.weldOf[corner[o]]];
                const Vec3 edge = welded.positions[welded.weldOf[corner[k]]] -
                                  welded.positions[welded.weldOf[corner[o]]];
                uv = known->coords +
                     Eigen::Vector2d(edge.dot(known->tangent), edge.dot(n.cross(known->tangent)));
                break;
            }
        return extrapolated.emplace(pk, uv).first->second;
    };
    // The split vertices that two slots on every triangle would make: extrapolating where they
    // are made, in the same order, keeps the two-slot triangles' coordinates what they are
    // without dropping (the first triangle to need a value decides which corner it comes
    // from).
    std::unordered_set<SplitKey, SplitHash> twoSlotSplits;
    for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
        const std::array<uint32_t, 3> corner{mesh.indices[t], mesh.indices[t + 1],
                                             mesh.indices[t + 2]};
        const std::array<const detail::VertexPatches*, 3> patches{
            patchesOf(corner[0]), patchesOf(corner[1]), patchesOf(corner[2])};
        const TriangleSlots chosen = chooseSlots(patches);
        const TriangleSlots slots = dropNegligibleSlot(chosen, patches, options.singleSlotShare);
        if (slots.patch[1] == kNoPatch)
            ++out.singleSlotTriangles;
        if (options.singleSlotShare > 0)
            for (int k = 0; k < 3; ++k)
                if (twoSlotSplits.insert(SplitKey{corner[k], chosen.patch[0], chosen.patch[1]})
                        .second &&
                    patches[k])
                    for (uint32_t patch : chosen.patch)
                        if (patch != kNoPatch && !find(patches[k], patch))
                            extrapolate(corner, patches, k, patch);
        for (int k = 0; k < 3; ++k) {
            const SplitKey key{corner[k], slots.patch[0], slots.patch[1]};
            auto [it, inserted] = splits.emplace(key, uint32_t(result.vertices.size()));
            result.indices.push_back(it->second);
            if (!inserted)
                continue;
            VertexPatchCoords coords;
            coords.weights[0] = coords.weights[1] = 0;
            for (int s = 0; s < 2; ++s) {
                const uint32_t patch = slots.patch[s];
                if (patch == kNoPatch) {
                    coords.coords[2 * s] = coords.coords[0];
                    coords.coords[2 * s + 1] = coords.coords[1];
                    continue;
                }
                Eigen::Vector2d uv = Eigen::Vector2d::Zero();
                if (const detail::PatchSample* own = find(patches[k], patch)) {
                    uv = own->coords;
                    coords.weights[s] = own->weight;
                } else if (patches[k]) {
                    uv = extrapolate(corner, patches, k, patch);
                }
                coords.coords[2 * s] = float(uv.x());
                coords.coords[2 * s + 1] = float(uv.y());
            }
            if (coords.weights[0] + coords.weights[1] <= 0) // neither patch reaches here
                coords.weights[0] = coords.weights[1] = 1e-3f;
            if (slots.patch[1] == kNoPatch) // single-slot triangles: exactly 0
                coords.weights[1] = 0;
            else
                coords.weights[1] = std::max(coords.weights[1], kAbsentSecondWeight);
            result.vertices.push_back(mesh.vertices[corner[k]]);
            result.patchCoords.push_back(coords);
            out.sourceVertex.push_back(corner[k]);
            if (!mesh.skin.empty())
                result.skin.push_back(mesh.skin[corner[k]]);
            if (!mesh.colors.empty())
                result.colors.push_back(mesh.colors[corner[k]]);
        }
    }
    out.field = std::move(*field);
    return out;
}

} // namespace hatch::form
