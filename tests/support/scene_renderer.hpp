// A hatching renderer with a TAM and offscreen targets on the validated lavapipe context, for
// tests that render images and inspect the pixels.
#pragma once

#include "hatch/bake/tam.hpp"
#include "hatch/context.hpp"
#include "hatch/offscreen.hpp"
#include "hatch/renderer.hpp"
#include "image_compare.hpp"

#include <functional>
#include <map>
#include <optional>
#include <span>
#include <tuple>
#include <utility>

namespace hatch::test {

class SceneRenderer {
public:
    /// Creates the renderer with `desc` and creates `tam` as its TAM. Any failure fails the
    /// calling test (non-fatally) and leaves ok() false. Targets get `desc.samples` samples.
    SceneRenderer(HeadlessContext& context, const bake::Tam& tam, const RendererDesc& desc = {});

    bool ok() const { return renderer_.has_value(); }
    /// The renderer itself, for more TAMs, textures or destroying things (ok() must be true).
    Renderer& renderer() { return *renderer_; }
    /// The TAM created from the constructor's `tam`.
    TamId tam() const { return tam_; }
    /// A default material hatched with tam().
    Material material() const {
        Material m;
        m.tam = tam_;
        return m;
    }
    /// Uploads a mesh; a failure fails the calling test and returns 0.
    MeshId upload(const MeshData& mesh);
    /// Renders `items` with `frame` (its materials as given; frameIndex replaced by the next
    /// frame) into a width × height target (created on first use of that size) and returns
    /// the pixels; a failure fails the calling test and returns an empty image.
    /// `adjust`, when given, changes the target before the draw (depth compare, viewport, …).
    RgbaImage render(const FrameParams& frame, std::span<const DrawItem> items, uint32_t width,
                     uint32_t height, const std::function<void(RenderTarget&)>& adjust = {});
    /// One item drawn with `material`, hatched with tam() whatever material.tam says.
    RgbaImage render(const FrameParams& frame, const Material& material, const DrawItem& item,
                     uint32_t width, uint32_t height);

    /// The frame index the next render() uses.
    uint64_t nextFrame() const { return frameIndex_; }

private:
    HeadlessContext* context_ = nullptr;
    std::optional<Renderer> renderer_;
    RendererDesc desc_;
    TamId tam_ = 0;
    uint64_t frameIndex_ = 0;
    std::map<std::pair<uint32_t, uint32_t>, Offscreen> targets_;
};

/// A camera at `eye` looking at `center` with the given up vector, 0.8 rad vertical field
/// of view (like cameraAt), square aspect.
Camera cameraLookingAt(const std::array<float, 3>& eye, const std::array<float, 3>& center,
                       const std::array<float, 3>& up);

/// A directional light travelling along `direction` (need not be unit length).
Light directionalLight(std::array<float, 3> direction, float intensity,
                       std::array<float, 3> colour = {1, 1, 1});

} // namespace hatch::test
