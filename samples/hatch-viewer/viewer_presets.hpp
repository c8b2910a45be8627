// Presets: scene files that reproduce the thesis's figures (docs/figures/thesis/*.json, the
// same files hatch-render renders for docs/thesis_figures.md), by name.
#pragma once

#include <span>
#include <string>
#include <string_view>

namespace hatch::viewer {

struct Preset {
    const char* name;  ///< the scene file's name without ".json", e.g. "fig6_13"
    const char* title; ///< for the menu
};

/// Every preset, in menu order.
std::span<const Preset> presets();

const Preset* findPreset(std::string_view name);

/// "fig3_2, fig3_2_tam, …", for messages.
std::string presetNames();

/// The folder of the preset files: $HATCH_PRESET_DIR, else the source tree's
/// docs/figures/thesis (compiled in).
std::string presetFolder();

/// presetFolder()/NAME.json.
std::string presetPath(const Preset& preset);

} // namespace hatch::viewer
