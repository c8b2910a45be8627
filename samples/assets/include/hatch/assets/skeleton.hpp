// Skeletal animation without assimp: a model's node hierarchy, its animation clips, and the
// joint palettes (hatch::DrawItem::joints) of its skinned parts at any time of a clip.
//
// Conventions. Matrices are column-major 4×4 (element row r, column c at c * 4 + r), like
// DrawItem::model. "Model space" is the space loadModel flattens rigid parts into: the root
// node's space, every node transform from the root down applied. A node's global transform
// (nodeGlobals) takes its local space into model space.
//
// Linear blend skinning. A skinned part keeps its vertices in the bind pose, in mesh space,
// and has one Joint per bone of its mesh; joint j's palette matrix is
//
//     palette[j] = global(joints[j].node, at time t) × joints[j].offset
//
// where the offset (assimp's aiBone::mOffsetMatrix, glTF's inverse bind matrix) takes a
// mesh-space bind-pose vertex into the joint's local space. The palette therefore maps
// bind-pose vertices straight into model space, the space of the model's rigid parts: draw
// every part of one model, rigid or skinned, with the same DrawItem::model matrix and they
// line up in the rest pose. The transform of the node that holds a skinned mesh does not
// move it (as glTF specifies, and as assimp's offset matrices assume).
//
// Limitation: rigid parts are flattened in the rest pose, so a rigid part under an animated
// node (a prop in a hand) does not follow the clip, and node animation without skins moves
// nothing.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace hatch::assets {

/// A column-major 4×4 matrix.
using Matrix4 = std::array<float, 16>;

/// One node of the hierarchy, as loaded: the same assimp node reached along two paths is two
/// Nodes.
struct Node {
    std::string name;
    std::optional<uint32_t> parent; ///< index into Skeleton::nodes, always below this node's
    Matrix4 local{};                ///< the rest transform, relative to the parent
};

/// A joint of a skinned part: the node that moves it and its offset (inverse bind) matrix.
struct Joint {
    uint32_t node = 0; ///< index into Skeleton::nodes
    Matrix4 offset{};  ///< mesh space (bind pose) to the joint node's local space
};

/// A key of a position or scaling track; time in seconds from the start of the clip.
struct VectorKey {
    double time = 0;
    std::array<float, 3> value{};
};

/// A key of a rotation track: a unit quaternion (x, y, z, w).
struct RotationKey {
    double time = 0;
    std::array<float, 4> value{0, 0, 0, 1};
};

/// The animation of one node. Every track has at least one key, its keys sorted by time; a
/// track the file does not animate holds the node's rest value.
struct NodeChannel {
    uint32_t node = 0; ///< index into Skeleton::nodes
    std::vector<VectorKey> positions;
    std::vector<RotationKey> rotations;
    std::vector<VectorKey> scalings;
};

/// An animation clip. Nodes without a channel keep their rest transform.
struct Animation {
    std::string name;
    double duration = 0; ///< seconds (assimp ticks / ticks per second; 25 per second if unset)
    std::vector<NodeChannel> channels;
};

struct Skeleton {
    std::vector<Node> nodes; ///< parents before children
    std::vector<Animation> animations;
};

/// The local transform of every node at `seconds` into clip `animation` (nullopt: the rest
/// pose). Time wraps: the clip is sampled at `seconds` modulo its duration (0 for a clip of
/// no duration). Within a track, positions and scalings interpolate linearly and rotations
/// by slerp between the keys around the time; before the first key and after the last the
/// track holds that key's value. Local transforms are translation × rotation × scaling. An
/// `animation` out of range, or a time that is not finite, poses the rest pose.
std::vector<Matrix4> nodeLocals(const Skeleton& skeleton, std::optional<size_t> animation,
                                double seconds);

/// The global (model-space) transform of every node, from its local transform (nodeLocals)
/// and its parents'.
std::vector<Matrix4> nodeGlobals(const Skeleton& skeleton, std::optional<size_t> animation,
                                 double seconds);

/// The palette of `joints` (16 floats per joint, DrawItem::joints): globals[node] × offset,
/// with `globals` from nodeGlobals. A joint whose node is out of range gets the identity.
std::vector<float> jointPalette(std::span<const Joint> joints, std::span<const Matrix4> globals);

} // namespace hatch::assets
