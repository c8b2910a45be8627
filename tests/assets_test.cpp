// hatch::assets::loadModel on the small hand-made models of tests/models (see
// tests/models/make_models.py for the binary ones): every format, external and embedded
// textures, upright UVs, flattened node transforms, meshes without UVs, and bad input.
#include "hatch/assets/model.hpp"

#include "process_runner.hpp"
#include "test_paths.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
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
                     const LoadLimits& limits = {}) {
    SCOPED_TRACE(file);
    testing::internal::CaptureStdout();
    testing::internal::CaptureStderr();
    auto model = loadModel(file, limits);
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

TEST(Assets, TextureProblemsAreErrorsNamingTheTexture) {
    expectLoadError(modelPath("missing_texture.obj"), "textures/nothere.png': no such file");
    expectLoadError(modelPath("huge_texture.obj"), "huge.ppm': 30000x30000 is larger than");

    const std::string dir = test::scratchDir("assets_bad_texture");
    fs::copy_file(modelPath("quad.obj"), dir + "/quad.obj");
    fs::copy_file(modelPath("quad.mtl"), dir + "/quad.mtl");
    writeText(dir + "/rgby.png", "not a PNG\n");
    expectLoadError(dir + "/quad.obj", "rgby.png'");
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
