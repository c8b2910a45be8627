// What the menus, keys, drops and script actions ask of the viewer beyond editing its
// controls: replacing or saving the scene, screenshots, a re-bake. The frame loop takes them
// at the start of the next frame.
#pragma once

#include <string>

namespace hatch::viewer {

enum class RequestKind {
    OpenScene,    ///< path: a scene file
    OpenModel,    ///< path: a model file, shown alone with the scene's TAM, lights and camera
    LoadPreset,   ///< path: a preset's name (viewer_presets.hpp)
    SaveScene,    ///< path: the scene file to write
    Screenshot,   ///< path: the PNG of this frame; empty: the next numbered one
    ViewerAction, ///< path: a viewer action's text (viewer_actions.hpp: add-light, rebake, …)
    RecordStart,  ///< path: the folder of a recording (frame PNGs and a GIF); empty: "recording"
    RecordStop,   ///< write the recording
    Discard,      ///< forget unsaved changes: a following open goes ahead
};

struct ViewerRequest {
    RequestKind kind = RequestKind::OpenScene;
    std::string path;
    std::string origin; ///< for messages: "script.txt:3", "drop", "menu"
};

} // namespace hatch::viewer
