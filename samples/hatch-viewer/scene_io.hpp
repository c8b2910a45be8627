// Opening and saving scenes at run time: the options of a scene file or a model file opened
// over the running scene, and the running scene as a scene file (hatch-render's format).
#pragma once

#include "render_options.hpp"
#include "scene_poser.hpp"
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
/// camera with its pan, the lights, the ambient light, each object's transform, material,
/// tiling and TAM, the spin, orbit and zoom rates), at the window's size. With `pose`, as
/// drawn now: each object's transform turned by its spin so far, the lights and the camera by
/// their orbits so far (so hatch-render draws the same picture); without, as it was before the
/// animation moved it (what "modified" compares: a playing animation is no edit). Written
/// relative to `folder`.
std::string sceneText(const render_cli::RenderOptions& scene, const ViewerControls& controls,
                      const ViewerScene& shown, const ScenePoser* pose, const std::string& folder);

/// sceneText() written atomically to `path`.
Result<void> saveScene(const render_cli::RenderOptions& scene, const ViewerControls& controls,
                       const ViewerScene& shown, const ScenePoser* pose, const std::string& path);

} // namespace hatch::viewer
