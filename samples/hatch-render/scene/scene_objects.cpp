// buildScene: each object's meshes, its model matrix (translate * rotate * scale, and for a
// model the centring and scaling of its bounding box), colours, textures and tiling.
#include "scene_objects.hpp"

#include "field_mappings.hpp"
#include "model_clip.hpp"
#include "object_materials.hpp"
#include "scene.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>

namespace hatch::render_cli {

namespace {

constexpr size_t kMaxSceneTriangles = 16u << 20;

using Mat4 = std::array<float, 16>; // column-major: element (row r, column c) at c * 4 + r

Mat4 identity() {
    return {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
}

Mat4 multiply(const Mat4& a, const Mat4& b) {
    Mat4 m{};
    for (size_t c = 0; c < 4; ++c)
        for (size_t r = 0; r < 4; ++r)
            for (size_t k = 0; k < 4; ++k)
                m[c * 4 + r] += a[k * 4 + r] * b[c * 4 + k];
    return m;
}

Mat4 translation(const std::array<float, 3>& t) {
    Mat4 m = identity();
    m[12] = t[0];
    m[13] = t[1];
    m[14] = t[2];
    return m;
}

Mat4 scaling(const std::array<float, 3>& s) {
    Mat4 m = identity();
    m[0] = s[0];
    m[5] = s[1];
    m[10] = s[2];
    return m;
}

/// A right-handed rotation by `degrees` about axis 0 (X), 1 (Y) or 2 (Z).
Mat4 rotation(size_t axis, float degrees) {
    const float angle = degrees * std::numbers::pi_v<float> / 180.0f;
    const float c = std::cos(angle), s = std::sin(angle);
    const size_t i = (axis + 1) % 3, j = (axis + 2) % 3; // the plane that turns: i towards j
    Mat4 m = identity();
    m[i * 4 + i] = c;
    m[i * 4 + j] = s;
    m[j * 4 + i] = -s;
    m[j * 4 + j] = c;
    return m;
}

} // namespace

std::array<float, 16> objectMatrix(const Transform& t) {
    const Mat4 rotate =
        multiply(rotation(2, t.rotateDegrees[2]),
                 multiply(rotation(1, t.rotateDegrees[1]), rotation(0, t.rotateDegrees[0])));
    const Mat4 turned = t.spinDegrees != 0 ? multiply(rotation(1, t.spinDegrees), rotate) : rotate;
    return multiply(translation(t.translate), multiply(turned, scaling(t.scale)));
}

namespace {

/// Centres the model's box at the origin and makes its largest side 2 (like the meshes,
/// which fit in -1..1).
Mat4 normalization(const assets::Bounds& bounds) {
    const float side = bounds.largestSide();
    const float scale = side > 0 ? 2.0f / side : 1.0f;
    const std::array<float, 3> centre = bounds.center();
    return multiply(scaling({scale, scale, scale}),
                    translation({-centre[0], -centre[1], -centre[2]}));
}

std::array<float, 4> times(const std::array<float, 4>& a, const std::array<float, 4>& b) {
    return {a[0] * b[0], a[1] * b[1], a[2] * b[2], a[3] * b[3]};
}

class SceneBuilder {
public:
    explicit SceneBuilder(const RenderOptions& options) : options_(options) {}

    std::optional<RenderFailure> add(const SceneObject& object) {
        Transform transform = object.transform;
        if (options_.importing.rotate)
            transform.rotateDegrees = *options_.importing.rotate;
        const Mat4 model = objectMatrix(transform);
        const std::array<float, 4> color =
            options_.objectColor ? *options_.objectColor : object.color;
        const float tiling = options_.tilingGiven
                                 ? options_.shading.material.tiling
                                 : object.tiling.value_or(defaultTiling(object.mesh));

        std::optional<size_t> fileTexture;
        if (object.texture == ObjectTexture::File) {
            auto texture = assets::loadTexture(object.texturePath, limitsLeft());
            if (!texture)
                return badInput(object.origin + ": " + texture.error().message);
            spendTextureBytes(texture->rgba.size());
            fileTexture = content_.textures.size();
            content_.textures.push_back(std::move(*texture));
        }

        if (object.mesh != MeshKind::Model) {
            SceneDraw draw{makeMesh(object.mesh, object.segments, object.tubeSegments), fileTexture,
                           model, color, tiling};
            return push(std::move(draw), object);
        }
        assets::ImportOptions importing;
        importing.up = options_.importing.up ? options_.importing.up : object.up;
        importing.strictTextures = options_.importing.strictTextures || object.strictTextures;
        auto loaded = assets::loadModel(object.modelPath, limitsLeft(), importing);
        if (!loaded)
            return badInput(object.origin + ": " + loaded.error().message);
        for (const std::string& warning : loaded->warnings)
            content_.warnings.push_back(object.origin + ": " + warning);
        for (const assets::Texture& texture : loaded->textures)
            spendTextureBytes(texture.rgba.size());
        auto clip = clipOf(object, loaded->skeleton);
        if (auto* failure = std::get_if<RenderFailure>(&clip))
            return *failure;
        const std::optional<size_t> playing = std::get<std::optional<size_t>>(clip);
        const assets::Bounds framed = assets::clipBounds(*loaded, playing);
        const Mat4 placed = object.normalize ? multiply(model, normalization(framed)) : model;
        addBox(framed, placed);
        content_.models.push_back({uint32_t(&object - options_.objects.data()), loaded->up,
                                   loaded->upSource, playing, content_.draws.size(),
                                   loaded->parts.size()});
        const size_t firstTexture = content_.textures.size();
        for (assets::Texture& texture : loaded->textures)
            content_.textures.push_back(std::move(texture));
        // Every part of the model, rigid or skinned, is placed by the same matrix: skinned
        // parts' palettes lead into the model space of its rigid parts.
        auto skeleton = std::make_shared<const assets::Skeleton>(std::move(loaded->skeleton));
        for (assets::Part& part : loaded->parts) {
            std::optional<size_t> texture = fileTexture;
            if (object.texture == ObjectTexture::Auto && part.texture)
                texture = firstTexture + *part.texture;
            SceneDraw draw{std::move(part.mesh), texture, placed, times(color, part.baseColor),
                           tiling};
            draw.part = part.name;
            draw.doubleSided = part.doubleSided;
            draw.alpha = part.alphaMode;
            draw.alphaCutoff = part.alphaCutoff;
            draw.vertexColors = part.vertexColors;
            if (!part.joints.empty()) {
                const double start = options_.modelClipTime.value_or(object.animationTime);
                draw.pose = DrawPose{skeleton, std::move(part.joints),
                                     std::get<std::optional<size_t>>(clip), start};
                draw.joints = posedJoints(*draw.pose, 0.0);
            }
            if (auto failure = push(std::move(draw), object))
                return failure;
        }
        content_.models.back().draws = content_.draws.size() - content_.models.back().firstDraw;
        return std::nullopt;
    }

    std::variant<SceneContent, RenderFailure> finish() {
        boundScene();
        return std::move(content_);
    }

private:
    /// A model's box (over its clip), placed: its corners count in the scene's bounds.
    void addBox(const assets::Bounds& box, const Mat4& placed) {
        for (int corner = 0; corner < 8; ++corner) {
            const std::array<float, 3> p = {(corner & 1) ? box.max[0] : box.min[0],
                                            (corner & 2) ? box.max[1] : box.min[1],
                                            (corner & 4) ? box.max[2] : box.min[2]};
            for (int r = 0; r < 3; ++r) {
                const float q =
                    placed[r] * p[0] + placed[4 + r] * p[1] + placed[8 + r] * p[2] + placed[12 + r];
                low_[r] = std::min(low_[r], q);
                high_[r] = std::max(high_[r], q);
            }
        }
    }

    /// The bounding box of every rigid vertex, placed, and of every model's box over its clip
    /// (skinned vertices are in their bind pose: the model's box stands for them), and the
    /// sphere around it.
    void boundScene() {
        std::array<float, 3> low = low_, high = high_;
        for (const SceneDraw& draw : content_.draws) {
            if (draw.pose)
                continue;
            for (const Vertex& v : draw.mesh.vertices)
                for (int r = 0; r < 3; ++r) {
                    const float p = draw.model[r] * v.position[0] +
                                    draw.model[4 + r] * v.position[1] +
                                    draw.model[8 + r] * v.position[2] + draw.model[12 + r];
                    low[r] = std::min(low[r], p);
                    high[r] = std::max(high[r], p);
                }
        }
        if (low[0] > high[0])
            return;
        float radiusSquared = 0;
        for (int r = 0; r < 3; ++r) {
            content_.center[r] = 0.5f * (low[r] + high[r]);
            radiusSquared += 0.25f * (high[r] - low[r]) * (high[r] - low[r]);
        }
        content_.radius = std::max(std::sqrt(radiusSquared), 1e-3f);
    }

    /// One texture budget for the whole scene: what the objects so far have not used.
    assets::LoadLimits limitsLeft() const {
        assets::LoadLimits limits;
        limits.maxTextureBytes = textureBytesLeft_;
        limits.baseDir = options_.baseDir;
        return limits;
    }
    void spendTextureBytes(uint64_t bytes) {
        textureBytesLeft_ -= std::min(textureBytesLeft_, bytes);
    }

    /// The clip the model object plays: --animation, else its own; none: the rest pose.
    std::variant<std::optional<size_t>, RenderFailure> clipOf(const SceneObject& object,
                                                              const assets::Skeleton& skeleton) {
        const std::optional<ClipChoice>& choice =
            options_.modelClip ? options_.modelClip : object.animation;
        if (!choice)
            return std::optional<size_t>();
        auto index = resolveClip(*choice, skeleton, object);
        if (auto* failure = std::get_if<RenderFailure>(&index))
            return *failure;
        return std::optional<size_t>(std::get<size_t>(index));
    }

    std::optional<RenderFailure> push(SceneDraw draw, const SceneObject& object) {
        content_.joints += draw.mesh.jointCount;
        content_.triangles += triangleCount(draw.mesh);
        if (content_.triangles > kMaxSceneTriangles)
            return badInput(object.origin + ": the scene has more than " +
                            std::to_string(kMaxSceneTriangles) + " triangles");
        draw.object = uint32_t(&object - options_.objects.data());
        content_.draws.push_back(std::move(draw));
        return std::nullopt;
    }

    const RenderOptions& options_;
    SceneContent content_;
    std::array<float, 3> low_{1e30f, 1e30f, 1e30f}, high_{-1e30f, -1e30f, -1e30f};
    uint64_t textureBytesLeft_ = assets::LoadLimits{}.maxTextureBytes;
};

/// A hatching material that maps by UVs needs a mesh with UVs (the renderer would refuse it
/// at the first frame).
std::optional<RenderFailure> checkMappings(const RenderOptions& options,
                                           const SceneContent& content) {
    auto materials = objectMaterials(options, 0, std::vector<TamId>(options.tams.size(), 0));
    if (auto* failure = std::get_if<RenderFailure>(&materials))
        return *failure;
    const auto& list = std::get<std::vector<Material>>(materials);
    for (const SceneDraw& draw : content.draws) {
        const Material& material = list[std::min<size_t>(draw.object, list.size() - 1)];
        if (material.hatching && material.mapping == TextureMapping::Uv && !draw.mesh.hasUvs) {
            const SceneObject& object = options.objects[draw.object];
            return badInput(object.origin + ": " + object.modelPath + ": mesh " +
                            quoted(draw.part) +
                            " has no UVs, so the TAM cannot be mapped by UVs (--mapping uv); "
                            "use --mapping auto or triplanar");
        }
    }
    return std::nullopt;
}

} // namespace

std::variant<SceneContent, RenderFailure> buildScene(const RenderOptions& options) {
    SceneBuilder builder(options);
    for (const SceneObject& object : options.objects)
        if (auto failure = builder.add(object))
            return *failure;
    auto content = builder.finish();
    if (auto* built = std::get_if<SceneContent>(&content)) {
        if (auto failure = checkMappings(options, *built))
            return *failure;
        if (auto failure = applyFieldMappings(options, *built))
            return *failure;
    }
    return content;
}

} // namespace hatch::render_cli
