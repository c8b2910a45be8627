// Each object's material: the scene's shading with the object's own shading keys over it, and
// the TAM it names.
#pragma once

#include "render_failure.hpp"
#include "render_options.hpp"

#include "hatch/renderer.hpp"

#include <variant>
#include <vector>

namespace hatch::render_cli {

/// One material per object of `options` (the default knot when it has none), each with
/// Material::tam set to the id of its TAM: `defaultTam` for the scene's TAM, else
/// namedTams[i] for options.tams[i].
std::variant<std::vector<Material>, RenderFailure>
objectMaterials(const RenderOptions& options, TamId defaultTam,
                const std::vector<TamId>& namedTams);

} // namespace hatch::render_cli
