#include "lapped_patches.hpp"

#include "patch_flattening.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <deque>
#include <queue>
#include <random>

namespace hatch::form::detail {

namespace {

double smooth(double x) {
    x = std::clamp(x, 0.0, 1.0);
    return x * x * (3.0 - 2.0 * x);
}

/// Among d, n × d, -d and -n × d, the one closest to `reference`.
Vec3 combed(const Vec3& d, const Vec3& n, const Vec3& reference) {
    const Vec3 candidates[4] = {d, n.cross(d), -d, -n.cross(d)};
    int best = 0;
    for (int k = 1; k < 4; ++k)
        if (candidates[k].dot(reference) > candidates[best].dot(reference))
            best = k;
    return candidates[best];
}

/// `t` carried into the tangent plane of unit normal `n` (projected and normalised).
Vec3 carried(const Vec3& t, const Vec3& n, const Vec3& fallback) {
    const Vec3 p = t - n * n.dot(t);
    return p.norm() > 1e-9 ? p.normalized() : fallback;
}

void keepStrongest(VertexPatches& slots, const PatchSample& s) {
    int weakest = 0;
    for (int k = 1; k < kPatchesPerVertex; ++k)
        if (slots[k].patch == kNoPatch ||
            (slots[weakest].patch != kNoPatch && slots[k].weight < slots[weakest].weight))
            weakest = k;
    if (slots[weakest].patch != kNoPatch && slots[weakest].weight >= s.weight)
        return;
    slots[weakest] = s;
    std::sort(slots.begin(), slots.end(), [](const PatchSample& a, const PatchSample& b) {
        if ((a.patch == kNoPatch) != (b.patch == kNoPatch))
            return b.patch == kNoPatch;
        return a.weight > b.weight;
    });
}

struct Visit {
    double distance;
    uint32_t vertex, parent;
    bool operator>(const Visit& o) const { return distance > o.distance; }
};

} // namespace

PatchLayout layPatches(const WeldedMesh& mesh, const std::vector<Vec3>& field,
                       const std::vector<double>& confidence, const PatchParameters& params) {
    const size_t n = mesh.positions.size();
    PatchLayout layout;
    layout.vertices.assign(n, VertexPatches{});
    std::vector<char> covered(n, 0);
    std::vector<double> distance(n, 0);
    std::vector<uint32_t> stamp(n, kNoPatch);
    std::vector<Vec3> frameX(n), frameY(n);
    std::vector<Eigen::Vector2d> coords(n);
    std::mt19937 random(params.seed);
    std::uniform_real_distribution<double> offsetDistribution(0.0, 8.0 * mesh.boundingSize);
    const double radius = 2.0 * params.spacing;
    std::deque<uint32_t> frontier;
    size_t scan = 0;
    std::vector<uint32_t> scratch(n, kNoPatch);
    std::vector<uint32_t> members;
    std::vector<float> weights;

    while (true) {
        // The next centre: an uncovered vertex on the covered region's front, or the first
        // uncovered one (a new component).
        uint32_t centre = kNoPatch;
        while (!frontier.empty() && centre == kNoPatch) {
            if (!covered[frontier.front()])
                centre = frontier.front();
            frontier.pop_front();
        }
        while (centre == kNoPatch && scan < n) {
            if (!covered[scan])
                centre = uint32_t(scan);
            ++scan;
        }
        if (centre == kNoPatch)
            break;
        const uint32_t patch = layout.patchCount++;
        const Vec3& nc = mesh.normals[centre];
        // Comb: the representative closest to the strongest patch already here.
        Vec3 x = carried(field[centre], nc, anyPerpendicular(nc));
        if (layout.vertices[centre][0].patch != kNoPatch)
            x = combed(x, nc, layout.vertices[centre][0].tangent);
        Eigen::Vector2d offset(offsetDistribution(random), offsetDistribution(random));
        // Phase matching: the new patch starts, at its centre, where the strongest patch there
        // is, so that its strokes (aligned by the combing) continue that patch's.
        if (params.matchPhase && layout.vertices[centre][0].patch != kNoPatch)
            offset = layout.vertices[centre][0].coords;

        std::priority_queue<Visit, std::vector<Visit>, std::greater<Visit>> queue;
        queue.push({0.0, centre, centre});
        distance[centre] = 0;
        stamp[centre] = patch;
        std::vector<uint32_t> done;
        members.clear();
        weights.clear();
        while (!queue.empty()) {
            const Visit visit = queue.top();
            queue.pop();
            const uint32_t v = visit.vertex;
            if (visit.distance > distance[v] || stamp[v] != patch)
                continue;
            distance[v] = -1 - visit.distance; // settled (negative), remembering the distance
            const Vec3& nv = mesh.normals[v];
            if (v == centre) {
                frameX[v] = x;
                coords[v] = offset;
            } else {
                const uint32_t p = visit.parent;
                const Vec3 edge = mesh.positions[v] - mesh.positions[p];
                coords[v] = coords[p] + Eigen::Vector2d(edge.dot(frameX[p]), edge.dot(frameY[p]));
                frameX[v] = carried(frameX[p], nv, anyPerpendicular(nv));
            }
            frameY[v] = nv.cross(frameX[v]);
            const double facing = nv.dot(nc);
            const double weight =
                smooth(1.0 - visit.distance / radius) *
                smooth((facing - params.cosMaxNormalAngle) / (1.0 - params.cosMaxNormalAngle));
            members.push_back(v);
            weights.push_back(float(weight));
            if (visit.distance < params.spacing && weight >= 0.25)
                covered[v] = 1;
            if (visit.distance >= params.spacing && visit.distance < 1.6 * params.spacing)
                done.push_back(v);
            if (facing <= params.cosMaxNormalAngle)
                continue; // the patch stops where the surface turns away
            for (uint32_t k = mesh.ringStart[v]; k < mesh.ringStart[v + 1]; ++k) {
                const uint32_t j = mesh.ringVertex[k];
                const double d = visit.distance + (mesh.positions[j] - mesh.positions[v]).norm();
                if (d >= radius)
                    continue;
                if (stamp[j] == patch && distance[j] <= d)
                    continue; // settled (negative) or already queued nearer
                stamp[j] = patch;
                distance[j] = d;
                queue.push({d, j, v});
            }
        }
        FlattenedPatch flat;
        if (params.fieldAligned)
            flat = flattenAlongField(mesh, field, confidence, members, frameX, offset, scratch);
        for (size_t k = 0; k < members.size(); ++k) {
            if (weights[k] <= 0)
                continue;
            const uint32_t v = members[k];
            const PatchSample sample =
                flat.coords.empty() ? PatchSample{patch, weights[k], coords[v], frameX[v]}
                                    : PatchSample{patch, weights[k], flat.coords[k], flat.axis[k]};
            keepStrongest(layout.vertices[v], sample);
        }
        frontier.insert(frontier.end(), done.begin(), done.end());
    }
    return layout;
}

} // namespace hatch::form::detail
