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

    /// Renders `items` from a camera at `eye` looking at the origin; RGBA8 pixels.
    std::vector<uint8_t> render(const Shading& shading, std::span<const Light> lights,
                                std::span<const DrawItem> items,
                                const std::array<float, 3>& eye = {0, 0, 3});
    /// One item of `mesh` with the identity transform.
    std::vector<uint8_t> renderMesh(MeshId mesh, const Shading& shading,
                                    std::span<const Light> lights);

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
};

} // namespace hatch::test
