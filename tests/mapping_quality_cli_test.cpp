// hatch-mapping-quality end to end: bad input exits 2 with one line before any work, a
// measurement of a built-in mesh under validation exits 0 with its table and JSON.
#include "process_runner.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace hatch::test {
namespace {

#ifndef HATCH_MAPPING_QUALITY_EXE
#define HATCH_MAPPING_QUALITY_EXE ""
#endif

const std::string kProgram = "hatch-mapping-quality";

RunResult runTool(const std::vector<std::string>& args) {
    return runProgram(HATCH_MAPPING_QUALITY_EXE, args);
}

TEST(MappingQualityCli, BadInputIsRefusedBeforeAnyWork) {
    expectBadInput(runTool({}), kProgram, "no --model");
    expectBadInput(runTool({"--model", "/nonexistent/model.obj"}), kProgram,
                   "not a readable regular file");
    expectBadInput(runTool({"--model", "builtin:plane", "--mapping", "uv,cubes"}), kProgram,
                   "--mapping");
    expectBadInput(runTool({"--model", "builtin:plane", "--size", "12x9000"}), kProgram, "--size");
    expectBadInput(runTool({"--model", "builtin:plane", "--cell", "3"}), kProgram, "--cell");
    expectBadInput(runTool({"--model", "builtin:teapot"}), kProgram, "unknown built-in mesh");
    expectBadInput(runTool({"--model", "builtin:plane", "--frobnicate"}), kProgram, "frobnicate");
    expectBadInput(runTool({"--model", "builtin:plane", "--per-cell"}), kProgram, "--json");
    expectBadInput(runTool({"--model", "builtin:plane", "--seed", "1.5"}), kProgram, "--seed");
    expectBadInput(runTool({"--model", "builtin:plane", "--seed", "-1"}), kProgram, "--seed");
}

TEST(MappingQualityCli, HelpAndVersion) {
    const RunResult help = runTool({"--help"});
    EXPECT_EQ(help.exitCode, 0);
    EXPECT_TRUE(contains(help.out, "--mapping"));
    const RunResult version = runTool({"--version"});
    EXPECT_EQ(version.exitCode, 0);
    EXPECT_TRUE(contains(version.out, kProgram));
}

TEST(MappingQualityCli, MeasuresABuiltinMeshUnderValidation) {
    const std::filesystem::path dir =
        std::filesystem::path(HATCH_BINARY_DIR) / "test-output" / "mapping_quality_cli";
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    const std::string json = (dir / "table.json").string();
    const RunResult run =
        runTool({"--model", "builtin:torus", "--mapping", "uv,triplanar", "--size", "256x256",
                 "--device", "lavapipe", "--validation", "--json", json, "--per-cell", "--images",
                 (dir / "images").string()});
    ASSERT_EQ(run.exitCode, 0) << run.err;
    EXPECT_TRUE(contains(run.out, "builtin:torus")) << run.out;
    EXPECT_TRUE(contains(run.out, "triplanar"));

    std::ifstream in(json);
    std::stringstream text;
    text << in.rdbuf();
    const nlohmann::json table = nlohmann::json::parse(text.str());
    ASSERT_EQ(table["rows"].size(), 2u);
    for (const nlohmann::json& row : table["rows"]) {
        EXPECT_EQ(row["model"], "builtin:torus");
        EXPECT_GT(row["cells"].get<int>(), 4);
        EXPECT_GT(row["width"]["median"].get<double>(), 0.5);
        EXPECT_GE(row["width"]["ratio"].get<double>(), 1.0);
        // The new measures: stroke length (longer than a stroke is wide), ends per length,
        // and the angle to the raw curvature directions (a torus is anisotropic everywhere).
        EXPECT_GT(row["stroke_length"]["median"].get<double>(), 5.0);
        EXPECT_LE(row["stroke_length"]["p10"].get<double>(),
                  row["stroke_length"]["median"].get<double>());
        EXPECT_GE(row["ends_per_1000px"].get<double>(), 0.0);
        EXPECT_GT(row["curvature_cells"].get<int>(), 0);
        EXPECT_LE(row["angle_to_curvature"]["median"].get<double>(), 90.0);
        ASSERT_EQ(row["cell_records"].size(), row["cells"].get<size_t>());
        for (const nlohmann::json& cell : row["cell_records"]) {
            EXPECT_GE(cell["coverage"].get<double>(), 0.95);
            EXPECT_GT(cell["width"].get<double>(), 0.0);
            EXPECT_LE(cell["angle_to_field"].get<double>(), 90.0);
            EXPECT_GT(cell["strokes_traced"].get<int>(), 0);
        }
    }
    EXPECT_EQ(entriesOf((dir / "images").string()),
              (std::set<std::string>{"builtin_torus_uv.png", "builtin_torus_triplanar.png"}));
}

/// An OBJ of two objects: an n × n grid of quads in z = 0 with UVs, and a grid of m × m quads
/// without them beside it (assimp makes each object a part of its own).
std::string twoPartObj(int n, int m) {
    std::ostringstream obj;
    obj << "o with_uvs\n";
    for (int y = 0; y <= n; ++y)
        for (int x = 0; x <= n; ++x)
            obj << "v " << double(x) / n - 1.0 << " " << double(y) / n - 0.5 << " 0\n"
                << "vt " << double(x) / n << " " << double(y) / n << "\n";
    auto at = [](int x, int y, int side) { return y * (side + 1) + x + 1; };
    for (int y = 0; y < n; ++y)
        for (int x = 0; x < n; ++x) {
            const int a = at(x, y, n), b = at(x + 1, y, n), c = at(x + 1, y + 1, n),
                      d = at(x, y + 1, n);
            obj << "f " << a << "/" << a << " " << b << "/" << b << " " << c << "/" << c << "\n"
                << "f " << a << "/" << a << " " << c << "/" << c << " " << d << "/" << d << "\n";
        }
    const int first = (n + 1) * (n + 1);
    obj << "o without_uvs\n";
    for (int y = 0; y <= m; ++y)
        for (int x = 0; x <= m; ++x)
            obj << "v " << double(x) / m << " " << double(y) / m - 0.5 << " 0\n";
    for (int y = 0; y < m; ++y)
        for (int x = 0; x < m; ++x) {
            const int a = first + at(x, y, m), b = first + at(x + 1, y, m),
                      c = first + at(x + 1, y + 1, m), d = first + at(x, y + 1, m);
            obj << "f " << a << " " << b << " " << c << "\nf " << a << " " << c << " " << d << "\n";
        }
    return obj.str();
}

// A model whose parts do not all have UVs: the UV mapping is measured, the parts without UVs
// drawn triplanar, when at least 90 % of the triangles have UVs (said in a note); with fewer it
// is skipped, saying how many have them.
TEST(MappingQualityCli, UvMappingOfAModelWithSomePartsWithoutUvs) {
    const std::filesystem::path dir =
        std::filesystem::path(HATCH_BINARY_DIR) / "test-output" / "mapping_quality_partial_uvs";
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    std::ofstream((dir / "mostly.obj").string()) << twoPartObj(20, 1); // 800 + 2 triangles
    std::ofstream((dir / "hardly.obj").string()) << twoPartObj(1, 20); // 2 + 800 triangles
    const std::string json = (dir / "table.json").string();
    const RunResult run =
        runTool({"--model", (dir / "mostly.obj").string(), "--model", (dir / "hardly.obj").string(),
                 "--mapping", "uv", "--size", "256x256", "--device", "lavapipe", "--validation",
                 "--json", json});
    ASSERT_EQ(run.exitCode, 0) << run.err;
    EXPECT_TRUE(
        contains(run.out, "(uv on 99.8 % of the triangles, triplanar on the parts without)"))
        << run.out;
    EXPECT_TRUE(contains(run.out, "skipped: too few UVs (0.2 % of the triangles have UVs)"))
        << run.out;
    std::ifstream in(json);
    std::stringstream text;
    text << in.rdbuf();
    const nlohmann::json table = nlohmann::json::parse(text.str());
    ASSERT_EQ(table["rows"].size(), 2u);
    EXPECT_FALSE(table["rows"][0].contains("skipped"));
    EXPECT_TRUE(table["rows"][0].contains("note"));
    EXPECT_GT(table["rows"][0]["covered_cells"].get<int>(), 0);
    EXPECT_TRUE(table["rows"][1].contains("skipped"));
}

std::string fileBytes(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream bytes;
    bytes << in.rdbuf();
    return bytes.str();
}

TEST(MappingQualityCli, TheSeedMovesTheFieldMappingsPatches) {
    // --seed reaches StrokeMappingOptions::seed: the same seed draws the same picture, another
    // seed starts the phase chain elsewhere and draws a different one.
    const std::filesystem::path dir =
        std::filesystem::path(HATCH_BINARY_DIR) / "test-output" / "mapping_quality_cli_seed";
    std::filesystem::remove_all(dir);
    auto render = [&](const std::string& seed, const std::string& name) {
        const std::filesystem::path images = dir / name;
        std::filesystem::create_directories(images);
        const RunResult run =
            runTool({"--model", "builtin:torus", "--mapping", "field", "--size", "128x128",
                     "--device", "lavapipe", "--seed", seed, "--images", images.string()});
        EXPECT_EQ(run.exitCode, 0) << run.err;
        return fileBytes(images / "builtin_torus_field.png");
    };
    const std::string one = render("1", "one"), again = render("1", "again"),
                      two = render("2", "two");
    ASSERT_FALSE(one.empty());
    EXPECT_EQ(one, again);
    EXPECT_NE(one, two);
}

} // namespace
} // namespace hatch::test
