// readAnimations: each clip's rate and duration, then each channel's three tracks.
#include "animation_read.hpp"

#include "ai_matrix.hpp"

#include <algorithm>
#include <cmath>

namespace hatch::assets {

namespace {

/// assimp's documented default when a file gives no rate.
constexpr double kDefaultTicksPerSecond = 25.0;

struct RestValues {
    std::array<float, 3> position;
    std::array<float, 4> rotation;
    std::array<float, 3> scaling;
};

RestValues restValues(const Node& node) {
    aiVector3D scaling, position;
    aiQuaternion rotation;
    toAiMatrix(node.local).Decompose(scaling, rotation, position);
    return {{position.x, position.y, position.z},
            {rotation.x, rotation.y, rotation.z, rotation.w},
            {scaling.x, scaling.y, scaling.z}};
}

bool finite(const aiVector3D& v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

Result<std::vector<VectorKey>> vectorTrack(const aiVectorKey* keys, unsigned count, double rate,
                                           const std::array<float, 3>& rest,
                                           const std::string& what) {
    if (count > 0 && !keys)
        return makeError(what + " keys are missing");
    std::vector<VectorKey> track;
    for (unsigned k = 0; k < count; ++k) {
        const aiVectorKey& key = keys[k];
        const double time = key.mTime / rate;
        if (!std::isfinite(time) || !finite(key.mValue))
            return makeError(what + " key " + std::to_string(k) + " is not finite");
        track.push_back({time, {key.mValue.x, key.mValue.y, key.mValue.z}});
    }
    if (track.empty())
        track.push_back({0, rest});
    std::stable_sort(track.begin(), track.end(),
                     [](const VectorKey& a, const VectorKey& b) { return a.time < b.time; });
    return track;
}

Result<std::vector<RotationKey>> rotationTrack(const aiQuatKey* keys, unsigned count, double rate,
                                               const std::array<float, 4>& rest,
                                               const std::string& what) {
    if (count > 0 && !keys)
        return makeError(what + " keys are missing");
    std::vector<RotationKey> track;
    for (unsigned k = 0; k < count; ++k) {
        const aiQuatKey& key = keys[k];
        const aiQuaternion& q = key.mValue;
        const double time = key.mTime / rate;
        const double length = std::sqrt(double(q.x) * q.x + double(q.y) * q.y + double(q.z) * q.z +
                                        double(q.w) * q.w);
        if (!std::isfinite(time) || !std::isfinite(length))
            return makeError(what + " key " + std::to_string(k) + " is not finite");
        if (length < 1e-12)
            return makeError(what + " key " + std::to_string(k) + " has no length");
        track.push_back(
            {time,
             {float(q.x / length), float(q.y / length), float(q.z / length), float(q.w / length)}});
    }
    if (track.empty())
        track.push_back({0, rest});
    std::stable_sort(track.begin(), track.end(),
                     [](const RotationKey& a, const RotationKey& b) { return a.time < b.time; });
    return track;
}

template <size_t N> bool near(const std::array<float, N>& a, const std::array<float, N>& b) {
    for (size_t i = 0; i < N; ++i)
        if (std::abs(a[i] - b[i]) > 1e-6f)
            return false;
    return true;
}

/// A track of one key that holds a namesake's rest value but not the node's own: the importer
/// filled in a track the file does not animate from the first node of that name (assimp's
/// glTF importer does), so it gets the node's own rest value.
template <class Key, size_t N>
void restoreOwnRest(std::vector<Key>& track, const std::array<float, N>& own,
                    const std::vector<std::array<float, N>>& namesakes) {
    if (track.size() != 1 || near(track[0].value, own))
        return;
    for (const auto& other : namesakes)
        if (near(track[0].value, other)) {
            track[0].value = own;
            return;
        }
}

Result<NodeChannel> readChannel(const aiNodeAnim& source, uint32_t node,
                                const std::vector<Node>& nodes, double rate,
                                const std::string& what) {
    const RestValues rest = restValues(nodes[node]);
    NodeChannel channel;
    channel.node = node;
    auto positions = vectorTrack(source.mPositionKeys, source.mNumPositionKeys, rate, rest.position,
                                 what + " position");
    if (!positions)
        return positions.error();
    auto rotations = rotationTrack(source.mRotationKeys, source.mNumRotationKeys, rate,
                                   rest.rotation, what + " rotation");
    if (!rotations)
        return rotations.error();
    auto scalings = vectorTrack(source.mScalingKeys, source.mNumScalingKeys, rate, rest.scaling,
                                what + " scaling");
    if (!scalings)
        return scalings.error();
    channel.positions = std::move(*positions);
    channel.rotations = std::move(*rotations);
    channel.scalings = std::move(*scalings);
    std::vector<std::array<float, 3>> positionsOfNamesakes, scalingsOfNamesakes;
    std::vector<std::array<float, 4>> rotationsOfNamesakes;
    for (size_t i = 0; i < nodes.size(); ++i)
        if (i != node && nodes[i].name == nodes[node].name) {
            const RestValues other = restValues(nodes[i]);
            positionsOfNamesakes.push_back(other.position);
            rotationsOfNamesakes.push_back(other.rotation);
            scalingsOfNamesakes.push_back(other.scaling);
        }
    restoreOwnRest(channel.positions, rest.position, positionsOfNamesakes);
    restoreOwnRest(channel.rotations, rest.rotation, rotationsOfNamesakes);
    restoreOwnRest(channel.scalings, rest.scaling, scalingsOfNamesakes);
    return channel;
}

Result<Animation> readAnimation(const aiAnimation& source, unsigned index,
                                const std::vector<Node>& nodes, const std::vector<bool>& isJoint,
                                const std::vector<bool>& holdsMesh) {
    Animation clip;
    clip.name = source.mName.C_Str();
    const std::string what = "animation " + std::to_string(index) + " ('" + clip.name + "')";
    if (!std::isfinite(source.mTicksPerSecond) || source.mTicksPerSecond < 0)
        return makeError(what + " has a rate that is negative or not finite");
    const double rate =
        source.mTicksPerSecond > 0 ? source.mTicksPerSecond : kDefaultTicksPerSecond;
    clip.duration = source.mDuration / rate;
    if (!std::isfinite(clip.duration) || clip.duration < 0)
        return makeError(what + " has a duration that is negative or not finite");
    if (source.mNumChannels > 0 && !source.mChannels)
        return makeError(what + " has no channel array");
    for (unsigned c = 0; c < source.mNumChannels; ++c) {
        const aiNodeAnim* channel = source.mChannels[c];
        if (!channel)
            return makeError(what + " channel " + std::to_string(c) + " is missing");
        const std::optional<uint32_t> node =
            channelNode(channel->mNodeName.C_Str(), nodes, isJoint, holdsMesh);
        if (!node)
            continue; // it animates nothing
        auto read = readChannel(*channel, *node, nodes, rate,
                                what + " node '" + channel->mNodeName.C_Str() + "'");
        if (!read)
            return read.error();
        clip.channels.push_back(std::move(*read));
    }
    return clip;
}

} // namespace

Result<std::vector<Animation>> readAnimations(const aiScene& scene, const std::vector<Node>& nodes,
                                              const std::vector<bool>& isJoint,
                                              const std::vector<bool>& holdsMesh) {
    std::vector<Animation> clips;
    if (scene.mNumAnimations > 0 && !scene.mAnimations)
        return makeError("the animation array is missing");
    for (unsigned a = 0; a < scene.mNumAnimations; ++a) {
        if (!scene.mAnimations[a])
            return makeError("animation " + std::to_string(a) + " is missing");
        auto clip = readAnimation(*scene.mAnimations[a], a, nodes, isJoint, holdsMesh);
        if (!clip)
            return clip.error();
        clips.push_back(std::move(*clip));
    }
    return clips;
}

} // namespace hatch::assets
