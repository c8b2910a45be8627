#include "scene.hpp"

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include <algorithm>
#include <numbers>

namespace host {

namespace {

void store(const glm::mat4& m, float (&out)[16]) {
    const float* values = glm::value_ptr(m);
    std::copy(values, values + 16, out);
}

void store(const glm::vec3& v, float (&out)[3]) {
    out[0] = v.x;
    out[1] = v.y;
    out[2] = v.z;
}

hatch::Camera camera(float aspect) {
    const glm::vec3 eye(0.0f, 1.0f, 3.6f);
    glm::mat4 projection = glm::perspective(glm::radians(40.0f), aspect, 0.1f, 20.0f);
    projection[1][1] *= -1.0f; // Vulkan clip space: y points down
    hatch::Camera result;
    store(glm::lookAt(eye, glm::vec3(0.0f), glm::vec3(0.0f, 1.0f, 0.0f)), result.view);
    store(projection, result.projection);
    store(eye, result.position);
    return result;
}

std::array<hatch::Light, 2> lights() {
    hatch::Light key; // a directional key light from the upper left, slightly in front
    key.type = hatch::LightType::Directional;
    store(glm::normalize(glm::vec3(1.0f, -0.5f, 0.25f)), key.direction);
    key.intensity = 1.0f;
    hatch::Light fill; // a weak point light from the lower right, fading with distance
    fill.type = hatch::LightType::Point;
    store(glm::vec3(2.0f, -0.5f, 2.0f), fill.position);
    fill.intensity = 0.3f;
    fill.attenuationStart = 1.0f;
    fill.range = 6.0f;
    return {key, fill};
}

} // namespace

SceneFrame sceneFrame(uint32_t frame, uint32_t frameCount, float aspect, hatch::MeshId mesh) {
    const float turn = frameCount > 1 ? float(frame) / float(frameCount - 1) : 0.0f;
    const float quarter = std::numbers::pi_v<float> / 2.0f;
    // Tilted towards the camera and rocking a little, spinning about its own axis.
    glm::mat4 model(1.0f);
    model = glm::rotate(model, glm::radians(-15.0f) + 0.3f * turn, glm::vec3(0.0f, 0.0f, 1.0f));
    model = glm::rotate(model, glm::radians(30.0f), glm::vec3(1.0f, 0.0f, 0.0f));
    model = glm::rotate(model, quarter * turn, glm::vec3(0.0f, 1.0f, 0.0f));

    SceneFrame result;
    result.camera = camera(aspect);
    result.lights = lights();
    result.item.mesh = mesh;
    store(model, result.item.model);
    return result;
}

} // namespace host
