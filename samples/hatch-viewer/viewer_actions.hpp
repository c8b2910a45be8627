// Viewer actions: the edits the control panel's light, material, TAM and re-bake sections make,
// as plain functions, so that non-interactive runs (--action, a script file of timed actions)
// drive the viewer through the same code as the UI. Each checks its arguments and returns an
// Error (one line) without changing anything when they are bad.
//
// The text form (runAction), one action a line, words separated by spaces:
//   add-light directional|point|spot
//   remove-light L
//   light L FIELD VALUE       type, position X,Y,Z, direction X,Y,Z, color R,G,B, intensity F,
//                             start F, range F, inner DEGREES, outer DEGREES
//   object O FIELD VALUE      color R,G,B, surface off|as-is|hatched, ambient-scale F,
//                             box-filter CELL (0 or a power of two), box-transition
//                             crossfade|hard, mapping auto|uv|triplanar, double-sided
//                             true|false, show-object-color true|false, hatching true|false,
//                             tam T (an index into the TAM list or a TAM's name)
//   load-tam PATH.ktx2
//   rebake [T] [KEY=VALUE ...] re-bake TAM T (default 0) from its spec with hatch-bake's keys
//                             changed (tone-count=6, style=parallel, …)
//   cancel-rebake
//   export-tam T ktx2|sheet PATH
//   show-tam-cells T          opens the TAM section on TAM T and its cell view
// L, O and T count from 0.
#pragma once

#include "live_rebake.hpp"
#include "viewer_controls.hpp"
#include "viewer_options.hpp"
#include "viewer_scene.hpp"

#include "hatch/bake/tam_spec.hpp"
#include "hatch/result.hpp"

#include <cstddef>
#include <string>
#include <string_view>

namespace hatch::viewer {

/// What the actions edit: the UI's controls, the scene (TAMs) and the re-bake.
struct ViewerState {
    ViewerControls& controls;
    ViewerScene& scene;
    LiveRebake& rebake;
};

/// A light of `type` with a position and direction that light the scene's centre.
Result<void> addLight(ViewerControls& controls, LightType type);
Result<void> removeLight(ViewerControls& controls, size_t light);
/// Changes the type; a point or spot light that had no position gets one.
Result<void> setLightType(ViewerControls& controls, size_t light, LightType type);
/// One field of a light from text (the names of the text form above).
Result<void> setLightField(ViewerControls& controls, size_t light, std::string_view field,
                           std::string_view value);

/// One material or object field of object `object` from text (the names above).
Result<void> setObjectField(ViewerState& state, size_t object, std::string_view field,
                            std::string_view value);

/// Loads a KTX2 TAM into the scene's TAM list (loadTamFile); returns its index.
Result<size_t> loadTam(ViewerState& state, const std::string& path);
/// Object `object` hatches with scene.tams[tam].
Result<void> setObjectTam(ViewerState& state, size_t object, size_t tam);

/// Re-bakes scene.tams[tam] with `spec` while the viewer keeps drawing (LiveRebake).
Result<void> startRebake(ViewerState& state, const bake::TamSpec& spec, size_t tam);
void cancelRebake(ViewerState& state);

enum class TamExport { Ktx2, ContactSheet };
Result<void> exportTam(const ViewerState& state, size_t tam, TamExport kind,
                       const std::string& path);

/// Runs one action of the text form.
Result<void> runAction(ViewerState& state, std::string_view line);

/// "[@FRAME ]TEXT" (--action): the frame and the action, whose verb must be known. The rest is
/// checked when it runs (it depends on the scene).
Result<ScheduledAction> parseScheduledAction(std::string_view text);

} // namespace hatch::viewer
