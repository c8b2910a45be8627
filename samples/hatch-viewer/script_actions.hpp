// One action of a script (or of the UI), as words: "set camera distance 4",
// "load preset fig6_13", "clip speed 0.5". Edits of the controls are applied here; the rest
// become requests for the frame loop.
#pragma once

#include "viewer_controls.hpp"
#include "viewer_requests.hpp"

#include "hatch/result.hpp"

#include <optional>
#include <string>
#include <vector>

namespace hatch::viewer {

/// Applies `words` to `controls`, or returns the request it makes. Errors say what was wrong
/// with which word ("set object 3: the scene has 2 objects (0-1)"); `controls` is unchanged on
/// error.
Result<std::optional<ViewerRequest>> runAction(const std::vector<std::string>& words,
                                               ViewerControls& controls);

/// Controls with the most objects and lights a scene can have, for checking a script's actions
/// before any scene is loaded.
ViewerControls scratchControls();

} // namespace hatch::viewer
