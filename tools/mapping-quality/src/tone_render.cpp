// The measuring TAM and ToneRenderer.
#include "hatch/mapping_quality/tone_render.hpp"

#include <cmath>

namespace hatch::mapping_quality {

bake::TamSpec measureTamSpec() {
    bake::TamSpec spec;
    spec.toneCount = 8;
    spec.finestSize = 256;
    spec.levelCount = 5;
    spec.style = bake::HatchStyle::Parallel;
    spec.baseAngle = 0;
    spec.candidates = 200;
    spec.candidatesDark = 200;
    return spec;
}

MeasureTone measureTone(const bake::TamSpec& spec) {
    const std::vector<double> targets = bake::toneTargets(spec);
    MeasureTone best;
    double bestDistance = 2;
    for (uint32_t k = 0; k < targets.size(); ++k)
        if (const double d = std::abs(targets[k] - kMeasureDarkness); d < bestDistance) {
            bestDistance = d;
            best.tone = k;
            best.targetDarkness = targets[k];
        }
    // u = (1 - lookup) (T + 1) - 1 = k + 1 is tone k alone.
    best.lookup = float(1.0 - double(best.tone + 2) / double(spec.toneCount + 1));
    return best;
}

ToneRenderer::ToneRenderer(const HeadlessContext& context, Renderer renderer, TamId tam,
                           MeasureTone tone)
    : context_(&context), renderer_(std::move(renderer)), tam_(tam), tone_(tone) {}

Result<ToneRenderer> ToneRenderer::create(const HeadlessContext& context, const bake::Tam& tam) {
    auto renderer = Renderer::create(context.handles());
    if (!renderer)
        return renderer.error();
    auto id = renderer->createTam(bake::toTamTexture(tam));
    if (!id)
        return id.error();
    return ToneRenderer(context, std::move(*renderer), *id, measureTone(tam.spec));
}

Result<void> ToneRenderer::setScene(std::span<const SceneMesh> meshes) {
    for (MeshId id : meshes_)
        if (auto destroyed = renderer_.destroyMesh(id); !destroyed)
            return destroyed.error();
    meshes_.clear();
    models_.clear();
    hasUvs_.clear();
    for (const SceneMesh& mesh : meshes) {
        auto id = renderer_.uploadMesh(mesh.mesh);
        if (!id)
            return id.error();
        meshes_.push_back(*id);
        models_.push_back(mesh.model);
        hasUvs_.push_back(mesh.mesh.hasUvs);
    }
    return {};
}

Result<std::vector<uint8_t>> ToneRenderer::render(const ToneRequest& request) {
    const auto key = std::make_pair(request.width, request.height);
    auto target = targets_.find(key);
    if (target == targets_.end()) {
        auto created = Offscreen::create(context_->handles(), request.width, request.height);
        if (!created)
            return created.error();
        target = targets_.emplace(key, std::move(*created)).first;
    }
    Material material;
    material.tam = tam_;
    material.mapping = request.mapping;
    material.tiling = request.tiling;
    material.tone = ToneEvaluation::PerFragment;
    material.ambientScale = 1.0f;
    material.specularStrength = 0.0f;
    material.surface = SurfaceTexture::Off;
    material.doubleSided = request.doubleSided;
    // Material 1: the parts without UVs under the UV mapping.
    std::array<Material, 2> materials = {material, material};
    materials[1].mapping = TextureMapping::Triplanar;
    materials[1].tiling = request.triplanarTiling;
    FrameParams frame;
    frame.camera = request.camera;
    frame.ambientStrength = tone_.lookup;
    frame.materials = materials;
    frame.frameIndex = frame_++;
    std::vector<DrawItem> items(meshes_.size());
    for (size_t i = 0; i < items.size(); ++i) {
        items[i].mesh = meshes_[i];
        items[i].material = request.mapping == TextureMapping::Uv && !hasUvs_[i] ? 1 : 0;
        std::copy(models_[i].begin(), models_[i].end(), items[i].model);
    }
    Offscreen& offscreen = target->second;
    Result<void> drawn{};
    auto pixels = offscreen.render([&](VkCommandBuffer cmd) {
        drawn = renderer_.draw(cmd, offscreen.target(), frame, items);
    });
    if (!drawn)
        return drawn.error();
    return pixels;
}

} // namespace hatch::mapping_quality
