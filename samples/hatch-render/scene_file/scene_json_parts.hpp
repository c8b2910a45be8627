// The parts of a scene file that are read by their own code (scene_json_objects.cpp,
// scene_json_lights.cpp) rather than through hatch-render's flags.
#pragma once

#include "json_value.hpp"
#include "render_options.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace hatch::render_cli {

inline constexpr size_t kMaxSceneObjects = 64;
inline constexpr size_t kMaxNamedTams = 8; ///< "tams" of a scene, besides its own

/// `value` relative to `folder` unless it is absolute.
std::string resolvePath(const std::filesystem::path& folder, const std::string& value);

/// "objects": an array of 1..kMaxSceneObjects objects.
Result<std::vector<SceneObject>> readObjects(const Json& value, const std::string& path,
                                             const std::filesystem::path& folder);

/// "lights": an array of 1..kMaxLights lights.
Result<std::vector<Light>> readLights(const Json& value, const std::string& path);

} // namespace hatch::render_cli
