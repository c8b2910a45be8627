// The mesh and the per-frame camera and lights.
#include "scene.hpp"

#include "hatch/offscreen.hpp"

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

MeshData makeMesh(MeshKind kind) {
    switch (kind) {
    case MeshKind::Sphere:
        return makeSphere();
    case MeshKind::Torus:
        return makeTorus();
    case MeshKind::Plane:
        return makePlane(32); // subdivided, so per-vertex tone has vertices to work with
    case MeshKind::Knot:
        break;
    }
    return makeTrefoilKnot();
}

FrameView frameView(const RenderOptions& options, uint32_t frame) {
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
    view.camera = cameraAt(eye, float(options.width) / float(options.height));
    view.lights = options.lights;
    const float lightAngle = radians(animation.lightOrbitDegrees * turn);
    for (Light& light : view.lights) {
        rotateAboutY(light.position, lightAngle);
        rotateAboutY(light.direction, lightAngle);
    }
    return view;
}

} // namespace hatch::render_cli
