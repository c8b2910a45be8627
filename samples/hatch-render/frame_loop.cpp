// drawFrames: the renderer on an offscreen target, one submission per frame.
#include "render_session.hpp"
#include "scene.hpp"

#include "hatch/offscreen.hpp"
#include "hatch/renderer.hpp"

#include <chrono>

namespace hatch::render_cli {

namespace {

struct Scene {
    Renderer renderer;
    MeshId mesh = 0;
};

std::variant<Scene, RenderFailure> makeScene(const DeviceHandles& device,
                                             const RenderOptions& options, const bake::Tam& tam) {
    auto renderer = Renderer::create(device);
    if (!renderer)
        return runtimeError(renderer.error().message);
    if (auto set = renderer->setTam({tam.finestSize, tam.toneCount, tam.mipCount, tam.texels});
        !set)
        return runtimeError(set.error().message);
    auto mesh = renderer->uploadMesh(makeMesh(options.mesh));
    if (!mesh)
        return runtimeError(mesh.error().message);
    return Scene{std::move(*renderer), *mesh};
}

bake::Image8 dropAlpha(const std::vector<uint8_t>& rgba, uint32_t width, uint32_t height) {
    bake::Image8 image{width, height, 3, {}};
    image.pixels.resize(size_t(width) * height * 3);
    for (size_t i = 0, n = size_t(width) * height; i < n; ++i)
        for (size_t c = 0; c < 3; ++c)
            image.pixels[i * 3 + c] = rgba[i * 4 + c];
    return image;
}

} // namespace

std::optional<RenderFailure> drawFrames(const DeviceHandles& device, const RenderOptions& options,
                                        const bake::Tam& tam, RenderedFrames& frames) {
    auto made = makeScene(device, options, tam);
    if (auto* failure = std::get_if<RenderFailure>(&made))
        return *failure;
    Scene& scene = std::get<Scene>(made);
    auto offscreen = Offscreen::create(device, options.width, options.height);
    if (!offscreen)
        return runtimeError(offscreen.error().message);

    RenderTarget target = offscreen->target();
    for (int c = 0; c < 3; ++c)
        target.clearColor[c] = options.shading.hatchBackground[c];
    DrawItem item;
    item.mesh = scene.mesh;
    for (int c = 0; c < 4; ++c)
        item.objectColor[c] = options.objectColor[size_t(c)];

    for (uint32_t i = 0; i < options.animation.frames; ++i) {
        const FrameView view = frameView(options, i);
        FrameParams params;
        params.camera = view.camera;
        params.shading = options.shading;
        params.lights = view.lights;
        params.frameIndex = i;

        Result<void> drawn;
        const auto start = std::chrono::steady_clock::now();
        auto pixels = offscreen->render([&](VkCommandBuffer cmd) {
            drawn = scene.renderer.draw(cmd, target, params, std::span(&item, 1));
        });
        frames.frameSeconds.push_back(
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
        if (!drawn)
            return runtimeError("frame " + std::to_string(i) + ": " + drawn.error().message);
        if (!pixels)
            return runtimeError("frame " + std::to_string(i) + ": " + pixels.error().message);
        frames.images.push_back(dropAlpha(*pixels, options.width, options.height));
    }
    return std::nullopt;
}

} // namespace hatch::render_cli
