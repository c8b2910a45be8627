// Opening and saving scenes at run time: the options of a scene file or a model file opened
// over the running scene, and the running scene as a scene file (hatch-render's format).
#pragma once

#include "render_options.hpp"
#include "viewer_controls.hpp"
#include "viewer_scene.hpp"

#include "hatch/result.hpp"

#include <string>

namespace hatch::viewer {

/// The scene of the scene file at `path`, on the run's device, validation and window size
/// (`run`). The TAM the run has stays unless the file names one (its "tam"). Errors are
/// "PATH: WHERE: WHAT" as on the command line.
Result<render_cli::RenderOptions> sceneFromFile(const render_cli::RenderOptions& run,
                                                const std::string& path);

/// The running scene with its objects replaced by the model file at `path` (its TAM, lights,
/// camera and shading stay).
render_cli::RenderOptions sceneOfModel(const render_cli::RenderOptions& current,
                                       const std::string& path);

/// The running scene as the text of a scene file: `scene` with what the controls changed (the
/// camera, the lights, the ambient light, each object's material, tiling and TAM), at the
/// window's size. Written relative to `folder`.
std::string sceneText(const render_cli::RenderOptions& scene, const ViewerControls& controls,
                      const ViewerScene& shown, const std::string& folder);

/// sceneText() written atomically to `path`.
Result<void> saveScene(const render_cli::RenderOptions& scene, const ViewerControls& controls,
                       const ViewerScene& shown, const std::string& path);

} // namespace hatch::viewer
