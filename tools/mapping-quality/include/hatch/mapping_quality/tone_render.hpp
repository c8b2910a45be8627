// Rendering a scene at one constant tone through the public library API, for the measures.
//
// The TAM is baked for the purpose (measureTamSpec): parallel hatching, so every tone's
// strokes run in one texture direction and the dominant stroke direction on screen is well
// defined (a cross-hatched tone has two, and the structure tensor of a 90° cross is isotropic).
// The frame has no lights and an ambient light whose lookup value selects exactly one tone
// (Appendix B blend: lookup = 1 - (k + 2) / (T + 1) is tone k alone), the tone whose darkness
// target is nearest kMeasureDarkness: ink and paper both present, strokes rarely merged.
#pragma once

#include "hatch/bake/tam.hpp"
#include "hatch/context.hpp"
#include "hatch/offscreen.hpp"
#include "hatch/renderer.hpp"

#include <array>
#include <cstdint>
#include <map>
#include <optional>
#include <span>
#include <utility>
#include <vector>

namespace hatch::mapping_quality {

inline constexpr double kMeasureDarkness = 0.35;

/// The measuring TAM's spec: parallel strokes at 0°, 8 tones, 256 px finest, 5 levels.
bake::TamSpec measureTamSpec();

/// The tone of `spec` whose darkness target is nearest kMeasureDarkness, and the ambient
/// strength (lookup value) that selects it alone.
struct MeasureTone {
    uint32_t tone = 0;
    double targetDarkness = 0;
    float lookup = 0;
};
MeasureTone measureTone(const bake::TamSpec& spec);

/// One mesh of the scene and its placement.
struct SceneMesh {
    MeshData mesh; ///< rigid (skinned files are posed on the CPU beforehand)
    std::array<float, 16> model{1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
};

/// How one image is rendered.
struct ToneRequest {
    TextureMapping mapping = TextureMapping::Uv;
    float tiling = 4.0f; ///< Material::tiling
    /// TextureMapping::Uv: the parts without UVs are drawn triplanar at this tiling.
    float triplanarTiling = 8.0f;
    Camera camera;
    uint32_t width = 512, height = 512;
    /// Draw back faces too (Material::doubleSided), so that a file whose triangles wind
    /// inconsistently is measured over all of its visible surface, not only where it winds
    /// the right way.
    bool doubleSided = true;
};

/// A renderer, the measuring TAM and offscreen targets on the caller's context, which must
/// outlive it. Each render() is one frame, submitted and waited for (Offscreen::render).
class ToneRenderer {
public:
    /// Creates the renderer and uploads `tam` (bake measureTamSpec() for the measures).
    static Result<ToneRenderer> create(const HeadlessContext& context, const bake::Tam& tam);

    /// Uploads the meshes (replacing those of an earlier call).
    Result<void> setScene(std::span<const SceneMesh> meshes);

    /// Renders the scene at the constant measuring tone; RGBA8 pixels, top row first.
    Result<std::vector<uint8_t>> render(const ToneRequest& request);

private:
    ToneRenderer(const HeadlessContext& context, Renderer renderer, TamId tam, MeasureTone tone);

    const HeadlessContext* context_;
    Renderer renderer_;
    TamId tam_;
    MeasureTone tone_;
    std::vector<MeshId> meshes_;
    std::vector<bool> hasUvs_; ///< per mesh
    std::vector<std::array<float, 16>> models_;
    std::map<std::pair<uint32_t, uint32_t>, Offscreen> targets_;
    uint64_t frame_ = 0;
};

} // namespace hatch::mapping_quality
