// The procedural meshes and the per-frame camera and lights.
#include "scene.hpp"

#include "hatch/offscreen.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace hatch::render_cli {

namespace {

float radians(float degrees) {
    return degrees * std::numbers::pi_v<float> / 180.0f;
}

/// Rotates (x, y, z) about +Y by `angle`, the way the azimuth turns: +Z towards +X.
void rotateAboutY(float (&v)[3], float angle) {
    const float c = std::cos(angle), s = std::sin(angle);
    const float x = v[0] * c + v[2] * s;
    const float z = -v[0] * s + v[2] * c;
    v[0] = x;
    v[2] = z;
}

} // namespace

void panCamera(Camera& camera, const std::array<float, 2>& pan) {
    if (pan[0] == 0 && pan[1] == 0)
        return;
    camera.view[12] += pan[0];
    camera.view[13] += pan[1];
    for (int i = 0; i < 3; ++i) // -R^T (t + p) = position - R^T p; R's rows are view[i], view[4+i]…
        camera.position[i] -= pan[0] * camera.view[i * 4] + pan[1] * camera.view[i * 4 + 1];
}

MeshData makeMesh(MeshKind kind, uint32_t segments, uint32_t tubeSegments) {
    switch (kind) {
    case MeshKind::Sphere:
        return segments ? makeSphere(segments, std::max(2u, segments / 2)) : makeSphere();
    case MeshKind::Torus:
        return makeTorus(segments ? segments : 96, tubeSegments ? tubeSegments : 48);
    case MeshKind::Plane:
        // Subdivided, so per-vertex tone has vertices to work with.
        return makePlane(segments ? segments : 32);
    case MeshKind::Knot:
    case MeshKind::Model:
        break;
    }
    return makeTrefoilKnot(segments ? segments : 256, tubeSegments ? tubeSegments : 24);
}

namespace {

/// The near and far planes around `bounds` seen from `eye`: far just past the sphere, near at
/// its front (a thousandth of the far plane at least, so depth keeps its precision).
std::array<float, 2> depthRange(const std::array<float, 3>& eye, const SceneBounds& bounds) {
    float d2 = 0;
    for (int i = 0; i < 3; ++i)
        d2 += (eye[i] - bounds.center[i]) * (eye[i] - bounds.center[i]);
    const float distance = std::sqrt(d2);
    const float farZ = (distance + bounds.radius) * 1.05f;
    const float nearZ = std::max(0.95f * (distance - bounds.radius), farZ * 1e-3f);
    return {nearZ, farZ};
}

} // namespace

FrameView frameView(const RenderOptions& options, uint32_t frame, const SceneBounds& bounds) {
    const Animation& animation = options.animation;
    const float turn = float(frame) / float(animation.frames);
    const float along = animation.frames > 1 ? float(frame) / float(animation.frames - 1) : 0.0f;

    float distance = options.camera.distance;
    if (animation.zoom)
        distance = (*animation.zoom)[0] + ((*animation.zoom)[1] - (*animation.zoom)[0]) * along;
    const float azimuth = radians(options.camera.azimuthDegrees + animation.orbitDegrees * turn);
    const float elevation = radians(options.camera.elevationDegrees);
    const std::array<float, 3> eye = {distance * std::cos(elevation) * std::sin(azimuth),
                                      distance * std::sin(elevation),
                                      distance * std::cos(elevation) * std::cos(azimuth)};

    FrameView view;
    const Mat4 viewMatrix = lookAt(eye, {0, 0, 0}, {0, 1, 0});
    const auto [nearZ, farZ] = depthRange(eye, bounds);
    Mat4 projection = perspective(radians(options.camera.fovDegrees),
                                  float(options.width) / float(options.height), nearZ, farZ);
    if (options.reverseZ) { // depth 1 at the near plane, 0 at the far plane
        projection[10] = nearZ / (farZ - nearZ);
        projection[14] = nearZ * farZ / (farZ - nearZ);
    }
    std::copy(viewMatrix.begin(), viewMatrix.end(), view.camera.view);
    std::copy(projection.begin(), projection.end(), view.camera.projection);
    std::copy(eye.begin(), eye.end(), view.camera.position);
    panCamera(view.camera, options.camera.pan);
    view.lights = options.lights;
    const float lightAngle = radians(animation.lightOrbitDegrees * turn);
    for (Light& light : view.lights) {
        rotateAboutY(light.position, lightAngle);
        rotateAboutY(light.direction, lightAngle);
    }
    return view;
}

} // namespace hatch::render_cli
