// Hostile model and texture files: deep node trees, shared children, claimed counts and many
// OBJ objects are refused by the pre-scan before assimp sees them (quickly, without a crash),
// texture headers are counted with their real channel counts, and a base folder keeps every
// file a model names inside it.
#include "hatch/assets/confine.hpp"
#include "hatch/assets/model.hpp"

#include "import_probe.hpp"
#include "model_prescan.hpp"
#include "test_paths.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <new>
#include <string>
#include <thread>

using namespace hatch::assets;
namespace fs = std::filesystem;

namespace {

std::string write(const std::string& dir, const std::string& name, const std::string& bytes) {
    const std::string path = dir + "/" + name;
    std::ofstream(path, std::ios::binary) << bytes;
    return path;
}

/// Loads `path` and expects a quick error containing `part`.
void expectRefused(const std::string& path, const std::string& part,
                   const LoadLimits& limits = {}) {
    SCOPED_TRACE(path);
    const auto start = std::chrono::steady_clock::now();
    auto model = loadModel(path, limits);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    ASSERT_FALSE(model.ok());
    EXPECT_NE(model.error().message.find(part), std::string::npos) << model.error().message;
    EXPECT_LT(seconds, 30.0); // well under a second in a release build; ASan is slower
}

std::string gltfWithNodes(const std::string& nodes) {
    return R"({"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}], "nodes": [)" +
           nodes + "]}";
}

/// A little-endian TIFF header claiming `width` x `height` x `channels` 8-bit samples, with
/// one strip that is not there.
std::string tiffHeader(uint32_t width, uint32_t height, uint16_t channels) {
    std::string b = "II*";
    b.push_back('\0');
    const auto u16 = [&](uint16_t v) { b.append(reinterpret_cast<const char*>(&v), 2); };
    const auto u32 = [&](uint32_t v) { b.append(reinterpret_cast<const char*>(&v), 4); };
    u32(8);
    const uint16_t entries = 8;
    u16(entries);
    const auto entry = [&](uint16_t tag, uint16_t type, uint32_t count, uint32_t value) {
        u16(tag);
        u16(type);
        u32(count);
        u32(value);
    };
    entry(256, 4, 1, width);  // ImageWidth
    entry(257, 4, 1, height); // ImageLength
    entry(258, 3, 1, 8);      // BitsPerSample (one value for all, as many writers do)
    entry(259, 3, 1, 1);      // no compression
    entry(262, 3, 1, channels >= 3 ? 2 : 1);
    entry(273, 4, 1, 4096);       // StripOffsets: beyond the end
    entry(277, 3, 1, channels);   // SamplesPerPixel
    entry(279, 4, 1, 0x7fffffff); // StripByteCounts
    u32(0);
    return b;
}

} // namespace

TEST(HostileModels, DeepGltfTreeIsRefusedBeforeAssimp) {
    const std::string dir = hatch::test::scratchDir("hostile_deep_gltf");
    std::string nodes;
    for (int i = 0; i < 20000; ++i)
        nodes += "{\"children\": [" + std::to_string(i + 1) + "]},";
    nodes += "{}";
    expectRefused(write(dir, "deep.gltf", gltfWithNodes(nodes)), "deeper than 1000");
}

TEST(HostileModels, SharedGltfChildrenCannotMultiplyNodes) {
    const std::string dir = hatch::test::scratchDir("hostile_dag_gltf");
    std::string nodes;
    for (int i = 0; i < 40; ++i)
        nodes += "{\"children\": [" + std::to_string(i + 1) + ", " + std::to_string(i + 1) + "]},";
    nodes += "{}";
    expectRefused(write(dir, "dag.gltf", gltfWithNodes(nodes)), "node instances");
    expectRefused(
        write(dir, "cycle.gltf", gltfWithNodes(R"({"children": [1]}, {"children": [0]})")),
        "cycle");
}

TEST(HostileModels, DeepColladaAndDirectXAreRefused) {
    const std::string dir = hatch::test::scratchDir("hostile_deep_xml");
    std::string dae = "<?xml version=\"1.0\"?><COLLADA><library_visual_scenes><visual_scene>";
    for (int i = 0; i < 20000; ++i)
        dae += "<node>";
    for (int i = 0; i < 20000; ++i)
        dae += "</node>";
    dae += "</visual_scene></library_visual_scenes></COLLADA>";
    expectRefused(write(dir, "deep.dae", dae), "nested deeper than 1000");
    // The same content under a name assimp does not know by extension: found by content.
    expectRefused(write(dir, "deep.model", dae), "nested deeper than 1000");

    std::string x = "xof 0303txt 0032\n";
    for (int i = 0; i < 50000; ++i)
        x += "Frame f {\n";
    for (int i = 0; i < 50000; ++i)
        x += "}\n";
    expectRefused(write(dir, "deep.x", x), "nested deeper than 1000");
    expectRefused(write(dir, "binary.x", "xof 0303bin 0032" + std::string(100, '\0')), "binary");
}

TEST(HostileModels, ClaimedCountsBeyondTheFileAreRefused) {
    const std::string dir = hatch::test::scratchDir("hostile_counts");
    expectRefused(write(dir, "big.ply",
                        "ply\nformat ascii 1.0\nelement vertex 4000000000\nproperty float x\n"
                        "element face 1\nproperty list uchar int vertex_indices\nend_header\n"),
                  "more than the file holds");
    expectRefused(write(dir, "binary.ply",
                        "ply\nformat binary_little_endian 1.0\nelement vertex 100000\nproperty "
                        "float x\nproperty float y\nproperty float z\nend_header\n" +
                            std::string(64, '\0')),
                  "more than the file holds");
    expectRefused(write(dir, "count.dae",
                        "<?xml version=\"1.0\"?><COLLADA><library_geometries><float_array "
                        "count=\"4000000000\">1 2 3</float_array></library_geometries></COLLADA>"),
                  "count of 4000000000");
    expectRefused(
        write(dir, "count.x", "xof 0303txt 0032\nMesh m {\n 3000000000;\n 0.0;0.0;0.0;;\n}\n"),
        "count of 3000000000");
    std::string stl(84, '\0');
    const uint32_t triangles = 100000000;
    std::memcpy(stl.data() + 80, &triangles, 4);
    expectRefused(write(dir, "count.stl", stl), "more than the file holds");
}

TEST(HostileModels, ColladaAccessorsBeyondTheirArraysAreRefused) {
    // Found by the hostile campaign: assimp reads an accessor's count x stride values
    // without checking its array, and crashed on a mutated quad.dae.
    const std::string dir = hatch::test::scratchDir("hostile_collada_accessor");
    std::ifstream in(hatch::test::dataDir() + "/models/quad.dae", std::ios::binary);
    std::string dae(std::istreambuf_iterator<char>(in), {});
    const std::string normals = R"(count="3">0 0 1</float_array>)";
    const size_t at = dae.find(normals);
    ASSERT_NE(at, std::string::npos);
    std::string empty = dae;
    empty.replace(at, normals.size(), R"(count="3"></float_array>)");
    expectRefused(write(dir, "empty.dae", empty), "accessor reads 3 values");
    std::string garbled = dae;
    garbled.replace(at, normals.size(), R"(co2222222222>0 0 1</float_array>)");
    expectRefused(write(dir, "garbled.dae", garbled), "accessor reads 3 values");
    std::string missing = dae;
    missing.replace(dae.find("#quad-normals-array"), 19, "#nowhere");
    expectRefused(write(dir, "missing.dae", missing), "'nowhere'");
}

TEST(HostileModels, AssimpCrashesEndTheChildNotTheProgram) {
    // Found by the hostile campaign: 1629 bytes of 0x10 inserted into quad.x make assimp's
    // .x parser overflow a buffer (glibc aborts it).
    const std::string dir = hatch::test::scratchDir("hostile_assimp_crash");
    std::ifstream in(hatch::test::dataDir() + "/models/quad.x", std::ios::binary);
    std::string x(std::istreambuf_iterator<char>(in), {});
    ASSERT_GT(x.size(), 208u);
    x.insert(208, std::string(1629, '\x10'));
    expectRefused(write(dir, "crash.x", x), "assimp crashed on this file");
}

TEST(ImportProbe, CrashesHangsAndSuccessesOfTheChild) {
    EXPECT_TRUE(probeImport([] { return true; }).ok());
    EXPECT_TRUE(probeImport([] { return false; }).ok()); // the import itself reports it
    auto crash = probeImport([] {
        std::raise(SIGSEGV);
        return true;
    });
    ASSERT_FALSE(crash.ok());
    EXPECT_NE(crash.error().message.find("crashed"), std::string::npos);
    ProbeLimits quick;
    quick.seconds = 0.5;
    const auto start = std::chrono::steady_clock::now();
    auto hang = probeImport(
        [] {
            std::this_thread::sleep_for(std::chrono::seconds(30));
            return true;
        },
        quick);
    ASSERT_FALSE(hang.ok());
    EXPECT_NE(hang.error().message.find("longer than"), std::string::npos);
    EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(5));
    auto memory = probeImport([]() -> bool { throw std::bad_alloc(); });
    ASSERT_FALSE(memory.ok());
    EXPECT_NE(memory.error().message.find("needs more than"), std::string::npos);
}

TEST(HostileModels, ManyObjObjectsAreRefusedQuickly) {
    const std::string dir = hatch::test::scratchDir("hostile_obj_groups");
    std::string obj = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
    for (int i = 0; i < 200000; ++i)
        obj += "o x\n";
    obj += "f 1 2 3\n";
    expectRefused(write(dir, "many.obj", obj), "more than 10000 objects");
}

TEST(HostileModels, PrescanPassesTheTestModels) {
    for (const char* name : {"quad.gltf", "quad.glb", "quad.dae", "quad.x", "quad.obj",
                             "hierarchy.gltf", "bend.gltf"}) {
        const std::string path = hatch::test::dataDir() + "/models/" + name;
        std::ifstream in(path, std::ios::binary);
        const std::string bytes(std::istreambuf_iterator<char>(in), {});
        const std::span<const uint8_t> span(reinterpret_cast<const uint8_t*>(bytes.data()),
                                            bytes.size());
        EXPECT_NE(prescanFormat(path, span), PrescanFormat::Unknown) << name;
        auto scanned = prescanModel(prescanFormat(path, span), span);
        EXPECT_TRUE(scanned.ok()) << name << ": " << scanned.error().message;
    }
}

TEST(HostileTextures, HeaderClaimsAreCountedWithTheirChannels) {
    const std::string dir = hatch::test::scratchDir("hostile_tiff");
    // 198 bytes or so claiming 16384 x 16384: 4 bytes a pixel would pass a 1 GiB budget.
    const std::string one = write(dir, "grey.tif", tiffHeader(16384, 16384, 1));
    EXPECT_LT(fs::file_size(one), 200u);
    auto grey = loadTexture(one);
    ASSERT_FALSE(grey.ok());
    EXPECT_NE(grey.error().message.find("texture memory limit"), std::string::npos)
        << grey.error().message;
    auto many = loadTexture(write(dir, "many.tif", tiffHeader(64, 64, 1024)));
    ASSERT_FALSE(many.ok());
    EXPECT_NE(many.error().message.find("channels"), std::string::npos) << many.error().message;
    LoadLimits tight;
    tight.maxTextureBytes = 64 * 64 * 7; // 3 channels + RGBA need 7 bytes a pixel: just fits
    auto rgb = loadTexture(write(dir, "rgb.tif", tiffHeader(64, 65, 3)), tight);
    ASSERT_FALSE(rgb.ok());
    EXPECT_NE(rgb.error().message.find("texture memory limit"), std::string::npos)
        << rgb.error().message;
}

TEST(HostileModels, BaseFolderConfinesModelsAndTheirFiles) {
    const std::string dir = hatch::test::scratchDir("hostile_confine");
    fs::create_directories(dir + "/base/sub");
    fs::create_directories(dir + "/outside");
    fs::copy_file(hatch::test::dataDir() + "/models/quad.obj", dir + "/outside/quad.obj");
    fs::copy_file(hatch::test::dataDir() + "/models/quad.obj", dir + "/base/quad.obj");
    fs::create_symlink(dir + "/outside", dir + "/base/sub/out");
    EXPECT_TRUE(pathIsUnder(dir + "/base", dir + "/base/quad.obj"));
    EXPECT_TRUE(pathIsUnder(dir + "/base", dir + "/base/sub/../quad.obj"));
    EXPECT_TRUE(pathIsUnder(dir + "/base", dir + "/base/new/file.png"));
    EXPECT_FALSE(pathIsUnder(dir + "/base", dir + "/base/../outside/quad.obj"));
    EXPECT_FALSE(pathIsUnder(dir + "/base", dir + "/base/sub/out/quad.obj"));
    EXPECT_FALSE(pathIsUnder(dir + "/base", dir + "/basement"));
    EXPECT_FALSE(pathIsUnder(dir + "/missing", dir + "/missing/x"));

    LoadLimits sandbox;
    sandbox.baseDir = dir + "/base";
    EXPECT_TRUE(loadModel(dir + "/base/quad.obj", sandbox).ok());
    expectRefused(dir + "/base/sub/out/quad.obj", "outside the base folder", sandbox);
    write(dir + "/base", "model.fbx", "; not pre-scanned\n");
    expectRefused(dir + "/base/model.fbx", "only glTF", sandbox);
    // A texture the material names outside the folder.
    write(dir + "/outside", "t.png", "not read");
    write(dir + "/base", "m.mtl", "newmtl m\nmap_Kd ../outside/t.png\n");
    write(dir + "/base", "textured.obj",
          "mtllib m.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0 1\nusemtl m\n"
          "f 1/1 2/2 3/3\n");
    expectRefused(dir + "/base/textured.obj", "outside the base folder", sandbox);
}
