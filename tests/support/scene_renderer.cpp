#include "scene_renderer.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

namespace hatch::test {

SceneRenderer::SceneRenderer(HeadlessContext& context, const bake::Tam& tam) : context_(&context) {
    auto renderer = Renderer::create(context.handles());
    if (!renderer) {
        ADD_FAILURE() << "Renderer::create: " << renderer.error().message;
        return;
    }
    auto uploaded = renderer->setTam({tam.finestSize, tam.toneCount, tam.mipCount, tam.texels});
    if (!uploaded) {
        ADD_FAILURE() << "setTam: " << uploaded.error().message;
        return;
    }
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

RgbaImage SceneRenderer::render(const FrameParams& frame, std::span<const DrawItem> items,
                                uint32_t width, uint32_t height) {
    if (!renderer_)
        return {};
    auto slot = targets_.find({width, height});
    if (slot == targets_.end()) {
        auto created = Offscreen::create(context_->handles(), width, height);
        if (!created) {
            ADD_FAILURE() << "Offscreen::create: " << created.error().message;
            return {};
        }
        slot = targets_.emplace(std::pair{width, height}, std::move(*created)).first;
    }
    Offscreen& target = slot->second;
    auto pixels = target.render([&](VkCommandBuffer cmd) {
        auto drawn = renderer_->draw(cmd, target.target(), frame, items);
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
