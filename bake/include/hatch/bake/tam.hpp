// Tam: the result of a bake, on the CPU (the GPU baker also leaves it in a VkImage).
#pragma once

#include "hatch/bake/tam_spec.hpp"
#include "hatch/tam_texture.hpp"

#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace hatch::bake {

/// Units of Stroke::angle per full turn (the bakers' trigonometry table).
inline constexpr uint32_t kAngleSteps = 4096;

/// One stroke as the bakers chose it. Positions and lengths are relative to the image
/// width, so the same record draws the stroke at every level (level nesting, docs/baking.md).
struct Stroke {
    uint32_t centerX = 0; ///< Q16 fraction of the tile width
    uint32_t centerY = 0; ///< Q16 fraction of the tile width
    uint32_t length = 0;  ///< Q16 fraction of the tile width
    uint32_t angle = 0;   ///< index into the trig table (kAngleSteps per full turn)
    uint32_t tone = 0;    ///< column the stroke was added in
    uint32_t level = 0;   ///< level it was chosen for (0 = coarsest); drawn there and finer
    bool operator==(const Stroke&) const = default;
};

/// What a bake measured for one cell (tone column × TAM level).
struct CellReport {
    uint32_t tone = 0;
    uint32_t level = 0;   ///< 0 = coarsest
    uint32_t size = 0;    ///< pixels
    double target = 0;    ///< darkness target
    double measured = 0;  ///< measured with spec.toneMeasure on the 8-bit output
    double darkness = 0;  ///< mean darkness of the 8-bit output (always reported)
    uint32_t strokes = 0; ///< strokes present in the cell (inherited included)
    uint32_t added = 0;   ///< strokes chosen for this cell
    uint32_t steps = 0;   ///< selection steps run for this cell (incl. rejected ones)
    bool withinTolerance = false;
};

struct Tam {
    TamSpec spec;
    uint32_t toneCount = 0;
    uint32_t finestSize = 0;
    uint32_t mipCount = 0; ///< full chain to 1×1
    /// Intensity texels (255 = white paper), mip-major like KTX2 level data: for mip m
    /// (0 = finest), for layer t, (finestSize>>m)² bytes row-major.
    std::vector<uint8_t> texels;
    std::vector<CellReport> report; ///< tone-major: report[tone * levelCount + level]
    std::vector<Stroke> strokes;    ///< in drawing order
    std::string device;             ///< what baked it ("CPU reference" or a Vulkan device)
    double bakeSeconds = 0;

    uint32_t mipSize(uint32_t mip) const { return finestSize >> mip; }
    size_t mipOffset(uint32_t mip) const;
    /// Texels of one tone at one mip level.
    std::span<const uint8_t> image(uint32_t tone, uint32_t mip) const;
    std::span<uint8_t> image(uint32_t tone, uint32_t mip);
    /// Mip index of TAM level `level` (0 = coarsest TAM level).
    uint32_t mipOfLevel(uint32_t level) const { return spec.levelCount - 1 - level; }
    const CellReport& cell(uint32_t tone, uint32_t level) const {
        return report[tone * spec.levelCount + level];
    }
};

/// The renderer's view of a baked TAM (Renderer::setTam); it borrows tam.texels.
inline TamTexture toTamTexture(const Tam& tam) {
    return {tam.finestSize, tam.toneCount, tam.mipCount, tam.texels};
}

/// Allocates texels for a spec (all white).
Tam makeEmptyTam(const TamSpec& spec);

/// Fills the mips below the coarsest TAM level by 2×2 box filtering (rounded).
void boxFilterSmallMips(Tam& tam);

} // namespace hatch::bake
