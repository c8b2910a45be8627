// loadModel on real-file situations, each in a small model this test writes: a mesh and a
// bone of the same name (Blender exports), double-sided and alpha-masked materials, vertex
// colours, up axes (Collada <up_axis>, ImportOptions::up), missing textures (a warning, or an
// error when strict) and the bounds over a whole animation clip.
#include "hatch/assets/model.hpp"

#include "gltf_builder.hpp"
#include "process_runner.hpp"
#include "test_models.hpp"
#include "test_paths.hpp"

#include <gtest/gtest.h>

#include <array>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

using namespace hatch;
using namespace hatch::assets;
using hatch::test::contains;
using hatch::test::GltfBuilder;
using hatch::test::writeText;
namespace fs = std::filesystem;

namespace {

std::string readText(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
}

Model load(const std::string& path, const ImportOptions& options = {}) {
    auto model = loadModel(path, {}, options);
    if (!model.ok()) {
        ADD_FAILURE() << model.error().message;
        return {};
    }
    return std::move(*model);
}

/// Vertex i of the part through its palette (linear blend skinning, by the definition).
std::array<float, 3> posed(const Part& part, size_t i, const std::vector<float>& palette) {
    const Vertex& v = part.mesh.vertices[i];
    std::array<float, 3> out{0, 0, 0};
    for (size_t k = 0; k < 4; ++k) {
        const float w = part.mesh.skin[i].weights[k];
        const float* m = palette.data() + size_t(part.mesh.skin[i].joints[k]) * 16;
        for (size_t r = 0; r < 3; ++r)
            out[r] += w * (m[r] * v.position[0] + m[4 + r] * v.position[1] +
                           m[8 + r] * v.position[2] + m[12 + r]);
    }
    return out;
}

TEST(AssetsImport, BoneNamedLikeItsMeshBindsToTheBoneNode) {
    const std::string dir = test::scratchDir("import_corpse");
    writeText(dir + "/corpse.gltf", test::corpseGltf());
    const Model model = load(dir + "/corpse.gltf");
    ASSERT_EQ(model.parts.size(), 1u);
    const Part& part = model.parts[0];
    ASSERT_EQ(part.joints.size(), 2u);
    const Node& bone = model.skeleton.nodes[part.joints[0].node];
    EXPECT_EQ(bone.name, "Corpse");
    ASSERT_TRUE(bone.parent);
    EXPECT_EQ(model.skeleton.nodes[*bone.parent].name, "Armature") << "bound to the mesh's node";
    EXPECT_NE(part.joints[0].node, part.node);

    // The rest pose is the bind pose: nothing turned.
    const std::vector<float> rest = posePalettes(model, std::nullopt, 0)[0];
    for (size_t i = 0; i < part.mesh.vertices.size(); ++i) {
        const std::array<float, 3> p = posed(part, i, rest);
        for (size_t c = 0; c < 3; ++c)
            EXPECT_NEAR(p[c], part.mesh.vertices[i].position[c], 1e-5f) << "vertex " << i;
    }
    // The clip's channel drives the bone, not the mesh's node: halfway, everything is 0.5 up.
    ASSERT_EQ(model.skeleton.animations.size(), 1u);
    ASSERT_EQ(model.skeleton.animations[0].channels.size(), 1u);
    EXPECT_EQ(model.skeleton.animations[0].channels[0].node, part.joints[0].node);
    const std::vector<float> half = posePalettes(model, 0, 0.5)[0];
    for (size_t i = 0; i < part.mesh.vertices.size(); ++i) {
        const std::array<float, 3> p = posed(part, i, half);
        EXPECT_NEAR(p[0], part.mesh.vertices[i].position[0], 1e-5f) << "vertex " << i;
        EXPECT_NEAR(p[1], part.mesh.vertices[i].position[1] + 0.5f, 1e-5f) << "vertex " << i;
        EXPECT_NEAR(p[2], part.mesh.vertices[i].position[2], 1e-5f) << "vertex " << i;
    }
}

TEST(AssetsImport, BoundsCoverTheWholeClip) {
    const std::string dir = test::scratchDir("import_clip_bounds");
    writeText(dir + "/corpse.gltf", test::corpseGltf());
    const Model model = load(dir + "/corpse.gltf");
    EXPECT_NEAR(model.bounds.max[1], 0.25f, 1e-5f) << "the rest pose";
    const Bounds clip = clipBounds(model, 0);
    EXPECT_NEAR(clip.min[1], -0.25f, 1e-4f);
    EXPECT_NEAR(clip.max[1], 1.25f, 1e-3f) << "the top of the rise, at the clip's last key";
    EXPECT_NEAR(clip.max[0], 2.0f, 1e-5f);
    const Bounds none = clipBounds(model, std::nullopt);
    EXPECT_EQ(none.max, model.bounds.max);
}

const Part* partNamed(const Model& model, const std::string& name) {
    for (const Part& part : model.parts)
        if (part.name == name)
            return &part;
    return nullptr;
}

TEST(AssetsImport, DoubleSidedAlphaAndVertexColoursComeFromTheMaterials) {
    const std::string dir = test::scratchDir("import_materials");
    writeText(dir + "/materials.gltf", test::materialsGltf());
    const Model model = load(dir + "/materials.gltf");
    const Part* leaf = partNamed(model, "leaf");
    const Part* glass = partNamed(model, "glass");
    const Part* painted = partNamed(model, "painted");
    ASSERT_TRUE(leaf && glass && painted);
    EXPECT_TRUE(leaf->doubleSided);
    EXPECT_EQ(leaf->alphaMode, AlphaMode::Mask);
    EXPECT_NEAR(leaf->alphaCutoff, 0.3f, 1e-6f);
    EXPECT_FALSE(glass->doubleSided);
    EXPECT_EQ(glass->alphaMode, AlphaMode::Blend);
    EXPECT_NEAR(glass->alphaCutoff, 0.5f, 1e-6f);
    EXPECT_EQ(painted->alphaMode, AlphaMode::Opaque);
    EXPECT_FALSE(painted->doubleSided);
    // The factor alone; the vertex colours (half red, half blue) per vertex, in file order.
    EXPECT_EQ(painted->vertexColors, 4u);
    EXPECT_NEAR(painted->baseColor[0], 0.5f, 1e-5f);
    EXPECT_NEAR(painted->baseColor[1], 0.5f, 1e-5f);
    EXPECT_NEAR(painted->baseColor[2], 0.5f, 1e-5f);
    ASSERT_EQ(painted->mesh.colors.size(), painted->mesh.vertices.size());
    size_t red = 0, blue = 0;
    for (const VertexColor& c : painted->mesh.colors) {
        red += c.rgba[0] == 255 && c.rgba[1] == 0 && c.rgba[2] == 0 ? 1 : 0;
        blue += c.rgba[0] == 0 && c.rgba[1] == 0 && c.rgba[2] == 255 ? 1 : 0;
    }
    EXPECT_EQ(red, 2u);
    EXPECT_EQ(blue, 2u);
    EXPECT_TRUE(leaf->mesh.colors.empty());
    EXPECT_EQ(leaf->vertexColors, 0u);
    EXPECT_NEAR(leaf->baseColor[1], 1.0f, 1e-6f);
    ASSERT_EQ(model.warnings.size(), 1u);
    EXPECT_TRUE(contains(model.warnings[0], "'glass': alpha blending (BLEND) is taken as a cutout"))
        << model.warnings[0];
}

/// tests/models/quad.dae (facing +Z) with its <up_axis> replaced.
std::string colladaQuad(const std::string& dir, const std::string& upAxis) {
    std::string text = readText(test::dataDir() + "/models/quad.dae");
    const size_t at = text.find("Y_UP");
    text.replace(at, 4, upAxis);
    fs::copy_file(test::dataDir() + "/models/rgby.png", dir + "/rgby.png",
                  fs::copy_options::overwrite_existing);
    const std::string path = dir + "/quad_" + upAxis + ".dae";
    writeText(path, text);
    return path;
}

std::array<float, 3> firstNormal(const Model& model) {
    const Vertex& v = model.parts.at(0).mesh.vertices.at(0);
    return {v.normal[0], v.normal[1], v.normal[2]};
}

TEST(AssetsImport, UpAxisComesFromTheFileOrTheCaller) {
    const std::string dir = test::scratchDir("import_up_axis");
    const Model zUp = load(colladaQuad(dir, "Z_UP"));
    EXPECT_EQ(zUp.up, (UpAxis{2, false}));
    EXPECT_EQ(zUp.upSource, "the file (<up_axis>)");
    // The file's +Z (the quad's normal) is up now; its +Y points away from the viewer (-Z).
    const std::array<float, 3> n = firstNormal(zUp);
    EXPECT_NEAR(n[1], 1.0f, 1e-5f);
    EXPECT_NEAR(zUp.bounds.max[1] - zUp.bounds.min[1], 0.0f, 1e-5f) << "the quad lies flat";

    const Model yUp = load(colladaQuad(dir, "Y_UP"));
    EXPECT_NEAR(firstNormal(yUp)[2], 1.0f, 1e-5f);

    // The caller's axis replaces the file's: Z_UP read as Y up stays standing.
    ImportOptions asY;
    asY.up = UpAxis{1, false};
    const Model replaced = load(colladaQuad(dir, "Z_UP"), asY);
    EXPECT_NEAR(firstNormal(replaced)[2], 1.0f, 1e-5f);
    EXPECT_EQ(replaced.upSource, "ImportOptions::up");

    // And on a format without an up axis: -X up turns the quad's +Z normal... not at all,
    // but its +X side down to -Y.
    GltfBuilder gltf;
    const std::string quad = test::quadPrimitive(gltf, 0);
    writeText(dir + "/quad.gltf", gltf.json("\"scene\":0,\"scenes\":[{\"nodes\":[0]}],"
                                            "\"nodes\":[{\"mesh\":0}],\"meshes\":[{"
                                            "\"primitives\":[{" +
                                            quad + "}]}]"));
    ImportOptions minusX;
    minusX.up = UpAxis{0, true};
    const Model turned = load(dir + "/quad.gltf", minusX);
    EXPECT_NEAR(turned.bounds.min[1], -1.0f, 1e-5f);
    EXPECT_NEAR(turned.bounds.min[0], -1.0f, 1e-5f);
    EXPECT_NEAR(firstNormal(turned)[2], 1.0f, 1e-5f);
    const Matrix4 r = uprightRotation(UpAxis{0, true});
    EXPECT_NEAR(r[0 * 4 + 1], -1.0f, 1e-6f) << "+X goes to -Y";
}

TEST(AssetsImport, UpAxisNamesParse) {
    EXPECT_EQ(*parseUpAxis("z"), (UpAxis{2, false}));
    EXPECT_EQ(*parseUpAxis("-X"), (UpAxis{0, true}));
    EXPECT_EQ(*parseUpAxis("+y"), (UpAxis{1, false}));
    EXPECT_FALSE(parseUpAxis("w").ok());
    EXPECT_FALSE(parseUpAxis("").ok());
    EXPECT_FALSE(parseUpAxis("--z").ok());
    EXPECT_EQ(upAxisName(UpAxis{2, true}), "-Z");
    for (uint32_t axis = 0; axis < 3; ++axis)
        for (bool negative : {false, true}) {
            const Matrix4 m = uprightRotation(UpAxis{axis, negative});
            // The up axis itself goes to +Y: column `axis` times the sign.
            const float s = negative ? -1.0f : 1.0f;
            EXPECT_NEAR(s * m[axis * 4 + 1], 1.0f, 1e-6f) << axis << negative;
            const float det = m[0] * (m[5] * m[10] - m[9] * m[6]) -
                              m[4] * (m[1] * m[10] - m[9] * m[2]) +
                              m[8] * (m[1] * m[6] - m[5] * m[2]);
            EXPECT_NEAR(det, 1.0f, 1e-6f) << "a rotation, not a mirror";
        }
}

TEST(AssetsImport, MissingTextureIsAWarningUnlessStrict) {
    const std::string dir = test::scratchDir("import_missing_texture");
    writeText(dir + "/quad.mtl", "newmtl m\nKd 1 1 1\nmap_Kd gone.png\n");
    writeText(dir + "/quad.obj", "mtllib quad.mtl\nv -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\n"
                                 "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nusemtl m\n"
                                 "f 1/1 2/2 3/3\nf 1/1 3/3 4/4\n");
    const Model lenient = load(dir + "/quad.obj");
    ASSERT_EQ(lenient.parts.size(), 1u);
    EXPECT_FALSE(lenient.parts[0].texture);
    EXPECT_TRUE(lenient.textures.empty());
    ASSERT_EQ(lenient.warnings.size(), 1u);
    EXPECT_TRUE(contains(lenient.warnings[0], "gone.png")) << lenient.warnings[0];
    EXPECT_TRUE(contains(lenient.warnings[0], "drawn without it")) << lenient.warnings[0];
    EXPECT_TRUE(contains(lenient.warnings[0], "(mesh 'defaultobject'")) << lenient.warnings[0];

    writeText(dir + "/gone.png", "not a PNG\n"); // there, but unreadable: the same
    const Model unreadable = load(dir + "/quad.obj");
    ASSERT_EQ(unreadable.warnings.size(), 1u);
    EXPECT_TRUE(contains(unreadable.warnings[0], "gone.png")) << unreadable.warnings[0];
    fs::remove(dir + "/gone.png");

    ImportOptions strict;
    strict.strictTextures = true;
    auto failed = loadModel(dir + "/quad.obj", {}, strict);
    ASSERT_FALSE(failed.ok());
    EXPECT_TRUE(failed.error().message.starts_with(dir + "/quad.obj: "));
    EXPECT_TRUE(contains(failed.error().message, "gone.png': no such file"))
        << failed.error().message;
}

} // namespace
