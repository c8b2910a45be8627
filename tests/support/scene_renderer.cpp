#include "scene_renderer.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

namespace hatch::test {

SceneRenderer::SceneRenderer(HeadlessContext& context, const bake::Tam& tam,
                             const RendererDesc& desc)
    : context_(&context), desc_(desc) {
    auto renderer = Renderer::create(context.handles(), desc);
    if (!renderer) {
        ADD_FAILURE() << "Renderer::create: " << renderer.error().message;
        return;
    }
    auto created = renderer->createTam({tam.finestSize, tam.toneCount, tam.mipCount, tam.texels});
    if (!created) {
        ADD_FAILURE() << "createTam: " << created.error().message;
        return;
    }
    tam_ = *created;
    renderer_.emplace(std::move(*renderer));
}

MeshId SceneRenderer::upload(const MeshData& mesh) {
    if (!renderer_)
        return 0;
    auto id = renderer_->uploadMesh(mesh);
    if (!id) {
        ADD_FAILURE() << "uploadMesh: " << id.error().message;
        return 0;
    }
    return *id;
}

RgbaImage SceneRenderer::render(const FrameParams& frame, const Material& material,
                                const DrawItem& item, uint32_t width, uint32_t height) {
    Material hatched = material;
    hatched.tam = tam_;
    FrameParams withMaterial = frame;
    withMaterial.materials = std::span(&hatched, 1);
    DrawItem first = item;
    first.material = 0;
    return render(withMaterial, std::span(&first, 1), width, height);
}

RgbaImage SceneRenderer::render(const FrameParams& frame, std::span<const DrawItem> items,
                                uint32_t width, uint32_t height,
                                const std::function<void(RenderTarget&)>& adjust) {
    if (!renderer_)
        return {};
    auto slot = targets_.find({width, height});
    if (slot == targets_.end()) {
        auto created =
            Offscreen::create(context_->handles(), OffscreenDesc{width, height, desc_.samples});
        if (!created) {
            ADD_FAILURE() << "Offscreen::create: " << created.error().message;
            return {};
        }
        slot = targets_.emplace(std::pair{width, height}, std::move(*created)).first;
    }
    Offscreen& target = slot->second;
    FrameParams next = frame;
    next.frameIndex = frameIndex_++;
    auto pixels = target.render([&](VkCommandBuffer cmd) {
        RenderTarget t = target.target();
        if (adjust)
            adjust(t);
        auto drawn = renderer_->draw(cmd, t, next, items);
        if (!drawn)
            ADD_FAILURE() << "draw: " << drawn.error().message;
    });
    if (!pixels) {
        ADD_FAILURE() << "Offscreen::render: " << pixels.error().message;
        return {};
    }
    return RgbaImage{width, height, std::move(*pixels)};
}

Camera cameraLookingAt(const std::array<float, 3>& eye, const std::array<float, 3>& center,
                       const std::array<float, 3>& up) {
    Camera camera;
    const Mat4 view = lookAt(eye, center, up);
    const Mat4 projection = perspective(0.8f, 1.0f, 0.1f, 50.0f);
    std::memcpy(camera.view, view.data(), sizeof camera.view);
    std::memcpy(camera.projection, projection.data(), sizeof camera.projection);
    std::memcpy(camera.position, eye.data(), sizeof camera.position);
    return camera;
}

Light directionalLight(std::array<float, 3> direction, float intensity,
                       std::array<float, 3> colour) {
    Light light;
    light.type = LightType::Directional;
    const float length = std::sqrt(direction[0] * direction[0] + direction[1] * direction[1] +
                                   direction[2] * direction[2]);
    for (int i = 0; i < 3; ++i) {
        light.direction[i] = direction[i] / length;
        light.color[i] = colour[i];
    }
    light.intensity = intensity;
    return light;
}

} // namespace hatch::test
