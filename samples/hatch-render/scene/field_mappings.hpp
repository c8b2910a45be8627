// The stroke mappings of the draws whose material maps by field (TextureMapping::Field):
// loaded from the cache next to the model (MODEL.hatch-field/KEY.hfield, one file per mesh) or in
// the TAM cache folder (field/KEY.hfield), else computed by
// hatch::form and cached; a cache that cannot be written is a warning, never a failure.
#pragma once

#include "render_failure.hpp"
#include "render_options.hpp"
#include "scene_objects.hpp"

#include <optional>

namespace hatch::render_cli {

/// Replaces each such draw's mesh by its mapped mesh (MeshData::patchCoords filled). Prints one
/// line per computed or loaded mapping. A mapping that cannot be computed is a runtime failure.
std::optional<RenderFailure> applyFieldMappings(const RenderOptions& options,
                                                SceneContent& content);

} // namespace hatch::render_cli
