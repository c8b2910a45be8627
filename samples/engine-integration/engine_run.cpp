#include "engine_run.hpp"

#include "background_pass.hpp"
#include "color_format.hpp"
#include "frame_ring.hpp"
#include "host_device.hpp"
#include "host_error.hpp"
#include "host_frame.hpp"
#include "host_instance.hpp"
#include "scene.hpp"
#include "tam_source.hpp"

#include "hatch/mesh.hpp"
#include "hatch/renderer.hpp"

#include <optional>

namespace host {

namespace {

constexpr uint32_t kFramesInFlight = 2;

/// The host's own colours for its background, blue at the top to green at the bottom:
/// saturated all the way, so neither hatch's black ink nor its white paper can be mistaken
/// for them (tests/engine_integration_test.cpp checks for exactly these).
Gradient backgroundGradient() {
    return {{0.14f, 0.30f, 0.66f, 1.0f}, {0.25f, 0.62f, 0.32f, 1.0f}};
}

/// The host's own geometry around the mesh (tests/engine_integration_test.cpp checks for exactly
/// these): a red wall in front of its left part, drawn before hatch, and a yellow panel behind
/// its right part, drawn after hatch.
HostQuad frontWall() {
    return {{-0.75f, -0.5f, -0.3f, 0.5f}, {0.9f, 0.1f, 0.1f}, 0.1f};
}
HostQuad backPanel() {
    return {{0.3f, -0.5f, 0.75f, 0.5f}, {0.95f, 0.8f, 0.05f}, 0.9999f};
}

hatch::Material material(MeshChoice mesh) {
    hatch::Material result;
    result.tone = hatch::ToneEvaluation::Filtered;
    // u runs twice around the torus; the knot's u already counts tube circumferences.
    result.tiling = mesh == MeshChoice::Torus ? 2.0f : 1.0f;
    return result;
}

std::string tamDescription(const TamRequest& request, const hatch::bake::Tam& tam) {
    if (!request.path.empty())
        return request.path;
    std::string text = "baked ";
    text += std::to_string(tam.toneCount);
    text += " tones, ";
    text += std::to_string(tam.finestSize);
    text += " px";
    return text;
}

} // namespace

RunSummary runEngine(const Options& options, ValidationLog& validation) {
    // A TAM file is read first, so that a bad path fails before any Vulkan set-up.
    std::optional<hatch::bake::Tam> tamFile;
    if (!options.tam.path.empty())
        tamFile = loadTam(options.tam.path);

    HostInstance instance(options.validation, validation);
    HostDevice device(instance, options.device);
    const VkFormat colorFormat = chooseColorFormat(device, options.format);
    const hatch::DeviceHandles handles = device.hatchHandles();

    // Set-up work that submits and waits on the host's queue: before any frame is recorded.
    const hatch::bake::Tam tam = tamFile ? std::move(*tamFile) : bakeTam(handles, options.tam);
    hatch::RendererDesc desc;
    desc.colorFormat = colorFormat;
    desc.depthFormat = kDepthFormat;
    desc.framesInFlight = kFramesInFlight;
    hatch::Renderer renderer = unwrap(hatch::Renderer::create(handles, desc), "hatch::Renderer");
    const hatch::TamId tamId =
        unwrap(renderer.createTam({tam.finestSize, tam.toneCount, tam.mipCount, tam.texels}),
               "hatch::Renderer::createTam");
    hatch::Material hatchMaterial = material(options.mesh);
    hatchMaterial.tam = tamId;
    const hatch::MeshId mesh = unwrap(renderer.uploadMesh(options.mesh == MeshChoice::Torus
                                                              ? hatch::makeTorus(64, 32)
                                                              : hatch::makeTrefoilKnot(192, 16)),
                                      "hatch::Renderer::uploadMesh");

    const VkExtent2D extent{options.width, options.height};
    const BackgroundPass background(device, colorFormat, kDepthFormat);
    const HostGeometry geometry(device, colorFormat, kDepthFormat);
    const HostQuad before = frontWall(), after = backPanel();
    // Declared last: its destructor waits for the frames in flight before anything they use
    // (the renderer's uniform slots, the background pipeline) is destroyed.
    FrameRing frames(device, {extent, colorFormat, kDepthFormat, kFramesInFlight});

    const float aspect = float(options.width) / float(options.height);
    // Compile hatch's pipelines before the first frame (the lights keep their types).
    unwrap(renderer.prepare(std::span(&hatchMaterial, 1),
                            sceneFrame(0, options.frames, aspect, mesh).lights),
           "hatch::Renderer::prepare");
    for (uint32_t i = 0; i < options.frames; ++i) {
        // Waits on the fence of frame i - 2: its images, its readback buffer and hatch's
        // uniform slot i % 2 are free again.
        FrameSlot& slot = frames.begin(i);
        const SceneFrame scene = sceneFrame(i, options.frames, aspect, mesh);
        FrameContent content;
        content.background = backgroundGradient();
        content.hatchFrame.camera = scene.camera;
        content.hatchFrame.materials = std::span(&hatchMaterial, 1);
        content.hatchFrame.ambientStrength = 0.08f;
        content.hatchFrame.lights = scene.lights;
        content.hatchFrame.frameIndex = i;
        content.items = std::span(&scene.item, 1);
        content.before = std::span(&before, 1);
        content.after = std::span(&after, 1);
        content.separatePasses = options.separatePasses;
        recordFrame(device.api(), slot, extent, background, geometry, renderer, content);
        frames.submit(slot);
    }

    FrameSlot& last = frames.slot(options.frames - 1);
    frames.finish(last);
    const size_t pixels = size_t(options.width) * options.height;
    const auto* texels = static_cast<const uint8_t*>(last.readback.mapped);
    return {device.name(),
            formatName(colorFormat),
            formatName(kDepthFormat),
            tamDescription(options.tam, tam),
            options.frames,
            toRgb8(colorFormat, std::span(texels, last.readback.size), pixels)};
}

} // namespace host
