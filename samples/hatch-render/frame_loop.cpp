// drawFrames: the renderer on an offscreen target, one submission per frame and one draw()
// call per distinct tiling, each after a barrier on the attachments the previous one wrote.
#include "render_session.hpp"
#include "scene.hpp"
#include "scene_objects.hpp"

#include "hatch/offscreen.hpp"
#include "hatch/renderer.hpp"
#include "hatch/vk/dispatch.hpp"

#include <algorithm>
#include <chrono>

namespace hatch::render_cli {

namespace {

/// The uploaded scene: one list of draw items per distinct tiling, each list one draw() call
/// with its own uniform slot (Shading::tiling is per call).
struct Scene {
    Renderer renderer;
    std::vector<float> tilings;
    std::vector<std::vector<DrawItem>> groups; ///< parallel to `tilings`
};

std::variant<Scene, RenderFailure> makeScene(const DeviceHandles& device, const bake::Tam& tam,
                                             const SceneContent& content) {
    std::vector<float> tilings;
    for (const SceneDraw& draw : content.draws)
        if (std::find(tilings.begin(), tilings.end(), draw.tiling) == tilings.end())
            tilings.push_back(draw.tiling);
    RendererDesc desc;
    desc.framesInFlight = uint32_t(std::max<size_t>(1, tilings.size()));
    auto renderer = Renderer::create(device, desc);
    if (!renderer)
        return runtimeError(renderer.error().message);
    if (auto set = renderer->setTam({tam.finestSize, tam.toneCount, tam.mipCount, tam.texels});
        !set)
        return runtimeError(set.error().message);

    std::vector<TextureId> textures;
    for (const assets::Texture& texture : content.textures) {
        auto id = renderer->uploadTexture({texture.width, texture.height, texture.rgba, true});
        if (!id)
            return runtimeError(texture.source + ": " + id.error().message);
        textures.push_back(*id);
    }
    Scene scene{std::move(*renderer), tilings, std::vector<std::vector<DrawItem>>(tilings.size())};
    for (const SceneDraw& draw : content.draws) {
        auto mesh = scene.renderer.uploadMesh(draw.mesh);
        if (!mesh)
            return runtimeError(mesh.error().message);
        DrawItem item;
        item.mesh = *mesh;
        std::copy(draw.model.begin(), draw.model.end(), item.model);
        std::copy(draw.color.begin(), draw.color.end(), item.objectColor);
        if (draw.texture)
            item.texture = textures[*draw.texture];
        const size_t group =
            size_t(std::find(tilings.begin(), tilings.end(), draw.tiling) - tilings.begin());
        scene.groups[group].push_back(item);
    }
    return scene;
}

/// Between two draw() calls into the same attachments: the first call's colour and depth
/// writes before the second call's loads, tests and writes (the contract of draw()).
void attachmentBarrier(const vk::Dispatch& fn, VkCommandBuffer cmd) {
    constexpr VkPipelineStageFlags2 stages = VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT |
                                             VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT |
                                             VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT;
    VkMemoryBarrier2 barrier{VK_STRUCTURE_TYPE_MEMORY_BARRIER_2};
    barrier.srcStageMask = stages;
    barrier.srcAccessMask =
        VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT | VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT;
    barrier.dstStageMask = stages;
    barrier.dstAccessMask = VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT |
                            VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT |
                            VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT |
                            VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT;
    VkDependencyInfo dependency{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
    dependency.memoryBarrierCount = 1;
    dependency.pMemoryBarriers = &barrier;
    fn.vkCmdPipelineBarrier2(cmd, &dependency);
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
                                        const bake::Tam& tam, const SceneContent& content,
                                        RenderedFrames& frames) {
    auto made = makeScene(device, tam, content);
    if (auto* failure = std::get_if<RenderFailure>(&made))
        return *failure;
    Scene& scene = std::get<Scene>(made);
    auto offscreen = Offscreen::create(device, options.width, options.height);
    if (!offscreen)
        return runtimeError(offscreen.error().message);
    auto fn = vk::loadDispatch(device);
    if (!fn)
        return runtimeError(fn.error().message);
    // Compile the pipelines before the timed frames.
    if (auto prepared = scene.renderer.prepare(options.shading); !prepared)
        return runtimeError(prepared.error().message);

    const RenderTarget target = offscreen->target();
    for (uint32_t i = 0; i < options.animation.frames; ++i) {
        const FrameView view = frameView(options, i);
        Result<void> drawn;
        const auto start = std::chrono::steady_clock::now();
        auto pixels = offscreen->render([&](VkCommandBuffer cmd) {
            for (size_t g = 0; g < scene.groups.size() && drawn; ++g) {
                FrameParams params;
                params.camera = view.camera;
                params.shading = options.shading;
                params.shading.tiling = scene.tilings[g];
                params.lights = view.lights;
                params.frameIndex = uint32_t(g); // one uniform slot per call
                RenderTarget groupTarget = target;
                groupTarget.clear = groupTarget.clearDepth = g == 0; // later calls draw over it
                if (g > 0)
                    attachmentBarrier(*fn, cmd);
                for (int c = 0; c < 3; ++c)
                    groupTarget.clearColor[c] = options.shading.hatchBackground[c];
                drawn = scene.renderer.draw(cmd, groupTarget, params, scene.groups[g]);
            }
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
