// White box: the model loader's convertSkin (samples/assets/src) on assimp meshes built by
// hand, for the malformed bone data that assimp's importers drop or never produce (NaN and
// negative weights, vertices out of range, missing arrays), and for weight bookkeeping.
#include "skin_convert.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

using namespace hatch;
using namespace hatch::assets;

namespace {

/// A mesh of `vertexCount` vertices (at the origin) and no faces; bones are added with
/// addBone. The aiMesh destructor frees the arrays.
struct HandMesh {
    aiMesh mesh;
    std::vector<aiBone*> bones;

    explicit HandMesh(unsigned vertexCount) {
        mesh.mNumVertices = vertexCount;
        mesh.mVertices = new aiVector3D[vertexCount];
    }

    void addBone(const std::string& name, const std::vector<aiVertexWeight>& weights) {
        auto* bone = new aiBone();
        bone->mName = aiString(name);
        bone->mNumWeights = unsigned(weights.size());
        bone->mWeights = new aiVertexWeight[weights.size()];
        std::copy(weights.begin(), weights.end(), bone->mWeights);
        bones.push_back(bone);
        delete[] mesh.mBones;
        mesh.mNumBones = unsigned(bones.size());
        mesh.mBones = new aiBone*[bones.size()];
        std::copy(bones.begin(), bones.end(), mesh.mBones);
    }
};

/// Nodes root > a > b, and c under the root.
const std::vector<Node> kNodes = {
    {"root", std::nullopt, {}}, {"a", 0, {}}, {"b", 1, {}}, {"c", 0, {}}};

Result<SkinConversion> convert(const HandMesh& hand, uint32_t meshNode = 0) {
    return convertSkin(hand.mesh, kNodes, nodeNames(kNodes), meshNode);
}

std::string errorOf(const HandMesh& hand) {
    auto converted = convert(hand);
    return converted.ok() ? std::string("(no error)") : converted.error().message;
}

TEST(AssetsSkinConvert, MalformedWeightsAreErrorsNamingTheBone) {
    const float nan = std::numeric_limits<float>::quiet_NaN();
    const float inf = std::numeric_limits<float>::infinity();
    struct Case {
        std::vector<aiVertexWeight> weights;
        std::string message;
    };
    const Case cases[] = {
        {{{0, 1.0f}, {3, 1.0f}}, "bone 'a' weights vertex 3 of a mesh of 3 vertices"},
        {{{0, nan}}, "bone 'a' has a weight that is not finite"},
        {{{1, inf}}, "bone 'a' has a weight that is not finite"},
        {{{2, -0.5f}}, "bone 'a' has a negative weight"},
    };
    for (const Case& c : cases) {
        HandMesh hand(3);
        hand.addBone("b", {{0, 1.0f}});
        hand.addBone("a", c.weights);
        EXPECT_EQ(errorOf(hand), c.message);
    }
}

TEST(AssetsSkinConvert, MissingBonesArraysAndNodesAreErrors) {
    HandMesh noNode(1);
    noNode.addBone("nowhere", {{0, 1.0f}});
    EXPECT_EQ(errorOf(noNode), "bone 'nowhere' has no node of its name");

    HandMesh noWeights(1);
    noWeights.addBone("a", {{0, 1.0f}});
    delete[] noWeights.mesh.mBones[0]->mWeights;
    noWeights.mesh.mBones[0]->mWeights = nullptr;
    EXPECT_EQ(errorOf(noWeights), "bone 'a' has no weight array");

    HandMesh nullBone(1);
    nullBone.addBone("a", {{0, 1.0f}});
    delete nullBone.mesh.mBones[0];
    nullBone.mesh.mBones[0] = nullptr;
    EXPECT_EQ(errorOf(nullBone), "bone 0 is missing");

    HandMesh badOffset(1);
    badOffset.addBone("a", {{0, 1.0f}});
    badOffset.mesh.mBones[0]->mOffsetMatrix.a4 = std::numeric_limits<float>::infinity();
    EXPECT_EQ(errorOf(badOffset), "bone 'a' has an offset matrix that is not finite");

    HandMesh tooMany(1);
    for (uint32_t b = 0; b <= kMaxJointsPerMesh; ++b)
        tooMany.addBone("a", {{0, 1.0f}});
    EXPECT_EQ(errorOf(tooMany), "1025 bones is more than the limit of 1024");
}

TEST(AssetsSkinConvert, WeightsOfOneBoneAddUpAndEveryVertexSumsToOne) {
    HandMesh hand(3);
    // Vertex 0: "a" twice (0.25 + 0.25) and "b" 1.5: normalised 0.25 / 0.75. Vertex 1: only
    // zero weights. Vertex 2: "c" 3.
    hand.addBone("a", {{0, 0.25f}, {0, 0.25f}, {1, 0.0f}});
    hand.addBone("b", {{0, 1.5f}});
    hand.addBone("c", {{2, 3.0f}});
    auto converted = convert(hand, 2); // the mesh hangs under b
    ASSERT_TRUE(converted.ok()) << converted.error().message;
    ASSERT_EQ(converted->joints.size(), 3u);
    EXPECT_EQ(converted->joints[0].node, 1u);
    EXPECT_EQ(converted->joints[1].node, 2u);
    EXPECT_EQ(converted->joints[2].node, 3u);
    ASSERT_EQ(converted->skin.size(), 3u);

    const VertexSkin& v0 = converted->skin[0];
    EXPECT_EQ(v0.joints[0], 1u);
    EXPECT_FLOAT_EQ(v0.weights[0], 0.75f);
    EXPECT_EQ(v0.joints[1], 0u);
    EXPECT_FLOAT_EQ(v0.weights[1], 0.25f);
    EXPECT_EQ(v0.weights[2] + v0.weights[3], 0.0f);

    const VertexSkin& v1 = converted->skin[1];
    EXPECT_EQ(v1.joints[0], 1u) << "no weight: the joint of the mesh's node, b";
    EXPECT_EQ(v1.weights[0], 1.0f);

    const VertexSkin& v2 = converted->skin[2];
    EXPECT_EQ(v2.joints[0], 2u);
    EXPECT_EQ(v2.weights[0], 1.0f);
}

TEST(AssetsSkinConvert, VertexWithoutWeightsFallsBackToTheShallowestJoint) {
    // The mesh's node (c) has no joint above it: the joint with the fewest ancestors, a
    // (depth 1) rather than b (depth 2), even though b comes first.
    HandMesh hand(2);
    hand.addBone("b", {{0, 1.0f}});
    hand.addBone("a", {{0, 1.0f}});
    auto converted = convert(hand, 3);
    ASSERT_TRUE(converted.ok()) << converted.error().message;
    EXPECT_EQ(converted->skin[1].joints[0], 1u);
    EXPECT_EQ(converted->skin[1].weights[0], 1.0f);
}

} // namespace
