#include "viewer_presets.hpp"

#include <array>
#include <cstdlib>
#include <filesystem>

#ifndef HATCH_VIEWER_PRESET_DIR
#define HATCH_VIEWER_PRESET_DIR "docs/figures/thesis"
#endif

namespace hatch::viewer {

namespace {

constexpr std::array<Preset, 20> kPresets = {{
    {"fig3_2", "Fig 3.2: three distances, ordinary mipmaps (the spatial-coherence problem)"},
    {"fig3_2_tam", "Fig 3.2 against the TAM: three distances, the same stroke width"},
    {"fig6_3", "Fig 6.3: the option table (lookup, combine, hatching)"},
    {"fig6_6", "Fig 6.6: four TAMs at run time"},
    {"fig6_8", "Fig 6.8: TAM to box-filtered mips at 8x8 (left) and 32x32 (right)"},
    {"fig6_10_max_hatched", "Fig 6.10: diffuse, max, hatched"},
    {"fig6_10_max_nohatch", "Fig 6.10: diffuse, max, no hatching"},
    {"fig6_10_sum_hatched", "Fig 6.10: diffuse, sum, hatched"},
    {"fig6_10_sum_nohatch", "Fig 6.10: diffuse, sum, no hatching"},
    {"fig6_11_max_hatched", "Fig 6.11: specular, max, hatched"},
    {"fig6_11_max_nohatch", "Fig 6.11: specular, max, no hatching"},
    {"fig6_11_sum_hatched", "Fig 6.11: specular, sum, hatched"},
    {"fig6_11_sum_nohatch", "Fig 6.11: specular, sum, no hatching"},
    {"fig6_12_max_hatched", "Fig 6.12: diffuse + specular, max, hatched"},
    {"fig6_12_max_nohatch", "Fig 6.12: diffuse + specular, max, no hatching"},
    {"fig6_12_sum_hatched", "Fig 6.12: diffuse + specular, sum, hatched"},
    {"fig6_12_sum_nohatch", "Fig 6.12: diffuse + specular, sum, no hatching"},
    {"fig6_13", "Fig 6.13: coloured lights in the hatching"},
    {"fig6_19_vertex", "Fig 6.19: per-vertex tone (Praun)"},
    {"fig6_19_fragment", "Fig 6.19: per-fragment tone"},
}};

} // namespace

std::span<const Preset> presets() {
    return kPresets;
}

const Preset* findPreset(std::string_view name) {
    for (const Preset& preset : kPresets)
        if (name == preset.name)
            return &preset;
    return nullptr;
}

std::string presetNames() {
    std::string names;
    for (const Preset& preset : kPresets)
        names.append(names.empty() ? "" : ", ").append(preset.name);
    return names;
}

std::string presetFolder() {
    if (const char* folder = std::getenv("HATCH_PRESET_DIR"); folder && *folder)
        return folder;
    return HATCH_VIEWER_PRESET_DIR;
}

std::string presetPath(const Preset& preset) {
    return (std::filesystem::path(presetFolder()) / (std::string(preset.name) + ".json")).string();
}

} // namespace hatch::viewer
