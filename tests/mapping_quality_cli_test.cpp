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
