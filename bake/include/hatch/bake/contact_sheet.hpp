// Contact sheet and per-cell PNGs of a TAM, laid out like the thesis figures (docs/baking.md):
// tones across (lightest left), TAM levels down (coarsest top).
#pragma once

#include "hatch/bake/tam.hpp"
#include "hatch/result.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace hatch::bake {

/// An 8-bit image, row-major, `channels` interleaved samples per pixel.
struct Image8 {
    uint32_t width = 0;
    uint32_t height = 0;
    uint32_t channels = 1;
    std::vector<uint8_t> pixels; ///< width * height * channels bytes
};

inline constexpr uint32_t kMaxSheetTile = 4;
inline constexpr uint32_t kMaxSheetMargin = 256;

struct ContactSheetOptions {
    uint32_t margin = 8;      ///< pixels around and between cells (clamped to kMaxSheetMargin)
    uint32_t tile = 1;        ///< repeat each cell tile×tile to show seamless tiling (1..4)
    bool frame = true;        ///< thin frame just outside each cell (needs margin >= 1)
    uint8_t frameGrey = 160;  ///< intensity of the frame
    uint8_t background = 255; ///< intensity of the paper around the cells
};

/// Where one cell (tone column × TAM level) lands on the sheet.
struct SheetRect {
    uint32_t x = 0;
    uint32_t y = 0;
    uint32_t width = 0;
    uint32_t height = 0;
};

/// Grid geometry: every column is as wide as the finest cell (times tile); every row is as
/// tall as its own level (times tile); cells are centred in their column, at the top of their
/// row, with `margin` pixels before, between and after the slots.
SheetRect contactSheetCell(const TamSpec& spec, const ContactSheetOptions& options, uint32_t tone,
                           uint32_t level);
/// Full sheet size (x = y = 0).
SheetRect contactSheetSize(const TamSpec& spec, const ContactSheetOptions& options);

/// The sheet as a one-channel image. Returns an empty image (width = height = 0) if the
/// Tam's texels do not match its spec.
Image8 makeContactSheet(const Tam& tam, const ContactSheetOptions& options = {});

/// The bytes of a PNG file of the image (1..4 channels), encoded in memory; errors name `path`.
Result<std::vector<uint8_t>> encodePng(const Image8& image, const std::string& path);

/// A file's name and content.
struct NamedBytes {
    std::string name;
    std::vector<uint8_t> bytes;
};

/// Every TAM cell as a PNG named tone{TT}_level{L}_{size}.png, e.g. "tone03_level1_32.png".
Result<std::vector<NamedBytes>> encodeCellPngs(const Tam& tam);

/// Writes a PNG (1..4 channels: grey, grey+alpha, RGB, RGBA) atomically: encoded in memory,
/// then written with writeFileAtomically (a temporary file beside `path`, renamed over it).
/// On error nothing is left at `path` or beside it.
Result<void> writePng(const Image8& image, const std::string& path);

/// Writes every TAM cell (encodeCellPngs) to `directory`, which must exist; all of them or
/// none (a FileSet).
Result<void> writeCellPngs(const Tam& tam, const std::string& directory);

} // namespace hatch::bake
