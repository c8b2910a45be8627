// renderFrames: the device work of one run. Creates the Vulkan context, bakes the TAM when
// there is no --tam, uploads the scene, renders every frame into memory and, with
// --validation, fails on any validation message. Writes nothing.
#pragma once

#include "render_failure.hpp"
#include "render_options.hpp"
#include "scene_objects.hpp"
#include "tam_source.hpp"

#include "hatch/bake/contact_sheet.hpp"
#include "hatch/device.hpp"
#include "hatch/renderer.hpp"

#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace hatch::render_cli {

struct RenderedFrames {
    std::vector<bake::Image8> images; ///< RGB, one per frame
    std::vector<double> frameSeconds; ///< per frame: record, submit, wait and read back
    std::string device;
    std::optional<double> bakeSeconds; ///< set when the TAM was baked here (or found cached)
    std::string cachedTam;             ///< the cache file the scene's TAM came from, if any
    uint32_t toneCount = 0;            ///< of the TAM
    uint32_t finestSize = 0;
    uint32_t levelCount = 0;
};

std::variant<RenderedFrames, RenderFailure> renderFrames(const RenderOptions& options, TamInput tam,
                                                         const SceneContent& content);

/// The renderer's description for `content`: room for the joints of all its skinned draws
/// in every frame.
RendererDesc rendererDescFor(const SceneContent& content);

/// Uploads the scene's textures and meshes to `renderer`; returns the draw items of frame 0
/// (skinned items point at SceneDraw::joints).
std::variant<std::vector<DrawItem>, RenderFailure> uploadScene(Renderer& renderer,
                                                               const SceneContent& content);

/// Creates the renderer and an offscreen target on `device`, uploads the TAMs of `tam` (all
/// loaded) and the scene's meshes and textures, and renders every frame of options.animation
/// into `frames`.
std::optional<RenderFailure> drawFrames(const DeviceHandles& device, const RenderOptions& options,
                                        const TamInput& tam, const SceneContent& content,
                                        RenderedFrames& frames);

} // namespace hatch::render_cli
