#include "tam_cache.hpp"

#include "tam_source.hpp"

#include "hatch/bake/ktx2.hpp"
#include "hatch/bake/spec_text.hpp"
#include "hatch/bake/tam_file.hpp"
#include "hatch/version.hpp"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <system_error>

namespace fs = std::filesystem;

namespace hatch::render_cli {

std::optional<fs::path> cacheFolder() {
    if (const char* dir = std::getenv("HATCH_CACHE_DIR"); dir && *dir)
        return std::string(dir) == "off" ? std::nullopt : std::optional<fs::path>(dir);
    if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg && *xdg)
        return fs::path(xdg) / "hatch";
    if (const char* home = std::getenv("HOME"); home && *home)
        return fs::path(home) / ".cache" / "hatch";
    return std::nullopt;
}

namespace {

/// FNV-1a, 64 bits: a name for the spec's text (and the library version that baked it).
uint64_t hashOf(const std::string& text) {
    uint64_t h = 1469598103934665603ull;
    for (unsigned char c : text) {
        h ^= c;
        h *= 1099511628211ull;
    }
    return h;
}

std::optional<fs::path> cacheFile(const bake::TamSpec& spec) {
    if (!spec.strokeImage.empty()) // a user's stroke image: its content is not in the key
        return std::nullopt;
    auto folder = cacheFolder();
    if (!folder)
        return std::nullopt;
    char name[40];
    std::snprintf(name, sizeof name, "tam-%016llx.ktx2",
                  static_cast<unsigned long long>(
                      hashOf(std::string(versionString()) + "\n" + bake::specToText(spec))));
    return *folder / name;
}

} // namespace

std::variant<bake::Tam, RenderFailure> bakeOrReuse(const DeviceHandles& device,
                                                   const bake::TamSpec& spec,
                                                   const bake::StrokeProfile& profile,
                                                   std::string& cachedFrom) {
    cachedFrom.clear();
    const auto file = cacheFile(spec);
    std::error_code ec;
    if (file && fs::is_regular_file(*file, ec)) {
        // A damaged or foreign file is baked over, not trusted: the spec must match exactly.
        auto cached = bake::loadTamKtx2(file->string());
        if (cached && bake::specToText(cached->spec) == bake::specToText(spec)) {
            cachedFrom = file->string();
            return std::move(*cached);
        }
    }
    auto baked = bakeTam(device, spec, profile);
    if (std::holds_alternative<RenderFailure>(baked) || !file)
        return baked;
    fs::create_directories(file->parent_path(), ec);
    if (auto written = bake::writeKtx2(std::get<bake::Tam>(baked), file->string()); !written)
        std::fprintf(stderr, "hatch-render: warning: TAM cache not written: %s\n",
                     written.error().message.c_str());
    return baked;
}

} // namespace hatch::render_cli
