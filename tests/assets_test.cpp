// hatch::assets::loadModel on the small hand-made models of tests/models (see
// tests/models/make_models.py for the binary ones): every format, external and embedded
// textures, upright UVs, flattened node transforms, meshes without UVs, skinned meshes and
// their animation clips (posePalettes), and bad input.
#include "hatch/assets/model.hpp"

#include "process_runner.hpp"
#include "test_paths.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

using namespace hatch;
using namespace hatch::assets;
namespace fs = std::filesystem;

namespace {

using hatch::test::contains;
using hatch::test::writeText;

std::string modelPath(const std::string& name) {
    return test::dataDir() + "/models/" + name;
}

using Vec3 = std::array<float, 3>;

Vec3 positionOf(const Vertex& v) {
    return {v.position[0], v.position[1], v.position[2]};
}

Vec3 normalOf(const Vertex& v) {
    return {v.normal[0], v.normal[1], v.normal[2]};
}

void expectNear(const Vec3& actual, const Vec3& expected, const std::string& what) {
    for (size_t c = 0; c < 3; ++c)
        EXPECT_NEAR(actual[c], expected[c], 1e-5f) << what << " component " << c;
}

/// The vertex at `position` (there may be several: the first).
std::optional<Vertex> vertexAt(const MeshData& mesh, const Vec3& position) {
    for (const Vertex& v : mesh.vertices) {
        const Vec3 p = positionOf(v);
        if (std::abs(p[0] - position[0]) < 1e-5f && std::abs(p[1] - position[1]) < 1e-5f &&
            std::abs(p[2] - position[2]) < 1e-5f)
            return v;
    }
    return std::nullopt;
}

/// The RGBA texel that (u, v) falls in, v = 0 at the top row (nearest, clamped).
std::array<uint8_t, 4> texelAt(const Texture& texture, float u, float v) {
    auto index = [](float t, uint32_t size) {
        return std::min(uint32_t(std::max(0.0f, t) * float(size)), size - 1);
    };
    const size_t at = (size_t(index(v, texture.height)) * texture.width + index(u, texture.width));
    return {texture.rgba[at * 4], texture.rgba[at * 4 + 1], texture.rgba[at * 4 + 2],
            texture.rgba[at * 4 + 3]};
}

constexpr std::array<uint8_t, 4> kRed = {255, 0, 0, 255};
constexpr std::array<uint8_t, 4> kGreen = {0, 255, 0, 255};
constexpr std::array<uint8_t, 4> kBlue = {0, 0, 255, 255};
constexpr std::array<uint8_t, 4> kYellow = {255, 255, 0, 255};

/// Every triangle's winding agrees with its vertex normals: counter-clockwise from the front.
void expectFrontFacesCounterClockwise(const MeshData& mesh, const std::string& what) {
    for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
        const Vec3 a = positionOf(mesh.vertices[mesh.indices[t]]);
        const Vec3 b = positionOf(mesh.vertices[mesh.indices[t + 1]]);
        const Vec3 c = positionOf(mesh.vertices[mesh.indices[t + 2]]);
        const Vec3 e1 = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
        const Vec3 e2 = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
        const Vec3 face = {e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2],
                           e1[0] * e2[1] - e1[1] * e2[0]};
        const Vec3 n = normalOf(mesh.vertices[mesh.indices[t]]);
        EXPECT_GT(face[0] * n[0] + face[1] * n[1] + face[2] * n[2], 0.0f)
            << what << " triangle " << t / 3;
    }
}

// --- every format: the textured quad ---

struct QuadCase {
    std::string file;
    float z;                        ///< the quad's plane after the file's node transform
    std::array<float, 4> baseColor; ///< from the material
    bool embeddedTexture;
};

void PrintTo(const QuadCase& c, std::ostream* os) {
    *os << c.file;
}

class TexturedQuad : public testing::TestWithParam<QuadCase> {};

// The image is red top left, green top right, blue bottom left, yellow bottom right; every
// file maps it upright onto the quad (the image's top at +Y), each in its format's own UV
// convention (glTF and DirectX: v = 0 at the top; OBJ and Collada: at the bottom).
TEST_P(TexturedQuad, LoadsUprightWithItsTexture) {
    const QuadCase& c = GetParam();
    auto model = loadModel(modelPath(c.file));
    ASSERT_TRUE(model.ok()) << model.error().message;
    ASSERT_EQ(model->parts.size(), 1u);
    const Part& part = model->parts[0];
    EXPECT_EQ(validateMesh(part.mesh), "");
    EXPECT_EQ(triangleCount(part.mesh), 2u);
    EXPECT_TRUE(part.mesh.hasUvs);
    for (size_t i = 0; i < 4; ++i)
        EXPECT_NEAR(part.baseColor[i], c.baseColor[i], 1e-6f) << i;

    ASSERT_EQ(model->textures.size(), 1u);
    ASSERT_EQ(part.texture, std::optional<uint32_t>(0));
    const Texture& texture = model->textures[0];
    ASSERT_EQ(texture.width, 2u);
    ASSERT_EQ(texture.height, 2u);
    ASSERT_EQ(texture.rgba.size(), 16u);
    // Top row first.
    EXPECT_EQ(texelAt(texture, 0.25f, 0.25f), kRed);
    EXPECT_EQ(texelAt(texture, 0.75f, 0.75f), kYellow);
    EXPECT_EQ(contains(texture.source, "embedded"), c.embeddedTexture) << texture.source;

    const std::array<std::pair<Vec3, std::array<uint8_t, 4>>, 4> corners = {{
        {{-1, 1, c.z}, kRed},
        {{1, 1, c.z}, kGreen},
        {{-1, -1, c.z}, kBlue},
        {{1, -1, c.z}, kYellow},
    }};
    for (const auto& [position, color] : corners) {
        const std::optional<Vertex> v = vertexAt(part.mesh, position);
        ASSERT_TRUE(v) << "no vertex at " << position[0] << "," << position[1];
        // Just inside the corner, so the nearest texel is the corner's.
        const float u = 0.5f + 0.9f * (v->uv[0] - 0.5f);
        const float w = 0.5f + 0.9f * (v->uv[1] - 0.5f);
        EXPECT_EQ(texelAt(texture, u, w), color) << "corner " << position[0] << "," << position[1]
                                                 << " has uv " << v->uv[0] << "," << v->uv[1];
        expectNear(normalOf(*v), {0, 0, 1}, "normal");
        EXPECT_NEAR(v->tangent[0], 1.0f, 1e-5f) << "the tangent runs along +u = +X";
    }
    expectFrontFacesCounterClockwise(part.mesh, c.file);

    expectNear(model->bounds.min, {-1, -1, c.z}, "bounds.min");
    expectNear(model->bounds.max, {1, 1, c.z}, "bounds.max");
    EXPECT_NEAR(model->bounds.largestSide(), 2.0f, 1e-6f);
    expectNear(model->bounds.center(), {0, 0, c.z}, "bounds.center");
}

INSTANTIATE_TEST_SUITE_P(Assets, TexturedQuad,
                         testing::Values(QuadCase{"quad.obj", 0, {0.8f, 0.6f, 0.4f, 1}, false},
                                         QuadCase{"quad.gltf", 0, {0.8f, 0.6f, 0.4f, 1}, false},
                                         QuadCase{
                                             "quad_embedded.gltf", 0, {0.8f, 0.6f, 0.4f, 1}, true},
                                         QuadCase{"quad.glb", 0, {0.8f, 0.6f, 0.4f, 1}, true},
                                         QuadCase{"quad.dae", -3, {1, 1, 1, 1}, false},
                                         QuadCase{"quad.x", 0, {0.8f, 0.6f, 0.4f, 1}, false}),
                         [](const testing::TestParamInfo<QuadCase>& param) {
                             std::string name = param.param.file;
                             for (char& ch : name)
                                 if (ch == '.')
                                     ch = '_';
                             return name;
                         });

// --- node transforms, meshes without UVs ---

const Part* partNamed(const Model& model, const std::string& name) {
    for (const Part& part : model.parts)
        if (part.name == name)
            return &part;
    return nullptr;
}

// hierarchy.gltf: the quad under parent (translate 2,0,0, scale 2) as childA (no transform)
// and childB (translate 0,0,1, rotate 90 degrees about +Y), and at the root as mirrored
// (translate 0,5,0, scale -1,1,1).
TEST(Assets, NodeTransformsAreFlattenedIntoPositionsAndNormals) {
    auto model = loadModel(modelPath("hierarchy.gltf"));
    ASSERT_TRUE(model.ok()) << model.error().message;
    ASSERT_EQ(model->parts.size(), 3u);
    EXPECT_TRUE(model->textures.empty());
    for (const Part& part : model->parts) {
        EXPECT_EQ(validateMesh(part.mesh), "") << part.name;
        EXPECT_FALSE(part.mesh.hasUvs) << part.name;
        EXPECT_FALSE(part.texture) << part.name;
        EXPECT_EQ(part.baseColor, (std::array<float, 4>{1, 0.5f, 0, 1})) << part.name;
        expectFrontFacesCounterClockwise(part.mesh, part.name);
    }

    const Part* a = partNamed(*model, "childA");
    ASSERT_TRUE(a);
    EXPECT_TRUE(vertexAt(a->mesh, {0, -2, 0})) << "(-1,-1,0) scaled by 2, moved by 2,0,0";
    EXPECT_TRUE(vertexAt(a->mesh, {4, 2, 0}));
    expectNear(normalOf(a->mesh.vertices[0]), {0, 0, 1}, "childA normal");

    const Part* b = partNamed(*model, "childB");
    ASSERT_TRUE(b);
    EXPECT_TRUE(vertexAt(b->mesh, {2, -2, 4})) << "(-1,-1,0) rotated, moved, scaled, moved";
    EXPECT_TRUE(vertexAt(b->mesh, {2, 2, 0}));
    expectNear(normalOf(b->mesh.vertices[0]), {1, 0, 0}, "childB normal: +Z turned to +X");

    const Part* m = partNamed(*model, "mirrored");
    ASSERT_TRUE(m);
    EXPECT_TRUE(vertexAt(m->mesh, {1, 4, 0})) << "(-1,-1,0) mirrored in x, moved by 0,5,0";
    expectNear(normalOf(m->mesh.vertices[0]), {0, 0, 1}, "mirrored normal");

    expectNear(model->bounds.min, {-1, -2, 0}, "bounds.min");
    expectNear(model->bounds.max, {4, 6, 4}, "bounds.max");
}

TEST(Assets, ObjWithoutUvsOrNormalsGetsNormalsAndNoUvs) {
    auto model = loadModel(modelPath("quad_nouv.obj"));
    ASSERT_TRUE(model.ok()) << model.error().message;
    ASSERT_EQ(model->parts.size(), 1u);
    const MeshData& mesh = model->parts[0].mesh;
    EXPECT_FALSE(mesh.hasUvs);
    EXPECT_EQ(triangleCount(mesh), 2u) << "the quad face is triangulated";
    EXPECT_EQ(validateMesh(mesh), "");
    for (const Vertex& v : mesh.vertices)
        expectNear(normalOf(v), {0, 0, 1}, "computed normal");
    expectFrontFacesCounterClockwise(mesh, "quad_nouv.obj");
    EXPECT_FALSE(model->parts[0].texture);
}

TEST(Assets, TexturesAreDecodedOncePerModel) {
    // Two OBJ groups with the same material: two parts, one texture.
    const std::string dir = test::scratchDir("assets_shared_texture");
    fs::copy_file(modelPath("rgby.png"), dir + "/rgby.png");
    fs::copy_file(modelPath("quad.mtl"), dir + "/quad.mtl");
    writeText(dir + "/two.obj", "mtllib quad.mtl\n"
                                "v -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\n"
                                "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\n"
                                "o first\nusemtl rgby\nf 1/1 2/2 3/3\n"
                                "o second\nusemtl rgby\nf 1/1 3/3 4/4\n");
    auto model = loadModel(dir + "/two.obj");
    ASSERT_TRUE(model.ok()) << model.error().message;
    ASSERT_EQ(model->parts.size(), 2u);
    EXPECT_EQ(model->textures.size(), 1u);
    EXPECT_EQ(model->parts[0].texture, std::optional<uint32_t>(0));
    EXPECT_EQ(model->parts[1].texture, std::optional<uint32_t>(0));
}

// --- skinned meshes and animation clips ---

// bend.gltf (make_models.py): a strip along +X from x = 0 to 2, y = -0.25..0.25, z = 0, with
// joints "root" (at the origin) and "child" (at x = 1); the child's weight rises from 0 at
// x = 0.5 to 1 at x = 1.5; clip "bend" (1 s) turns the child from 0 to 90 degrees about +Z.

/// The node called `name`, or nullopt.
std::optional<uint32_t> nodeNamed(const Skeleton& skeleton, const std::string& name) {
    for (size_t i = 0; i < skeleton.nodes.size(); ++i)
        if (skeleton.nodes[i].name == name)
            return uint32_t(i);
    return std::nullopt;
}

/// Vertex `i` of `mesh` through its blend of `palette`, computed here from the definition.
Vec3 skinned(const MeshData& mesh, size_t i, const std::vector<float>& palette) {
    const Vec3 p = positionOf(mesh.vertices[i]);
    Vec3 out = {0, 0, 0};
    for (size_t k = 0; k < 4; ++k) {
        const float w = mesh.skin[i].weights[k];
        const float* m = palette.data() + size_t(mesh.skin[i].joints[k]) * 16;
        for (size_t r = 0; r < 3; ++r)
            out[r] += w * (m[r] * p[0] + m[4 + r] * p[1] + m[8 + r] * p[2] + m[12 + r]);
    }
    return out;
}

/// Where (x, y, 0) of the bar ends up with the child joint turned by `degrees` about +Z at
/// its pivot (1, 0, 0), for a vertex weighted `child` to the child and the rest to the root.
Vec3 bentByHand(float x, float y, float child, double degrees) {
    const double a = degrees * std::numbers::pi / 180.0;
    const double dx = x - 1.0, dy = y;
    const double turnedX = 1.0 + std::cos(a) * dx - std::sin(a) * dy;
    const double turnedY = std::sin(a) * dx + std::cos(a) * dy;
    return {float((1 - child) * x + child * turnedX), float((1 - child) * y + child * turnedY), 0};
}

Model loadBend(const std::string& file = "bend.gltf") {
    auto model = loadModel(modelPath(file));
    if (!model.ok()) {
        ADD_FAILURE() << model.error().message;
        return {};
    }
    return std::move(*model);
}

TEST(AssetsSkin, SkinnedPartKeepsItsBindPoseAndJoints) {
    const Model model = loadBend();
    ASSERT_EQ(model.parts.size(), 1u);
    const Part& part = model.parts[0];
    EXPECT_EQ(part.name, "bar");
    const MeshData& mesh = part.mesh;
    EXPECT_EQ(validateMesh(mesh), "");
    EXPECT_EQ(triangleCount(mesh), 16u);
    EXPECT_EQ(mesh.jointCount, 2u);
    ASSERT_EQ(mesh.skin.size(), mesh.vertices.size());
    ASSERT_EQ(part.joints.size(), 2u);
    EXPECT_EQ(std::optional(part.joints[0].node), nodeNamed(model.skeleton, "root"));
    EXPECT_EQ(std::optional(part.joints[1].node), nodeNamed(model.skeleton, "child"));
    EXPECT_EQ(std::optional(part.node), nodeNamed(model.skeleton, "bar"));
    // The inverse bind matrix of the child: a translation by -1 along X.
    EXPECT_FLOAT_EQ(part.joints[1].offset[12], -1.0f);
    EXPECT_FLOAT_EQ(part.joints[1].offset[0], 1.0f);

    for (size_t i = 0; i < mesh.vertices.size(); ++i) {
        const Vec3 p = positionOf(mesh.vertices[i]);
        EXPECT_NEAR(std::abs(p[1]), 0.25f, 1e-6f) << "bind pose, not bent: vertex " << i;
        EXPECT_NEAR(p[2], 0.0f, 1e-6f);
        const float child = std::clamp(p[0] - 0.5f, 0.0f, 1.0f);
        float weightOf[2] = {0, 0};
        float sum = 0;
        for (size_t k = 0; k < 4; ++k) {
            ASSERT_LT(mesh.skin[i].joints[k], 2u);
            weightOf[mesh.skin[i].joints[k]] += mesh.skin[i].weights[k];
            sum += mesh.skin[i].weights[k];
        }
        EXPECT_NEAR(sum, 1.0f, 1e-6f);
        EXPECT_NEAR(weightOf[1], child, 1e-6f) << "x = " << p[0];
        EXPECT_NEAR(weightOf[0], 1 - child, 1e-6f) << "x = " << p[0];
    }
    expectNear(model.bounds.min, {0, -0.25f, 0}, "bounds.min");
    expectNear(model.bounds.max, {2, 0.25f, 0}, "bounds.max");
}

TEST(AssetsSkin, SkeletonKeepsTheNodeHierarchy) {
    const Model model = loadBend();
    const Skeleton& skeleton = model.skeleton;
    const auto root = nodeNamed(skeleton, "root");
    const auto child = nodeNamed(skeleton, "child");
    const auto bar = nodeNamed(skeleton, "bar");
    ASSERT_TRUE(root && child && bar);
    EXPECT_EQ(skeleton.nodes[*child].parent, root);
    ASSERT_TRUE(skeleton.nodes[*root].parent);
    EXPECT_EQ(skeleton.nodes[*bar].parent, skeleton.nodes[*root].parent) << "siblings";
    EXPECT_FALSE(skeleton.nodes[*skeleton.nodes[*root].parent].parent) << "the scene's root";
    for (size_t i = 0; i < skeleton.nodes.size(); ++i) {
        if (skeleton.nodes[i].parent) {
            EXPECT_LT(*skeleton.nodes[i].parent, i) << "parents come first";
        }
    }
    const Matrix4& local = skeleton.nodes[*child].local;
    EXPECT_FLOAT_EQ(local[12], 1.0f) << "the child sits at x = 1";
    EXPECT_FLOAT_EQ(local[0], 1.0f);
}

TEST(AssetsSkin, AnimationListHasNamesAndDurationsInSeconds) {
    const Model model = loadBend();
    ASSERT_EQ(model.skeleton.animations.size(), 1u);
    const Animation& clip = model.skeleton.animations[0];
    EXPECT_EQ(clip.name, "bend");
    EXPECT_NEAR(clip.duration, 1.0, 1e-9);
    ASSERT_EQ(clip.channels.size(), 1u);
    const NodeChannel& channel = clip.channels[0];
    EXPECT_EQ(std::optional(channel.node), nodeNamed(model.skeleton, "child"));
    ASSERT_EQ(channel.rotations.size(), 2u);
    EXPECT_NEAR(channel.rotations[0].time, 0.0, 1e-9);
    EXPECT_NEAR(channel.rotations[1].time, 1.0, 1e-9);
    EXPECT_NEAR(channel.rotations[1].value[2], std::sqrt(0.5f), 1e-6f);
    // The tracks the file does not animate hold the rest values.
    ASSERT_EQ(channel.positions.size(), 1u);
    EXPECT_EQ(channel.positions[0].value, (std::array<float, 3>{1, 0, 0}));
    ASSERT_EQ(channel.scalings.size(), 1u);
    EXPECT_EQ(channel.scalings[0].value, (std::array<float, 3>{1, 1, 1}));
}

TEST(AssetsSkin, RestAndStartPalettesLeaveTheBindPose) {
    const Model model = loadBend();
    ASSERT_EQ(model.parts.size(), 1u);
    const MeshData& mesh = model.parts[0].mesh;
    for (const std::optional<size_t> clip : {std::optional<size_t>(), std::optional<size_t>(0)}) {
        const auto palettes = posePalettes(model, clip, 0.0);
        ASSERT_EQ(palettes.size(), 1u);
        ASSERT_EQ(palettes[0].size(), 2u * 16);
        for (size_t i = 0; i < mesh.vertices.size(); ++i) {
            const Vec3 moved = skinned(mesh, i, palettes[0]);
            const Vec3 bind = positionOf(mesh.vertices[i]);
            for (size_t c = 0; c < 3; ++c)
                EXPECT_NEAR(moved[c], bind[c], 1e-4f)
                    << "vertex " << i << " component " << c << (clip ? " at t = 0" : " at rest");
        }
    }
}

TEST(AssetsSkin, TheClipTurnsTheChildJointAboutItsPivot) {
    const Model model = loadBend();
    ASSERT_EQ(model.parts.size(), 1u);
    const MeshData& mesh = model.parts[0].mesh;
    // Just before the end (the end itself wraps to the start), and half way: 45 degrees.
    for (const auto& [seconds, degrees] : {std::pair{1.0 - 1e-6, 90.0}, std::pair{0.5, 45.0}}) {
        const auto palettes = posePalettes(model, 0, seconds);
        for (size_t i = 0; i < mesh.vertices.size(); ++i) {
            const Vec3 bind = positionOf(mesh.vertices[i]);
            const float child = std::clamp(bind[0] - 0.5f, 0.0f, 1.0f);
            const Vec3 expected = bentByHand(bind[0], bind[1], child, degrees);
            const Vec3 moved = skinned(mesh, i, palettes[0]);
            for (size_t c = 0; c < 3; ++c)
                EXPECT_NEAR(moved[c], expected[c], 1e-4f)
                    << "vertex " << i << " at t = " << seconds << " component " << c;
        }
    }
    // The tip, (2, 0.25) fully on the child, turned 90 degrees about (1, 0): at (0.75, 1).
    const auto end = posePalettes(model, 0, 1.0 - 1e-6);
    bool tipSeen = false;
    for (size_t i = 0; i < mesh.vertices.size(); ++i)
        if (positionOf(mesh.vertices[i]) == Vec3{2, 0.25f, 0}) {
            expectNear(skinned(mesh, i, end[0]), {0.75f, 1.0f, 0}, "the tip");
            tipSeen = true;
        }
    EXPECT_TRUE(tipSeen);
}

TEST(AssetsSkin, TimeWrapsModuloTheDuration) {
    const Model model = loadBend();
    auto expectSame = [&](double a, double b) {
        const auto pa = posePalettes(model, 0, a);
        const auto pb = posePalettes(model, 0, b);
        ASSERT_EQ(pa[0].size(), pb[0].size());
        for (size_t i = 0; i < pa[0].size(); ++i)
            EXPECT_NEAR(pa[0][i], pb[0][i], 1e-5f) << "t = " << a << " and " << b << ", " << i;
    };
    expectSame(0.25, 1.25);
    expectSame(0.25, 3.25);
    expectSame(0.25, -0.75);
    expectSame(1.0, 0.0);
    EXPECT_NE(posePalettes(model, 0, 0.25), posePalettes(model, 0, 0.75));
    // A clip out of range or a time that is not finite poses the rest pose.
    EXPECT_EQ(posePalettes(model, 1, 0.5), posePalettes(model, std::nullopt, 0));
    EXPECT_EQ(posePalettes(model, 0, std::nan("")), posePalettes(model, std::nullopt, 0));
}

TEST(AssetsSkin, VertexWithoutWeightsFollowsTheRootJoint) {
    const Model model = loadBend("bend_unweighted.gltf");
    ASSERT_EQ(model.parts.size(), 1u);
    const MeshData& mesh = model.parts[0].mesh;
    EXPECT_EQ(validateMesh(mesh), "");
    bool seen = false;
    for (size_t i = 0; i < mesh.vertices.size(); ++i)
        if (positionOf(mesh.vertices[i]) == Vec3{0.25f, 0.25f, 0}) {
            seen = true;
            // The mesh's node has no joint above it: the joint nearest the root, "root".
            EXPECT_EQ(mesh.skin[i].joints[0], 0u);
            EXPECT_EQ(mesh.skin[i].weights[0], 1.0f);
            EXPECT_EQ(mesh.skin[i].weights[1] + mesh.skin[i].weights[2] + mesh.skin[i].weights[3],
                      0.0f);
        }
    EXPECT_TRUE(seen);
}

TEST(AssetsSkin, RigidModelsHaveNoSkinAndNoAnimations) {
    for (const char* file :
         {"quad.obj", "quad.gltf", "quad.glb", "quad.dae", "quad.x", "hierarchy.gltf"}) {
        SCOPED_TRACE(file);
        auto model = loadModel(modelPath(file));
        ASSERT_TRUE(model.ok()) << model.error().message;
        EXPECT_TRUE(model->skeleton.animations.empty());
        EXPECT_FALSE(model->skeleton.nodes.empty());
        for (const Part& part : model->parts) {
            EXPECT_TRUE(part.mesh.skin.empty());
            EXPECT_EQ(part.mesh.jointCount, 0u);
            EXPECT_TRUE(part.joints.empty());
            EXPECT_LT(part.node, model->skeleton.nodes.size());
        }
        for (const std::vector<float>& palette : posePalettes(*model, std::nullopt, 0))
            EXPECT_TRUE(palette.empty());
    }
}

// --- bad input: an error naming the file and the problem, never a crash, nothing printed ---

struct BadModel {
    std::string name;
    std::string file;        ///< in the scratch folder, or a tests/models file
    std::string messagePart; ///< besides the file's path
    LoadLimits limits = {};
};

/// Loads `file`, expecting an error that starts with its path and contains `messagePart`,
/// with nothing on stdout or stderr.
void expectLoadError(const std::string& file, const std::string& messagePart,
                     const LoadLimits& limits = {}, const ImportOptions& options = {}) {
    SCOPED_TRACE(file);
    testing::internal::CaptureStdout();
    testing::internal::CaptureStderr();
    auto model = loadModel(file, limits, options);
    const std::string out = testing::internal::GetCapturedStdout();
    const std::string err = testing::internal::GetCapturedStderr();
    ASSERT_FALSE(model.ok());
    const std::string& message = model.error().message;
    EXPECT_TRUE(message.starts_with(file + ": ")) << message;
    EXPECT_TRUE(contains(message, messagePart)) << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
    EXPECT_EQ(out, "");
    EXPECT_EQ(err, "");
}

std::string firstBytes(const std::string& path, size_t count) {
    std::ifstream in(path, std::ios::binary);
    std::string bytes(count, '\0');
    in.read(bytes.data(), std::streamsize(count));
    bytes.resize(size_t(in.gcount()));
    return bytes;
}

std::string garbage(size_t count) {
    std::string bytes;
    uint32_t state = 12345;
    for (size_t i = 0; i < count; ++i) {
        state = state * 1664525u + 1013904223u;
        bytes.push_back(char(state >> 24));
    }
    return bytes;
}

TEST(Assets, BadFilesAreErrorsNamingTheFile) {
    const std::string dir = test::scratchDir("assets_bad");
    const std::string quadGltf = firstBytes(modelPath("quad.gltf"), 1 << 16);
    writeText(dir + "/empty.obj", "");
    writeText(dir + "/garbage.glb", garbage(3000));
    writeText(dir + "/garbage.obj", garbage(3000));
    writeText(dir + "/garbage.dae", garbage(3000));
    writeText(dir + "/garbage.x", garbage(3000));
    writeText(dir + "/garbage.unknown", garbage(3000));
    writeText(dir + "/truncated.gltf", quadGltf.substr(0, quadGltf.size() / 2));
    writeText(dir + "/truncated.glb", firstBytes(modelPath("quad.glb"), 100));
    writeText(dir + "/truncated.dae", firstBytes(modelPath("quad.dae"), 1500));
    writeText(dir + "/not_json.gltf", "{\"asset\": {\"version\": \"2.0\"}, \"nodes\": [}\n");
    std::string absurd = quadGltf;
    const std::string count4 = "\"count\": 4";
    absurd.replace(absurd.find(count4), count4.size(), "\"count\": 1000000000");
    writeText(dir + "/absurd_count.gltf", absurd);
    writeText(dir + "/infinite.obj", "v 1e39 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    fs::create_directory(dir + "/folder.obj");

    expectLoadError(dir + "/none.obj", "no such file");
    expectLoadError(dir + "/folder.obj", "not a regular file");
    expectLoadError(dir + "/empty.obj", "empty");
    for (const char* name :
         {"/garbage.glb", "/garbage.obj", "/garbage.dae", "/garbage.x", "/garbage.unknown",
          "/truncated.gltf", "/truncated.glb", "/truncated.dae", "/not_json.gltf"})
        expectLoadError(dir + name, "cannot read the model");
    expectLoadError(dir + "/absurd_count.gltf", "out of range");
    expectLoadError(dir + "/infinite.obj", "non-finite position");
    expectLoadError(modelPath("lines.obj"), "no triangles");
}

/// A DirectX quad skinned to the frame "Bone" by `skinWeights` (SkinWeights blocks).
std::string skinnedX(const std::string& skinWeights) {
    return "xof 0303txt 0032\n"
           "Frame Root {\n"
           "  FrameTransformMatrix { 1.0,0.0,0.0,0.0, 0.0,1.0,0.0,0.0, 0.0,0.0,1.0,0.0, "
           "0.0,0.0,0.0,1.0;; }\n"
           "  Frame Bone { FrameTransformMatrix { 1.0,0.0,0.0,0.0, 0.0,1.0,0.0,0.0, "
           "0.0,0.0,1.0,0.0, 0.0,0.0,0.0,1.0;; } }\n"
           "  Mesh Quad {\n"
           "    4; -1.0;-1.0;0.0;, 1.0;-1.0;0.0;, 1.0;1.0;0.0;, -1.0;1.0;0.0;;\n"
           "    2; 3;0,2,1;, 3;0,3,2;;\n" +
           skinWeights +
           "  }\n"
           "}\n";
}

/// A SkinWeights block: bone `name` weighting vertices 0..3 by `weights` ("1.0, 1.0, ...").
std::string skinWeights(const std::string& name, const std::string& weights) {
    return "    SkinWeights { \"" + name + "\"; 4; 0, 1, 2, 3; " + weights +
           "; 1.0,0.0,0.0,0.0, 0.0,1.0,0.0,0.0, 0.0,0.0,1.0,0.0, 0.0,0.0,0.0,1.0;; }\n";
}

/// An identity FrameTransformMatrix, or one moving by (0, `y`, 0).
std::string frameMatrix(float y = 0) {
    return "FrameTransformMatrix { 1.0,0.0,0.0,0.0, 0.0,1.0,0.0,0.0, 0.0,0.0,1.0,0.0, 0.0," +
           std::to_string(y) + ",0.0,1.0;; }\n";
}

TEST(AssetsSkin, FourLargestInfluencesAreKeptAndNormalised) {
    // Five bones on every vertex, weights 0.1, 0.4, 0.2, 0.2, 0.1 (summing to 1): the smaller
    // of the two 0.1s (the later joint, on a tie) is dropped and the rest scaled by 1 / 0.9.
    const std::string dir = test::scratchDir("assets_skin_five");
    std::string frames, weights;
    const char* values[] = {"0.1", "0.4", "0.2", "0.2", "0.1"};
    for (int b = 0; b < 5; ++b) {
        std::string name = "B"; // appended, not "B" + …: GCC 12 -O3 warns (-Wrestrict)
        name += std::to_string(b);
        frames += "  Frame " + name + " { " + frameMatrix() + " }\n";
        const std::string w = values[b];
        weights += skinWeights(name, w + ", " + w + ", " + w + ", " + w);
    }
    std::string text = skinnedX(weights);
    text.replace(text.find("  Frame Bone"), 0, frames);
    writeText(dir + "/five.x", text);
    auto model = loadModel(dir + "/five.x");
    ASSERT_TRUE(model.ok()) << model.error().message;
    ASSERT_EQ(model->parts.size(), 1u);
    const MeshData& mesh = model->parts[0].mesh;
    EXPECT_EQ(validateMesh(mesh), "");
    EXPECT_EQ(mesh.jointCount, 5u);
    ASSERT_EQ(mesh.skin.size(), 4u);
    for (const VertexSkin& skin : mesh.skin) {
        const std::array<uint16_t, 4> joints = {skin.joints[0], skin.joints[1], skin.joints[2],
                                                skin.joints[3]};
        EXPECT_EQ(joints, (std::array<uint16_t, 4>{1, 2, 3, 0})) << "largest first";
        EXPECT_NEAR(skin.weights[0], 0.4f / 0.9f, 1e-6f);
        EXPECT_NEAR(skin.weights[1], 0.2f / 0.9f, 1e-6f);
        EXPECT_NEAR(skin.weights[2], 0.2f / 0.9f, 1e-6f);
        EXPECT_NEAR(skin.weights[3], 0.1f / 0.9f, 1e-6f);
    }
}

TEST(AssetsSkin, VertexWithoutWeightsFollowsTheJointAboveItsMesh) {
    // The quad hangs under Root > Hip > Knee, both joints; only its bottom vertices have
    // weights. The top ones follow Knee, the nearest joint above the mesh, not Hip, the joint
    // nearest the root.
    const std::string dir = test::scratchDir("assets_skin_ancestor");
    const std::string text =
        "xof 0303txt 0032\n"
        "Frame Root {\n"
        "  Frame Hip {\n    " +
        frameMatrix() + "    Frame Knee {\n      " + frameMatrix(1) +
        "      Mesh Quad {\n"
        "        4; -1.0;-1.0;0.0;, 1.0;-1.0;0.0;, 1.0;1.0;0.0;, -1.0;1.0;0.0;;\n"
        "        2; 3;0,2,1;, 3;0,3,2;;\n"
        "        SkinWeights { \"Hip\"; 2; 0, 1; 1.0, 1.0; 1.0,0.0,0.0,0.0, 0.0,1.0,0.0,0.0, "
        "0.0,0.0,1.0,0.0, 0.0,0.0,0.0,1.0;; }\n"
        "        SkinWeights { \"Knee\"; 1; 0; 1.0; 1.0,0.0,0.0,0.0, 0.0,1.0,0.0,0.0, "
        "0.0,0.0,1.0,0.0, 0.0,-1.0,0.0,1.0;; }\n"
        "      }\n    }\n  }\n}\n";
    writeText(dir + "/ancestor.x", text);
    auto model = loadModel(dir + "/ancestor.x");
    ASSERT_TRUE(model.ok()) << model.error().message;
    ASSERT_EQ(model->parts.size(), 1u);
    const Part& part = model->parts[0];
    ASSERT_EQ(part.joints.size(), 2u);
    EXPECT_EQ(std::optional(part.joints[1].node), nodeNamed(model->skeleton, "Knee"));
    EXPECT_EQ(validateMesh(part.mesh), "");
    size_t top = 0;
    for (size_t i = 0; i < part.mesh.vertices.size(); ++i) {
        if (part.mesh.vertices[i].position[1] < 0)
            continue;
        ++top;
        EXPECT_EQ(part.mesh.skin[i].joints[0], 1u) << "vertex " << i;
        EXPECT_EQ(part.mesh.skin[i].weights[0], 1.0f) << "vertex " << i;
    }
    EXPECT_EQ(top, 2u);
    // The rest pose leaves the bind pose (the offsets undo the joints' transforms).
    const auto palettes = posePalettes(*model, std::nullopt, 0);
    for (size_t i = 0; i < part.mesh.vertices.size(); ++i)
        expectNear(skinned(part.mesh, i, palettes[0]), positionOf(part.mesh.vertices[i]),
                   "rest pose");
}

TEST(AssetsSkin, MalformedSkinsAndClipsAreErrorsNamingTheFile) {
    const std::string dir = test::scratchDir("assets_bad_skin");
    writeText(dir + "/good.x", skinnedX(skinWeights("Bone", "1.0, 1.0, 1.0, 1.0")));
    writeText(dir + "/no_node.x", skinnedX(skinWeights("Nobody", "1.0, 1.0, 1.0, 1.0")));
    writeText(dir + "/infinite_weight.x", skinnedX(skinWeights("Bone", "1.0, 1e39, 1.0, 1.0")));
    std::string manyBones;
    for (uint32_t b = 0; b <= kMaxJointsPerMesh; ++b)
        manyBones += skinWeights("Bone" + std::to_string(b), "1.0, 1.0, 1.0, 1.0");
    writeText(dir + "/too_many_bones.x", skinnedX(manyBones));

    auto good = loadModel(dir + "/good.x");
    ASSERT_TRUE(good.ok()) << good.error().message;
    ASSERT_EQ(good->parts.size(), 1u);
    EXPECT_EQ(good->parts[0].mesh.jointCount, 1u);
    EXPECT_EQ(validateMesh(good->parts[0].mesh), "");

    expectLoadError(dir + "/no_node.x", "bone 'Nobody' has no node of its name");
    expectLoadError(dir + "/infinite_weight.x", "bone 'Bone' has a weight that is not finite");
    expectLoadError(dir + "/too_many_bones.x", "1025 bones is more than the limit of 1024");
    expectLoadError(modelPath("bend_zero_rotation.gltf"),
                    "animation 0 ('bend') node 'child' rotation key 0 has no length");
}

// Every prefix of the skinned, animated glTF file (buffers, skin, clip cut anywhere) is a
// clean error, or the whole model once only trailing whitespace is missing.
TEST(AssetsSkin, EveryTruncatedPrefixOfTheSkinnedModelFailsCleanly) {
    const std::string dir = test::scratchDir("assets_skin_prefixes");
    const std::string whole = firstBytes(modelPath("bend.gltf"), 1 << 16);
    ASSERT_GT(whole.size(), 1000u);
    const size_t complete = whole.find_last_not_of(" \n") + 1;
    testing::internal::CaptureStdout();
    testing::internal::CaptureStderr();
    size_t failures = 0;
    for (size_t size = 1; size < whole.size(); ++size) {
        // A new file each time: truncating one file over and over is slow on ext4.
        const std::string file = dir + "/bend_" + std::to_string(size) + ".gltf";
        writeText(file, whole.substr(0, size));
        auto model = loadModel(file);
        fs::remove(file);
        if (model.ok()) {
            EXPECT_GE(size, complete) << "a prefix of " << size << " bytes loads";
            EXPECT_EQ(model->parts.size(), 1u);
            continue;
        }
        ++failures;
        const std::string& message = model.error().message;
        EXPECT_TRUE(message.starts_with(file + ": ")) << size << ": " << message;
        EXPECT_EQ(message.find('\n'), std::string::npos) << size << ": " << message;
    }
    const std::string out = testing::internal::GetCapturedStdout();
    const std::string err = testing::internal::GetCapturedStderr();
    EXPECT_EQ(failures, complete - 1);
    EXPECT_EQ(out, "");
    EXPECT_EQ(err, "");
}

// Strict: a missing or undecodable texture fails the load (without strictTextures it is a
// warning: assets_import_test). A texture beyond the limits fails it either way.
TEST(Assets, TextureProblemsAreErrorsNamingTheTexture) {
    ImportOptions strict;
    strict.strictTextures = true;
    expectLoadError(modelPath("missing_texture.obj"), "textures/nothere.png': no such file", {},
                    strict);
    expectLoadError(modelPath("huge_texture.obj"), "huge.ppm': 30000x30000 is larger than");

    const std::string dir = test::scratchDir("assets_bad_texture");
    fs::copy_file(modelPath("quad.obj"), dir + "/quad.obj");
    fs::copy_file(modelPath("quad.mtl"), dir + "/quad.mtl");
    writeText(dir + "/rgby.png", "not a PNG\n");
    expectLoadError(dir + "/quad.obj", "rgby.png'", {}, strict);
}

TEST(Assets, LimitsRefuseLargeModels) {
    LoadLimits tinyFile;
    tinyFile.maxFileBytes = 10;
    expectLoadError(modelPath("quad.obj"), "larger than the limit of 10", tinyFile);
    LoadLimits fewVertices;
    fewVertices.maxVertices = 3;
    expectLoadError(modelPath("quad.obj"), "vertices is more than the limit of 3", fewVertices);
    LoadLimits fewTriangles;
    fewTriangles.maxTriangles = 1;
    expectLoadError(modelPath("quad.glb"), "triangles is more than the limit of 1", fewTriangles);
    LoadLimits smallTextures;
    smallTextures.maxTextureSide = 1;
    expectLoadError(modelPath("quad.glb"), "2x2 is larger than the limit of 1", smallTextures);
    LoadLimits littleMemory;
    littleMemory.maxTextureBytes = 15;
    expectLoadError(modelPath("quad.gltf"), "texture memory limit", littleMemory);
}

} // namespace
