// resolveClip: a ClipChoice (an index or a name from the scene or --animation) checked
// against the clips of the model file it plays.
#pragma once

#include "render_failure.hpp"
#include "render_options.hpp"

#include "hatch/assets/skeleton.hpp"

#include <string>
#include <variant>

namespace hatch::render_cli {

/// The index of the clip `choice` names in `skeleton` (of the model file `object` loads). A
/// model without clips, an index out of range or an unknown name is bad input, named by the
/// choice's origin (and the object's, for --animation), listing the clips there are.
std::variant<size_t, RenderFailure>
resolveClip(const ClipChoice& choice, const assets::Skeleton& skeleton, const SceneObject& object);

} // namespace hatch::render_cli
