// nodeLocals, nodeGlobals, jointPalette and posePalettes: a skeleton posed at a time.
#include "hatch/assets/model.hpp"

#include "pose_math.hpp"
#include "track_sample.hpp"

#include <cmath>

namespace hatch::assets {

namespace {

/// `seconds` wrapped into [0, duration); 0 for a clip of no duration.
double clipTime(const Animation& clip, double seconds) {
    if (!(clip.duration > 0))
        return 0;
    double time = std::fmod(seconds, clip.duration);
    if (time < 0)
        time += clip.duration;
    return time;
}

} // namespace

std::vector<Matrix4> nodeLocals(const Skeleton& skeleton, std::optional<size_t> animation,
                                double seconds) {
    std::vector<Matrix4> locals;
    locals.reserve(skeleton.nodes.size());
    for (const Node& node : skeleton.nodes)
        locals.push_back(node.local);
    if (!animation || *animation >= skeleton.animations.size() || !std::isfinite(seconds))
        return locals;
    const Animation& clip = skeleton.animations[*animation];
    const double time = clipTime(clip, seconds);
    for (const NodeChannel& channel : clip.channels) {
        if (channel.node >= locals.size())
            continue;
        locals[channel.node] = composeTransform(sampleVector(channel.positions, time, {0, 0, 0}),
                                                sampleRotation(channel.rotations, time),
                                                sampleVector(channel.scalings, time, {1, 1, 1}));
    }
    return locals;
}

std::vector<Matrix4> nodeGlobals(const Skeleton& skeleton, std::optional<size_t> animation,
                                 double seconds) {
    std::vector<Matrix4> globals = nodeLocals(skeleton, animation, seconds);
    for (size_t i = 0; i < globals.size(); ++i) {
        const std::optional<uint32_t> parent = skeleton.nodes[i].parent;
        if (parent && *parent < i) // parents come first: their globals are final
            globals[i] = multiply(globals[*parent], globals[i]);
    }
    return globals;
}

std::vector<float> jointPalette(std::span<const Joint> joints, std::span<const Matrix4> globals) {
    std::vector<float> palette;
    palette.reserve(joints.size() * 16);
    for (const Joint& joint : joints) {
        const Matrix4 m = joint.node < globals.size() ? multiply(globals[joint.node], joint.offset)
                                                      : identityMatrix();
        palette.insert(palette.end(), m.begin(), m.end());
    }
    return palette;
}

std::vector<std::vector<float>> posePalettes(const Model& model, std::optional<size_t> animation,
                                             double seconds) {
    const std::vector<Matrix4> globals = nodeGlobals(model.skeleton, animation, seconds);
    std::vector<std::vector<float>> palettes;
    palettes.reserve(model.parts.size());
    for (const Part& part : model.parts)
        palettes.push_back(part.joints.empty() ? std::vector<float>{}
                                               : jointPalette(part.joints, globals));
    return palettes;
}

} // namespace hatch::assets
