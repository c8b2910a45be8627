// loadMeasureScene and orbitCamera.
#include "hatch/mapping_quality/measure_scene.hpp"

#include "hatch/assets/model.hpp"
#include "hatch/offscreen.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace hatch::mapping_quality {

namespace {

constexpr std::string_view kBuiltin = "builtin:";

std::array<float, 16> normalization(const assets::Bounds& bounds) {
    const float side = bounds.largestSide();
    const float s = side > 0 ? 2.0f / side : 1.0f;
    const std::array<float, 3> c = bounds.center();
    return {s, 0, 0, 0, 0, s, 0, 0, 0, 0, s, 0, -c[0] * s, -c[1] * s, -c[2] * s, 1};
}

/// p' = M p (w = 1) or M n (w = 0) with the column-major 4×4 at `m`.
void apply(const float* m, float (&v)[3], float w) {
    float r[3];
    for (int row = 0; row < 3; ++row)
        r[row] = m[row] * v[0] + m[4 + row] * v[1] + m[8 + row] * v[2] + m[12 + row] * w;
    std::copy(r, r + 3, v);
}

/// Poses a skinned mesh with `palette` (linear blend skinning) and drops the skin.
void poseRigid(MeshData& mesh, const std::vector<float>& palette) {
    for (size_t i = 0; i < mesh.vertices.size(); ++i) {
        Vertex& v = mesh.vertices[i];
        float blended[16] = {};
        for (int k = 0; k < 4; ++k) {
            const float w = mesh.skin[i].weights[k];
            const size_t joint = mesh.skin[i].joints[k];
            if (w == 0 || (joint + 1) * 16 > palette.size())
                continue;
            for (int e = 0; e < 16; ++e)
                blended[e] += w * palette[joint * 16 + e];
        }
        apply(blended, v.position, 1);
        apply(blended, v.normal, 0);
        const float length = std::sqrt(v.normal[0] * v.normal[0] + v.normal[1] * v.normal[1] +
                                       v.normal[2] * v.normal[2]);
        for (float& c : v.normal)
            c = length > 0 ? c / length : 0;
        if (length == 0)
            v.normal[1] = 1;
    }
    mesh.skin.clear();
    mesh.jointCount = 0;
    computeTangents(mesh);
}

Result<MeasureScene> builtin(const std::string& name) {
    MeasureScene scene;
    scene.name = std::string(kBuiltin) + name;
    MeshData mesh;
    if (name == "sphere")
        mesh = makeSphere();
    else if (name == "torus")
        mesh = makeTorus();
    else if (name == "knot")
        mesh = makeTrefoilKnot();
    else if (name == "sample-knot")
        mesh = makeTrefoilKnot(1024, 32); // scenes/sample.json's 65,536-triangle knot
    else if (name == "plane")
        mesh = makePlane(32);
    else
        return Error{ErrorCode::InvalidArgument, "unknown built-in mesh '" + name +
                                                     "' (sphere, torus, knot, sample-knot, plane)"};
    scene.triangles = triangleCount(mesh);
    scene.hasUvs = mesh.hasUvs;
    scene.uvTriangles = mesh.hasUvs ? scene.triangles : 0;
    scene.meshes.push_back(SceneMesh{std::move(mesh)});
    return scene;
}

} // namespace

Result<MeasureScene> loadMeasureScene(const std::string& source) {
    if (source.starts_with(kBuiltin))
        return builtin(source.substr(kBuiltin.size()));
    auto model = assets::loadModel(source);
    if (!model)
        return model.error();
    MeasureScene scene;
    scene.name = std::filesystem::path(source).filename().string();
    scene.hasUvs = true;
    const std::array<float, 16> placed = normalization(model->bounds);
    const std::vector<std::vector<float>> palettes = assets::posePalettes(*model, std::nullopt, 0);
    for (size_t p = 0; p < model->parts.size(); ++p) {
        assets::Part& part = model->parts[p];
        if (!part.mesh.skin.empty())
            poseRigid(part.mesh, palettes[p]);
        scene.triangles += triangleCount(part.mesh);
        scene.hasUvs = scene.hasUvs && part.mesh.hasUvs;
        if (part.mesh.hasUvs)
            scene.uvTriangles += triangleCount(part.mesh);
        scene.meshes.push_back({std::move(part.mesh), placed});
    }
    return scene;
}

Camera orbitCamera(const OrbitView& view, uint32_t width, uint32_t height) {
    const float toRadians = std::numbers::pi_v<float> / 180.0f;
    const float azimuth = view.azimuthDegrees * toRadians;
    const float elevation = view.elevationDegrees * toRadians;
    const std::array<float, 3> eye = {view.distance * std::cos(elevation) * std::sin(azimuth),
                                      view.distance * std::sin(elevation),
                                      view.distance * std::cos(elevation) * std::cos(azimuth)};
    const float radius = std::sqrt(3.0f);
    const float farZ = (view.distance + radius) * 1.05f;
    const float nearZ = std::max(0.95f * (view.distance - radius), farZ * 1e-3f);
    Camera camera;
    const Mat4 viewMatrix = lookAt(eye, {0, 0, 0}, {0, 1, 0});
    const Mat4 projection = perspective(0.8f, float(width) / float(height), nearZ, farZ);
    std::copy(viewMatrix.begin(), viewMatrix.end(), camera.view);
    std::copy(projection.begin(), projection.end(), camera.projection);
    std::copy(eye.begin(), eye.end(), camera.position);
    return camera;
}

} // namespace hatch::mapping_quality
