#include "hatch/bake/contact_sheet.hpp"

#include "hatch/bake/atomic_file.hpp"
#include "hatch/bake/file_set.hpp"

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <system_error>

namespace hatch::bake {
namespace {

namespace fs = std::filesystem;

uint32_t clampedTile(const ContactSheetOptions& o) {
    return std::clamp(o.tile, 1u, kMaxSheetTile);
}
uint32_t clampedMargin(const ContactSheetOptions& o) {
    return std::min(o.margin, kMaxSheetMargin);
}

/// Row top of `level`: margin, then every coarser row and its margin.
uint32_t rowTop(const TamSpec& spec, uint32_t level, uint32_t tile, uint32_t margin) {
    uint32_t y = margin;
    for (uint32_t l = 0; l < level; ++l)
        y += levelSize(spec, l) * tile + margin;
    return y;
}

bool tamMatchesSpec(const Tam& tam) {
    return tam.toneCount == tam.spec.toneCount && tam.finestSize == tam.spec.finestSize &&
           tam.spec.levelCount >= 1 && tam.spec.levelCount <= tam.mipCount &&
           tam.texels.size() >= tam.mipOffset(tam.mipCount);
}

void fillRect(Image8& img, const SheetRect& r, uint8_t value) {
    for (uint32_t y = r.y; y < r.y + r.height && y < img.height; ++y)
        for (uint32_t x = r.x; x < r.x + r.width && x < img.width; ++x)
            img.pixels[size_t(y) * img.width + x] = value;
}

/// One-pixel outline just outside `r`, clipped to the image.
void drawFrame(Image8& img, const SheetRect& r, uint8_t value) {
    if (r.x == 0 || r.y == 0)
        return;
    const SheetRect outer{r.x - 1, r.y - 1, r.width + 2, r.height + 2};
    fillRect(img, {outer.x, outer.y, outer.width, 1}, value);
    fillRect(img, {outer.x, outer.y + outer.height - 1, outer.width, 1}, value);
    fillRect(img, {outer.x, outer.y, 1, outer.height}, value);
    fillRect(img, {outer.x + outer.width - 1, outer.y, 1, outer.height}, value);
}

void blitTiled(Image8& img, const SheetRect& r, std::span<const uint8_t> cell, uint32_t size) {
    for (uint32_t y = 0; y < r.height; ++y)
        for (uint32_t x = 0; x < r.width; ++x)
            img.pixels[size_t(r.y + y) * img.width + r.x + x] =
                cell[size_t(y % size) * size + x % size];
}

std::string oneLine(std::string text) {
    std::replace(text.begin(), text.end(), '\n', ' ');
    std::replace(text.begin(), text.end(), '\r', ' ');
    const auto end = text.find_last_not_of(' ');
    text.erase(end == std::string::npos ? 0 : end + 1);
    return text.empty() ? "unknown error" : text;
}

/// The PNG file's bytes, encoded in memory; errors name `path`.
Result<std::vector<uint8_t>> encodePngFor(const Image8& image, const std::string& path) {
    const auto fail = [&](const std::string& why) {
        return makeError("cannot write PNG '" + path + "': " + oneLine(why));
    };
    if (image.width == 0 || image.height == 0 || image.channels < 1 || image.channels > 4 ||
        image.pixels.size() != size_t(image.width) * image.height * image.channels)
        return fail("image is empty or malformed");
    auto out = OIIO::ImageOutput::create("png");
    if (!out)
        return fail(OIIO::geterror());
    std::vector<uint8_t> bytes;
    OIIO::Filesystem::IOVecOutput sink(bytes);
    if (!out->set_ioproxy(&sink))
        return fail(out->geterror());
    OIIO::ImageSpec spec(int(image.width), int(image.height), int(image.channels),
                         OIIO::TypeDesc::UINT8);
    if (image.channels == 2 || image.channels == 4) {
        spec.alpha_channel = int(image.channels) - 1;
        spec.attribute("oiio:UnassociatedAlpha", 1); // our pixels are straight alpha, as in PNG
    }
    if (!out->open(path, spec))
        return fail(out->geterror());
    const bool written = out->write_image(OIIO::TypeDesc::UINT8, image.pixels.data());
    const bool closed = out->close();
    if (!written || !closed)
        return fail(out->geterror());
    return bytes;
}

std::string cellFileName(uint32_t tone, uint32_t level, uint32_t size) {
    char name[64];
    std::snprintf(name, sizeof name, "tone%02u_level%u_%u.png", tone, level, size);
    return name;
}

} // namespace

SheetRect contactSheetCell(const TamSpec& spec, const ContactSheetOptions& options, uint32_t tone,
                           uint32_t level) {
    const uint32_t tile = clampedTile(options), margin = clampedMargin(options);
    const uint32_t columnWidth = spec.finestSize * tile;
    const uint32_t side = levelSize(spec, level) * tile;
    return {margin + tone * (columnWidth + margin) + (columnWidth - side) / 2,
            rowTop(spec, level, tile, margin), side, side};
}

SheetRect contactSheetSize(const TamSpec& spec, const ContactSheetOptions& options) {
    const uint32_t tile = clampedTile(options), margin = clampedMargin(options);
    return {0, 0, margin + spec.toneCount * (spec.finestSize * tile + margin),
            rowTop(spec, spec.levelCount, tile, margin)};
}

Image8 makeContactSheet(const Tam& tam, const ContactSheetOptions& options) {
    if (!tamMatchesSpec(tam))
        return {};
    const SheetRect size = contactSheetSize(tam.spec, options);
    Image8 sheet{size.width, size.height, 1, {}};
    sheet.pixels.assign(size_t(size.width) * size.height, options.background);
    for (uint32_t tone = 0; tone < tam.toneCount; ++tone)
        for (uint32_t level = 0; level < tam.spec.levelCount; ++level) {
            const SheetRect r = contactSheetCell(tam.spec, options, tone, level);
            if (options.frame)
                drawFrame(sheet, r, options.frameGrey);
        }
    for (uint32_t tone = 0; tone < tam.toneCount; ++tone)
        for (uint32_t level = 0; level < tam.spec.levelCount; ++level) {
            const uint32_t mip = tam.mipOfLevel(level);
            blitTiled(sheet, contactSheetCell(tam.spec, options, tone, level), tam.image(tone, mip),
                      tam.mipSize(mip));
        }
    return sheet;
}

Result<std::vector<uint8_t>> encodePng(const Image8& image, const std::string& path) {
    return encodePngFor(image, path);
}

Result<void> writePng(const Image8& image, const std::string& path) {
    auto bytes = encodePngFor(image, path);
    if (!bytes)
        return bytes.error();
    return writeFileAtomically(path, std::span<const uint8_t>(bytes.value()));
}

Result<std::vector<NamedBytes>> encodeCellPngs(const Tam& tam) {
    if (!tamMatchesSpec(tam))
        return makeError("cannot write cell PNGs: the TAM's texels do not match its spec");
    std::vector<NamedBytes> cells;
    for (uint32_t tone = 0; tone < tam.toneCount; ++tone)
        for (uint32_t level = 0; level < tam.spec.levelCount; ++level) {
            const uint32_t mip = tam.mipOfLevel(level);
            const uint32_t size = tam.mipSize(mip);
            const auto cell = tam.image(tone, mip);
            const Image8 image{size, size, 1, {cell.begin(), cell.end()}};
            const std::string name = cellFileName(tone, level, size);
            auto bytes = encodePngFor(image, name);
            if (!bytes)
                return bytes.error();
            cells.push_back({name, std::move(*bytes)});
        }
    return cells;
}

Result<void> writeCellPngs(const Tam& tam, const std::string& directory) {
    std::error_code ec;
    if (!fs::is_directory(directory, ec))
        return makeError("cannot write cell PNGs: '" + directory + "' is not a directory");
    auto cells = encodeCellPngs(tam);
    if (!cells)
        return cells.error();
    FileSet set(false);
    for (NamedBytes& cell : *cells)
        if (auto added = set.add((fs::path(directory) / cell.name).string(), std::move(cell.bytes));
            !added)
            return added;
    return set.commit();
}

} // namespace hatch::bake
