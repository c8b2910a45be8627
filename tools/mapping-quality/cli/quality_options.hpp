// The command line of hatch-mapping-quality.
#pragma once

#include "hatch/form/stroke_mapping.hpp"
#include "hatch/mapping_quality/measure_scene.hpp"
#include "hatch/samples/failure.hpp"

#include <cstdint>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace hatch::mapping_quality {

/// A mapping to measure, by the name the command line and the tables use.
enum class MappingChoice { Uv, Triplanar, Field };
const char* mappingName(MappingChoice mapping);

struct QualityOptions {
    std::vector<std::string> models; ///< files or builtin:NAME, in order
    std::vector<MappingChoice> mappings{MappingChoice::Uv, MappingChoice::Triplanar,
                                        MappingChoice::Field};
    uint32_t width = 512, height = 512;
    uint32_t cellSize = 32;
    double minCoverage = 0.95;
    float tiling = 4.0f;       ///< UV mapping: TAM repetitions per UV unit
    float objectTiling = 8.0f; ///< triplanar and field: repetitions across the object's size
    float patchSpacing = hatch::form::StrokeMappingOptions{}.patchSpacing; ///< field mapping
    /// Field mapping: the patches before field-aligned flattening and phase matching (the
    /// exponential map in the centre's direction, random offsets).
    bool expMapPatches = false;
    /// Field mapping: hatch::form::StrokeMappingOptions::seed (the first patch's random
    /// offset per connected part: the phase chain starts elsewhere, the same algorithm).
    uint32_t seed = hatch::form::StrokeMappingOptions{}.seed;
    OrbitView view;
    std::string jsonPath; ///< empty: no JSON file
    std::string imageDir; ///< empty: no images
    std::string device = "auto";
    bool validation = false;
    bool perCell = false; ///< every measured cell in the JSON too
};

enum class QualityCommand { Measure, Help, Version };

struct ParsedQuality {
    QualityCommand command = QualityCommand::Measure;
    QualityOptions options;
};

/// Parses the arguments after the program name; every mistake is a bad-input Failure.
std::variant<ParsedQuality, samples::Failure>
parseQualityCommandLine(const std::vector<std::string_view>& args);

/// The --help text.
std::string qualityUsage();

} // namespace hatch::mapping_quality
