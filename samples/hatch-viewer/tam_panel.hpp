// The control panel's TAM section: the TAMs in use (loaded at start, or at run time from a KTX2
// path), and for the chosen one: its spec with every field editable, "re-bake" with a progress
// bar and cancel, and exports as KTX2 and as a contact-sheet PNG. Errors are shown in the panel
// and written to stderr; nothing else changes.
#pragma once

#include "tam_cells_view.hpp"
#include "viewer_actions.hpp"

#include "hatch/bake/tam_spec.hpp"

#include <cstddef>
#include <string>
#include <vector>

namespace hatch::viewer {

/// What the TAM section keeps between frames.
struct TamPanelState {
    std::string loadPath;
    size_t selected = 0;                 ///< the TAM re-baked and exported
    size_t draftOf = SIZE_MAX;           ///< the TAM `draft` was taken from
    bake::TamSpec draft;                 ///< the spec being edited
    std::vector<std::string> fieldText;  ///< per bake::specFields(), as typed
    std::vector<std::string> fieldError; ///< per field: why the text is refused (empty: ok)
    std::string ktx2Path = "tam.ktx2";
    std::string sheetPath = "tam_sheet.png";
    std::string message; ///< the last action's outcome
    bool messageIsError = false;
    int stepsPerFrame = 0;         ///< 0: auto
    TamCellsView* cells = nullptr; ///< the cell view, where the viewer has one
    int swapPath = 0;              ///< SwapPath
};

/// The section, appended to the control panel's window ("hatch": ImGui appends to a window
/// begun again in the same frame); a re-bake's progress bar shows even with the section closed.
void drawTamSection(ViewerState& state, TamPanelState& ui);

} // namespace hatch::viewer
