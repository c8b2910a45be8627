// hatch-figure-column-skipping: renders docs/images/column_skipping.png, the figure of
// docs/rendering.md "Column skipping and the filtered mode": the scene of
// column_skipping_scene.hpp in the three tone evaluations (per-vertex | per-fragment |
// filtered), above an 8× crop of each. The crop's place is outlined in red.
//
//   hatch-figure-column-skipping docs/images/column_skipping.png
#include "column_skipping_scene.hpp"

#include "hatch/bake/baker.hpp"
#include "hatch/bake/contact_sheet.hpp"
#include "hatch/context.hpp"
#include "hatch/offscreen.hpp"
#include "hatch/renderer.hpp"

#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

namespace {

using namespace hatch;

constexpr uint32_t kPanel = 256; // rendered size of each mode
constexpr uint32_t kCrop = 32;   // crop of each panel, shown 8× below it
constexpr uint32_t kCropX = 208; // top-left corner of the crop
constexpr uint32_t kCropY = 80;
static_assert(kCropX + kCrop <= kPanel && kCropY + kCrop <= kPanel);
constexpr uint32_t kGutter = 8;                // white space around and between the panels
constexpr uint8_t kOutline[3] = {220, 40, 40}; // colour of the crop outline

int fail(const std::string& what) {
    std::fprintf(stderr, "hatch-figure-column-skipping: %s\n", what.c_str());
    return 1;
}

struct Canvas {
    bake::Image8 image;

    Canvas(uint32_t width, uint32_t height)
        : image{width, height, 3, std::vector<uint8_t>(size_t(width) * height * 3, 255)} {}

    void set(uint32_t x, uint32_t y, const uint8_t* rgb) {
        uint8_t* px = &image.pixels[(size_t(y) * image.width + x) * 3];
        px[0] = rgb[0], px[1] = rgb[1], px[2] = rgb[2];
    }
    /// Pastes the region (sx, sy, size × size) of an RGBA panel at (x, y), magnified `zoom`×.
    void paste(const std::vector<uint8_t>& rgba, uint32_t sx, uint32_t sy, uint32_t size,
               uint32_t zoom, uint32_t x, uint32_t y) {
        for (uint32_t j = 0; j < size * zoom; ++j)
            for (uint32_t i = 0; i < size * zoom; ++i)
                set(x + i, y + j, &rgba[((size_t(sy) + j / zoom) * kPanel + sx + i / zoom) * 4]);
    }
    void outline(uint32_t x, uint32_t y, uint32_t size) {
        for (uint32_t i = 0; i < size; ++i) {
            set(x + i, y, kOutline), set(x + i, y + size - 1, kOutline);
            set(x, y + i, kOutline), set(x + size - 1, y + i, kOutline);
        }
    }
};

int run(const std::string& outPath) {
    ContextOptions options;
    auto context = HeadlessContext::create(options);
    if (!context)
        return fail(context.error().message);
    auto tam = bake::bakeCpu(figures::columnSkippingTamSpec(), bake::builtinPenProfile());
    if (!tam)
        return fail(tam.error().message);
    auto renderer = Renderer::create(context->handles());
    if (!renderer)
        return fail(renderer.error().message);
    if (auto created =
            renderer->createTam({tam->finestSize, tam->toneCount, tam->mipCount, tam->texels});
        !created)
        return fail(created.error().message);
    auto mesh = renderer->uploadMesh(figures::makeRidgedPlane());
    if (!mesh)
        return fail(mesh.error().message);
    auto target = Offscreen::create(context->handles(), kPanel, kPanel);
    if (!target)
        return fail(target.error().message);

    const std::vector<Light> lights = figures::columnSkippingLights();
    const ToneEvaluation modes[] = {ToneEvaluation::PerVertex, ToneEvaluation::PerFragment,
                                    ToneEvaluation::Filtered};
    constexpr uint32_t kZoom = kPanel / kCrop;
    Canvas canvas(3 * kPanel + 4 * kGutter, 2 * kPanel + 3 * kGutter);
    for (uint32_t column = 0; column < 3; ++column) {
        const Material material = figures::columnSkippingMaterial(modes[column]);
        FrameParams frame = figures::columnSkippingFrame(std::span(&material, 1), lights);
        frame.frameIndex = column;
        DrawItem item;
        item.mesh = *mesh;
        Result<void> drawn;
        auto pixels = target->render([&](VkCommandBuffer cmd) {
            drawn = renderer->draw(cmd, target->target(), frame, std::span(&item, 1));
        });
        if (!drawn)
            return fail(drawn.error().message);
        if (!pixels)
            return fail(pixels.error().message);
        const uint32_t x = kGutter + column * (kPanel + kGutter);
        canvas.paste(*pixels, 0, 0, kPanel, 1, x, kGutter);
        canvas.outline(x + kCropX - 1, kGutter + kCropY - 1, kCrop + 2);
        canvas.paste(*pixels, kCropX, kCropY, kCrop, kZoom, x, 2 * kGutter + kPanel);
    }
    if (auto written = bake::writePng(canvas.image, outPath); !written)
        return fail(written.error().message);
    std::printf("wrote %s (rendered on %s)\n", outPath.c_str(), context->deviceName().c_str());
    return 0;
}

} // namespace

int main(int argc, char** argv) {
    if (argc != 2) {
        std::fprintf(stderr, "usage: hatch-figure-column-skipping OUT.png\n");
        return 2;
    }
    return run(argv[1]);
}
