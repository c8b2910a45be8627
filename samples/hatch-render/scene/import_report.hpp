// hatch-render --info: what the import made of each model object, and of its meshes' UVs.
#pragma once

#include "render_options.hpp"
#include "scene_objects.hpp"

#include <string>

namespace hatch::render_cli {

/// Lines of text: per model object its file, up axis (and where it came from) and clip; per
/// mesh its triangles, UV quality (measureUvQuality: median and 90th-percentile stretch,
/// median anisotropy, % of area anisotropic beyond 2, off scale, flipped, degenerate), the
/// mapping TextureMapping::Auto picks, its sides, alpha and vertex colours; then the
/// procedural meshes' triangles and UV quality. Names and paths escaped.
std::string importReport(const RenderOptions& options, const SceneContent& content);

} // namespace hatch::render_cli
