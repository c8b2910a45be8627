// A renderer on the validated lavapipe context with a small CPU-baked TAM, an offscreen
// target, and helpers to render draw items and read pixels back (renderer tests).
#pragma once

#include "hatch/bake/tam.hpp"
#include "hatch/offscreen.hpp"
#include "hatch/renderer.hpp"
#include "vulkan_fixture.hpp"

#include <optional>
#include <span>
#include <string>
#include <vector>

namespace hatch::test {

class RendererFixture : public VulkanTest {
protected:
    static constexpr uint32_t kSize = 96;

    void SetUp() override;

    /// A default material hatched with the fixture's TAM.
    Material material() const {
        Material m;
        m.tam = tamId_;
        return m;
    }

    /// Renders `items` with `material` (hatched with the fixture's TAM, whatever its `tam`) from
    /// a camera at `eye` looking at the origin, as the next frame; RGBA8 pixels.
    std::vector<uint8_t> render(const Material& material, std::span<const Light> lights,
                                std::span<const DrawItem> items,
                                const std::array<float, 3>& eye = {0, 0, 3});
    /// One item of `mesh` with the identity transform.
    std::vector<uint8_t> renderMesh(MeshId mesh, const Material& material,
                                    std::span<const Light> lights);
    /// Renders `frame` as it is (its materials, TAMs and camera) as the next frame.
    std::vector<uint8_t> renderFrame(FrameParams frame, std::span<const DrawItem> items);

    /// The next frame index (each render() is one frame; frame indices never go back).
    uint64_t nextFrame() { return frameIndex_++; }

    /// A directional light travelling along -Z (from a camera on +Z towards the scene).
    static Light frontLight(float intensity);

    /// Red channel of pixel (x, y).
    static int red(const std::vector<uint8_t>& rgba, uint32_t x, uint32_t y) {
        return rgba[(size_t(y) * kSize + x) * 4];
    }

    /// Writes `rgba` to <build>/test-images/<name>.png when HATCH_TEST_IMAGES is set, for
    /// looking at what a test rendered.
    static void saveForInspection(const std::string& name, const std::vector<uint8_t>& rgba);

    std::optional<Renderer> renderer_;
    std::optional<Offscreen> offscreen_;
    bake::Tam tam_;
    TamId tamId_ = 0;
    uint64_t frameIndex_ = 0;
};

} // namespace hatch::test
