// hatch-render's import flags on small models the test writes: --mapping uv on a mesh without
// UVs, missing textures (a warning, or --strict-textures), --up and --rotate, --info's import
// report (UV quality, sides, alpha, vertex colours), framing over a clip, and double-sided
// parts drawn from behind with an outline.
#include "image_compare.hpp"
#include "process_runner.hpp"
#include "test_models.hpp"
#include "test_paths.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

using hatch::test::contains;
using hatch::test::expectBadInput;
using hatch::test::runHatchRender;
using hatch::test::RunResult;
using hatch::test::writeText;
namespace fs = std::filesystem;

namespace {

const std::vector<std::string> kTinySpecFlags = {"--tone-count",      "4",  "--candidates",  "16",
                                                 "--candidates-dark", "16", "--finest-size", "64",
                                                 "--level-count",     "2"};

RunResult render(std::vector<std::string> args) {
    args.insert(args.end(), kTinySpecFlags.begin(), kTinySpecFlags.end());
    return runHatchRender(args);
}

std::string modelsDir() {
    return hatch::test::dataDir() + "/models";
}

TEST(RenderImport, UvMappingOnAMeshWithoutUvsIsBadInput) {
    const std::string dir = hatch::test::scratchDir("render_import_no_uvs");
    const RunResult run = render(
        {"--model", modelsDir() + "/quad_nouv.obj", "--mapping", "uv", "--out", dir + "/out.png"});
    expectBadInput(run, "hatch-render", "has no UVs, so the TAM cannot be mapped by UVs");
    EXPECT_FALSE(fs::exists(dir + "/out.png"));
    // Auto (and triplanar) draw it.
    EXPECT_EQ(render({"--model", modelsDir() + "/quad_nouv.obj", "--width", "32", "--height", "32",
                      "--out", dir + "/auto.png"})
                  .exitCode,
              0);
}

TEST(RenderImport, MissingTextureWarnsUnlessStrict) {
    const std::string dir = hatch::test::scratchDir("render_import_texture");
    writeText(dir + "/quad.mtl", "newmtl m\nKd 1 1 1\nmap_Kd gone\x01.png\n");
    writeText(dir + "/quad.obj", "mtllib quad.mtl\nv -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\n"
                                 "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nusemtl m\n"
                                 "f 1/1 2/2 3/3\nf 1/1 3/3 4/4\n");
    RunResult run = render({"--model", dir + "/quad.obj", "--width", "32", "--height", "32",
                            "--out", dir + "/lenient.png"});
    ASSERT_EQ(run.exitCode, 0) << run.err;
    const std::vector<std::string> errLines = hatch::test::lines(run.err);
    ASSERT_EQ(errLines.size(), 1u) << run.err;
    EXPECT_TRUE(errLines[0].starts_with("hatch-render: warning: --model: ")) << run.err;
    EXPECT_TRUE(contains(errLines[0], "gone\\x01.png")) << "named, escaped: " << run.err;
    EXPECT_TRUE(fs::exists(dir + "/lenient.png"));

    run = render({"--model", dir + "/quad.obj", "--strict-textures", "--out", dir + "/strict.png"});
    expectBadInput(run, "hatch-render", "no such file");
    EXPECT_FALSE(fs::exists(dir + "/strict.png"));
}

TEST(RenderImport, BadImportFlagsAreBadInput) {
    expectBadInput(render({"--up", "w"}), "hatch-render", "--up 'w': expected x, y, z");
    expectBadInput(render({"--rotate", "1,2"}), "hatch-render", "--rotate '1,2'");
}

TEST(RenderImport, HelpListsTheImportFlags) {
    const RunResult run = runHatchRender({"--help"});
    ASSERT_EQ(run.exitCode, 0) << run.err;
    for (const char* flag :
         {"--up x|y|z|-x|-y|-z", "--rotate X,Y,Z", "--strict-textures", "--info", "Model import"})
        EXPECT_TRUE(contains(run.out, flag)) << flag;
}

TEST(RenderImport, InfoReportsEachMesh) {
    const std::string dir = hatch::test::scratchDir("render_import_info");
    writeText(dir + "/materials.gltf", hatch::test::materialsGltf());
    RunResult run = runHatchRender({"--model", dir + "/materials.gltf", "--info"});
    ASSERT_EQ(run.exitCode, 0) << run.err;
    EXPECT_TRUE(contains(run.out, "3 meshes, up +Y from default")) << run.out;
    EXPECT_TRUE(contains(run.out, "mesh 'leaf': 2 triangles, UVs: stretch median 1.00 p90 1.00"))
        << run.out;
    EXPECT_TRUE(contains(run.out, "auto mapping: uv, double-sided, alpha mask (cutoff 0.30)"))
        << run.out;
    EXPECT_TRUE(contains(run.out, "mesh 'painted'")) << run.out;
    EXPECT_TRUE(contains(run.out, "per-vertex colours (4)")) << run.out;
    EXPECT_TRUE(contains(run.out, "warning: --model: mesh 'glass': alpha blending (BLEND) is "
                                  "taken as a cutout"))
        << run.out;

    writeText(dir + "/stretched.gltf", hatch::test::capeGltf(6));
    run = runHatchRender({"--model", dir + "/stretched.gltf", "--info", "--up", "z"});
    ASSERT_EQ(run.exitCode, 0) << run.err;
    EXPECT_TRUE(contains(run.out, "up +Z from --up")) << run.out;
    EXPECT_TRUE(contains(run.out, "anisotropy median 6.00, 100.0 % of area anisotropic > 2"))
        << run.out;
    EXPECT_TRUE(contains(run.out, "auto mapping: triplanar (the UVs are unfit)")) << run.out;
}

/// The fraction of the image's outermost `border` pixels that are darker than paper.
double inkOnBorder(const std::string& path, uint32_t border) {
    const auto image = hatch::test::readPng(path);
    if (!image)
        return -1;
    size_t inked = 0, total = 0;
    for (uint32_t y = 0; y < image->height; ++y)
        for (uint32_t x = 0; x < image->width; ++x) {
            if (x >= border && y >= border && x + border < image->width &&
                y + border < image->height)
                continue;
            ++total;
            inked += image->darkness(x, y) > 0.1 ? 1 : 0;
        }
    return double(inked) / double(total);
}

TEST(RenderImport, AnimatedModelStaysInFrameOverItsClip) {
    const std::string dir = hatch::test::scratchDir("render_import_framing");
    writeText(dir + "/corpse.gltf", hatch::test::corpseGltf(3.0f));
    const RunResult run = render({"--model", dir + "/corpse.gltf", "--animation", "rise",
                                  "--frames", "4", "--fps", "4", "--width", "64", "--height", "64",
                                  "--camera-elevation", "0", "--out", dir + "/f.png"});
    ASSERT_EQ(run.exitCode, 0) << run.err;
    for (const char* frame : {"f_0000.png", "f_0001.png", "f_0002.png", "f_0003.png"})
        EXPECT_EQ(inkOnBorder(dir + "/" + frame, 2), 0.0) << frame << " touches the border";
}

/// The fraction of the quad's pixels (not paper-white) that are outline black.
double blackFraction(const std::string& path) {
    const auto image = hatch::test::readPng(path);
    if (!image)
        return -1;
    size_t black = 0, drawn = 0;
    for (uint32_t y = 0; y < image->height; ++y)
        for (uint32_t x = 0; x < image->width; ++x) {
            const double d = image->darkness(x, y);
            if (d < 0.02)
                continue;
            ++drawn;
            black += d > 0.98 ? 1 : 0;
        }
    return drawn ? double(black) / double(drawn) : -1;
}

/// The fraction of the image's pixels that are paper white.
double whiteFraction(const std::string& path) {
    const auto image = hatch::test::readPng(path);
    if (!image)
        return -1;
    size_t white = 0;
    for (uint32_t y = 0; y < image->height; ++y)
        for (uint32_t x = 0; x < image->width; ++x)
            white += image->darkness(x, y) < 0.02 ? 1 : 0;
    return double(white) / double(size_t(image->width) * image->height);
}

// An alpha-masked leaf whose texture is transparent on its left half: cut there. The same leaf
// as OPAQUE covers it.
TEST(RenderImport, AlphaMaskCutsTheLeaf) {
    const std::string dir = hatch::test::scratchDir("render_import_alpha_mask");
    hatch::test::RgbaImage image{2, 1, {128, 128, 128, 0, 128, 128, 128, 255}};
    ASSERT_TRUE(hatch::test::writePng(image, dir + "/leaf.png"));
    writeText(dir + "/mask.gltf", hatch::test::texturedLeafGltf("leaf.png", "MASK"));
    writeText(dir + "/opaque.gltf", hatch::test::texturedLeafGltf("leaf.png", "OPAQUE"));
    for (const char* name : {"mask", "opaque"}) {
        const RunResult run =
            render({"--model", dir + "/" + name + ".gltf", "--width", "64", "--height", "64",
                    "--camera-elevation", "0", "--validation", "--out", dir + "/" + name + ".png"});
        ASSERT_EQ(run.exitCode, 0) << run.err;
    }
    const double opaque = whiteFraction(dir + "/opaque.png");
    const double mask = whiteFraction(dir + "/mask.png");
    // The quad covers a good part of the image; the mask removes about half of it.
    EXPECT_LT(opaque, 0.8);
    EXPECT_GT(mask - opaque, 0.5 * (1 - opaque) * 0.6) << "opaque " << opaque << " mask " << mask;
}

// A PLY quad whose left vertices are red and right ones blue (MeshData::colors), drawn with
// --show-object-color: the picture is red on the left and blue on the right, not the mean's
// purple all over (what the import drew before the per-vertex colour stream).
TEST(RenderImport, VertexColoursShowPerVertex) {
    const std::string dir = hatch::test::scratchDir("render_import_vertex_colours");
    writeText(dir + "/quad.ply", "ply\nformat ascii 1.0\nelement vertex 4\n"
                                 "property float x\nproperty float y\nproperty float z\n"
                                 "property uchar red\nproperty uchar green\nproperty uchar blue\n"
                                 "element face 2\nproperty list uchar int vertex_indices\n"
                                 "end_header\n"
                                 "-1 -1 0 255 0 0\n1 -1 0 0 0 255\n1 1 0 0 0 255\n"
                                 "-1 1 0 255 0 0\n3 0 1 2\n3 0 2 3\n");
    const std::string out = dir + "/quad.png";
    const RunResult run =
        render({"--model", dir + "/quad.ply", "--width", "64", "--height", "64",
                "--camera-elevation", "0", "--show-object-color", "--validation", "--out", out});
    ASSERT_EQ(run.exitCode, 0) << run.err;
    EXPECT_TRUE(run.err.find("warning") == std::string::npos) << run.err;
    const auto image = hatch::test::readPng(out);
    ASSERT_TRUE(image);
    // Per column band: mean red minus blue over the pixels the quad colours (not grey).
    auto redOverBlue = [&](uint32_t x0, uint32_t x1, size_t& coloured) {
        double sum = 0;
        coloured = 0;
        for (uint32_t y = 0; y < image->height; ++y)
            for (uint32_t x = x0; x < x1; ++x) {
                const int r = image->at(x, y, 0), g = image->at(x, y, 1), b = image->at(x, y, 2);
                if (std::max({r, g, b}) - std::min({r, g, b}) < 40)
                    continue;
                sum += r - b;
                ++coloured;
            }
        return coloured ? sum / double(coloured) : 0.0;
    };
    size_t left = 0, right = 0;
    const double leftBias = redOverBlue(0, image->width / 4, left);
    const double rightBias = redOverBlue(image->width * 3 / 4, image->width, right);
    ASSERT_GT(left, 20u);
    ASSERT_GT(right, 20u);
    EXPECT_GT(leftBias, 80.0) << "the left of the quad is red";
    EXPECT_LT(rightBias, -80.0) << "the right of the quad is blue";
}

TEST(RenderImport, DoubleSidedPartSeenFromBehindKeepsItsHatching) {
    const std::string dir = hatch::test::scratchDir("render_import_double_sided");
    writeText(dir + "/cape.gltf", hatch::test::curvedCapeGltf());
    const std::vector<std::string> common = {"--model",
                                             dir + "/cape.gltf",
                                             "--width",
                                             "64",
                                             "--height",
                                             "64",
                                             "--camera-azimuth",
                                             "180",
                                             "--camera-elevation",
                                             "10",
                                             "--outline-width",
                                             "2",
                                             "--light",
                                             "dir:0.3,-0.2,1:0.5",
                                             "--validation"};
    std::vector<std::string> args = common;
    args.insert(args.end(), {"--out", dir + "/behind.png"});
    const RunResult run = render(args);
    ASSERT_EQ(run.exitCode, 0) << run.err;
    const double black = blackFraction(dir + "/behind.png");
    EXPECT_GT(black, 0.0) << "the outline shows";
    EXPECT_LT(black, 0.3) << "the back side is hatched, not solid outline colour";
}

} // namespace
