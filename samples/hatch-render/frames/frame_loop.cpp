// drawFrames: the renderer on an offscreen target, one draw() call and one submission per
// frame (each object carries its own tiling in its DrawItem, and each skinned mesh the joint
// palette of the frame's time in its clip).
#include "object_materials.hpp"
#include "part_materials.hpp"
#include "render_session.hpp"
#include "scene.hpp"
#include "scene_objects.hpp"

#include "hatch/bake/tam.hpp"
#include "hatch/offscreen.hpp"
#include "hatch/renderer.hpp"

#include <algorithm>
#include <chrono>
#include <limits>

namespace hatch::render_cli {

namespace {

/// The uploaded scene.
struct Scene {
    Renderer renderer;
    std::vector<DrawItem> items;            ///< one per SceneContent::draws
    std::vector<std::vector<float>> joints; ///< the current frame's palettes, per draw
    std::vector<Material> materials;        ///< one per object (DrawItem::material)
};

std::variant<Scene, RenderFailure> makeScene(const DeviceHandles& device,
                                             const RenderOptions& options, const TamInput& tam,
                                             const SceneContent& content) {
    RendererDesc desc = rendererDescFor(content);
    desc.samples = VkSampleCountFlagBits(options.samples);
    auto renderer = Renderer::create(device, desc);
    if (!renderer)
        return runtimeError(renderer.error().message);
    auto sceneTam = renderer->createTam(bake::toTamTexture(*tam.loaded));
    if (!sceneTam)
        return runtimeError(sceneTam.error().message);
    std::vector<TamId> namedTams;
    for (size_t i = 0; i < tam.named.size(); ++i) {
        auto id = renderer->createTam(bake::toTamTexture(*tam.named[i].loaded));
        if (!id)
            return runtimeError(options.tams[i].origin + ": " + id.error().message);
        namedTams.push_back(*id);
    }
    auto materials = objectMaterials(options, *sceneTam, namedTams);
    if (auto* failure = std::get_if<RenderFailure>(&materials))
        return *failure;
    auto items = uploadScene(*renderer, content);
    if (auto* failure = std::get_if<RenderFailure>(&items))
        return *failure;
    auto& list = std::get<std::vector<Material>>(materials);
    auto& drawItems = std::get<std::vector<DrawItem>>(items);
    applyPartMaterials(list, drawItems, content);
    return Scene{std::move(*renderer), std::move(drawItems),
                 std::vector<std::vector<float>>(content.draws.size()), std::move(list)};
}

/// Points each skinned item at its palette `seconds` after frame 0.
void poseScene(Scene& scene, const SceneContent& content, double seconds) {
    for (size_t i = 0; i < content.draws.size(); ++i) {
        if (!content.draws[i].pose)
            continue;
        scene.joints[i] = posedJoints(*content.draws[i].pose, seconds);
        scene.items[i].joints = scene.joints[i];
    }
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

RendererDesc rendererDescFor(const SceneContent& content) {
    RendererDesc desc;
    desc.maxJointsPerFrame = static_cast<uint32_t>(
        std::max<size_t>(desc.maxJointsPerFrame,
                         std::min<size_t>(content.joints, std::numeric_limits<uint32_t>::max())));
    return desc;
}

std::variant<std::vector<DrawItem>, RenderFailure> uploadScene(Renderer& renderer,
                                                               const SceneContent& content) {
    std::vector<TextureId> textures;
    for (const assets::Texture& texture : content.textures) {
        auto id = renderer.uploadTexture({texture.width, texture.height, texture.rgba, true});
        if (!id)
            return runtimeError(texture.source + ": " + id.error().message);
        textures.push_back(*id);
    }
    std::vector<DrawItem> items;
    for (const SceneDraw& draw : content.draws) {
        auto mesh = renderer.uploadMesh(draw.mesh);
        if (!mesh)
            return runtimeError(mesh.error().message);
        DrawItem item;
        item.mesh = *mesh;
        std::copy(draw.model.begin(), draw.model.end(), item.model);
        std::copy(draw.color.begin(), draw.color.end(), item.objectColor);
        if (draw.texture)
            item.texture = textures[*draw.texture];
        item.tiling = draw.tiling;
        item.joints = draw.joints;
        item.material = draw.object;
        items.push_back(item);
    }
    return items;
}

std::optional<RenderFailure> drawFrames(const DeviceHandles& device, const RenderOptions& options,
                                        const TamInput& tam, const SceneContent& content,
                                        RenderedFrames& frames) {
    auto made = makeScene(device, options, tam, content);
    if (auto* failure = std::get_if<RenderFailure>(&made))
        return *failure;
    Scene& scene = std::get<Scene>(made);
    auto offscreen = Offscreen::create(
        device, {options.width, options.height, VkSampleCountFlagBits(options.samples)});
    if (!offscreen)
        return runtimeError(offscreen.error().message);
    // Compile the pipelines before the timed frames (light orbits keep the lights' types).
    const std::span<const Material> materials = scene.materials;
    const SceneBounds bounds{content.center, content.radius};
    if (auto prepared = scene.renderer.prepare(materials, frameView(options, 0, bounds).lights);
        !prepared)
        return runtimeError(prepared.error().message);

    RenderTarget target = offscreen->target();
    if (options.reverseZ) {
        target.depthCompare = VK_COMPARE_OP_GREATER;
        target.clearDepthValue = 0.0f;
    }
    for (uint32_t i = 0; i < options.animation.frames; ++i) {
        const FrameView view = frameView(options, i, bounds);
        poseScene(scene, content, double(i) / options.animation.framesPerSecond);
        Result<void> drawn;
        const auto start = std::chrono::steady_clock::now();
        auto pixels = offscreen->render([&](VkCommandBuffer cmd) {
            FrameParams params;
            params.camera = view.camera;
            params.materials = materials;
            params.lights = view.lights;
            std::copy(std::begin(options.shading.ambientColor),
                      std::end(options.shading.ambientColor), params.ambientColor);
            params.ambientStrength = options.shading.ambientStrength;
            params.frameIndex = i;
            RenderTarget frameTarget = target;
            for (int c = 0; c < 3; ++c)
                frameTarget.clearColor[c] = options.shading.material.hatchBackground[c];
            drawn = scene.renderer.draw(cmd, frameTarget, params, scene.items);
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
