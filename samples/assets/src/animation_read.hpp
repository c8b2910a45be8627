// readAnimations: assimp's animation clips as hatch::assets::Animation, times in seconds.
#pragma once

#include "node_walk.hpp"

#include "hatch/assets/skeleton.hpp"
#include "hatch/result.hpp"

#include <assimp/scene.h>

#include <vector>

namespace hatch::assets {

/// Every clip of `scene`, its channels tied to `nodes` by name (the first node of each name;
/// a channel whose node does not exist is dropped). Times are converted from ticks with the
/// clip's mTicksPerSecond, 25 when the file leaves it 0 (as assimp's documentation
/// suggests). Keys are sorted by time; a track without keys gets one key of the node's rest
/// value. Rotation keys are normalised. Fails, naming the clip, on a missing clip, channel
/// or key array, a negative or non-finite rate or duration, a key time or value that is not
/// finite, or a rotation key of no length.
/// Every clip; each channel drives the node channelNode picks for its name (`isJoint` and
/// `holdsMesh` indexed by node), channels of names no node has are dropped.
Result<std::vector<Animation>> readAnimations(const aiScene& scene, const std::vector<Node>& nodes,
                                              const std::vector<bool>& isJoint,
                                              const std::vector<bool>& holdsMesh);

} // namespace hatch::assets
