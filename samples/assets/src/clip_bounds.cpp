// poseBounds, join and clipBounds: boxes over poses, and over a whole animation clip.
#include "pose_bounds.hpp"
#include "pose_math.hpp"

#include <algorithm>
#include <limits>

namespace hatch::assets {

namespace {

/// Enough poses for any clip; past it the even samples still cover it.
constexpr size_t kMaxPoses = 4096;

bool empty(const Bounds& b) {
    return b.min[0] > b.max[0];
}

} // namespace

Bounds poseBounds(const Model& model, const std::vector<std::vector<float>>& palettes) {
    constexpr float kHuge = std::numeric_limits<float>::max();
    Bounds bounds{{kHuge, kHuge, kHuge}, {-kHuge, -kHuge, -kHuge}};
    for (size_t p = 0; p < model.parts.size(); ++p) {
        const MeshData& mesh = model.parts[p].mesh;
        const bool skinned = !mesh.skin.empty() && p < palettes.size() && !palettes[p].empty();
        for (size_t i = 0; i < mesh.vertices.size(); ++i) {
            const Vertex& v = mesh.vertices[i];
            const std::array<float, 3> position =
                skinned ? skinnedPosition(v, mesh.skin[i], palettes[p])
                        : std::array<float, 3>{v.position[0], v.position[1], v.position[2]};
            for (size_t c = 0; c < 3; ++c) {
                bounds.min[c] = std::min(bounds.min[c], position[c]);
                bounds.max[c] = std::max(bounds.max[c], position[c]);
            }
        }
    }
    return bounds;
}

Bounds join(const Bounds& a, const Bounds& b) {
    if (empty(a))
        return b;
    if (empty(b))
        return a;
    Bounds out;
    for (size_t c = 0; c < 3; ++c) {
        out.min[c] = std::min(a.min[c], b.min[c]);
        out.max[c] = std::max(a.max[c], b.max[c]);
    }
    return out;
}

Bounds clipBounds(const Model& model, std::optional<size_t> animation, uint32_t samples) {
    if (!animation || *animation >= model.skeleton.animations.size())
        return model.bounds;
    const Animation& clip = model.skeleton.animations[*animation];
    std::vector<double> times;
    const size_t even = std::min<size_t>(std::max<uint32_t>(samples, 1), kMaxPoses);
    for (size_t i = 0; i < even; ++i)
        times.push_back(clip.duration * double(i) / double(even));
    for (const NodeChannel& channel : clip.channels) {
        for (const VectorKey& key : channel.positions)
            times.push_back(key.time);
        for (const RotationKey& key : channel.rotations)
            times.push_back(key.time);
        for (const VectorKey& key : channel.scalings)
            times.push_back(key.time);
    }
    std::sort(times.begin(), times.end());
    times.erase(std::unique(times.begin(), times.end()), times.end());
    if (times.size() > kMaxPoses) { // keep an even spread of them
        std::vector<double> kept;
        for (size_t i = 0; i < kMaxPoses; ++i)
            kept.push_back(times[i * times.size() / kMaxPoses]);
        times = std::move(kept);
    }
    Bounds bounds = model.bounds;
    for (double t : times) {
        // A key at the very end of the clip would wrap to its start: sample just before it.
        const double at = clip.duration > 0 && t >= clip.duration ? clip.duration * (1 - 1e-9) : t;
        bounds = join(bounds, poseBounds(model, posePalettes(model, animation, at)));
    }
    return bounds;
}

} // namespace hatch::assets
