// A hatching renderer with a TAM and offscreen targets on the validated lavapipe context, for
// tests that render images and inspect the pixels.
#pragma once

#include "hatch/bake/tam.hpp"
#include "hatch/context.hpp"
#include "hatch/offscreen.hpp"
#include "hatch/renderer.hpp"
#include "image_compare.hpp"

#include <map>
#include <optional>
#include <span>
#include <utility>

namespace hatch::test {

class SceneRenderer {
public:
    /// Creates the renderer and uploads `tam`. Any failure fails the calling test
    /// (non-fatally) and leaves ok() false.
    SceneRenderer(HeadlessContext& context, const bake::Tam& tam);

    bool ok() const { return renderer_.has_value(); }
    /// Uploads a mesh; a failure fails the calling test and returns 0.
    MeshId upload(const MeshData& mesh);
    /// Renders `items` into a width × height target (created on first use of that size) and
    /// returns the pixels; a failure fails the calling test and returns an empty image.
    RgbaImage render(const FrameParams& frame, std::span<const DrawItem> items, uint32_t width,
                     uint32_t height);
    RgbaImage render(const FrameParams& frame, const DrawItem& item, uint32_t width,
                     uint32_t height) {
        return render(frame, std::span(&item, 1), width, height);
    }

private:
    HeadlessContext* context_ = nullptr;
    std::optional<Renderer> renderer_;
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
