// The cache of on-the-fly bakes: a TAM baked from a spec with the built-in stroke profile is
// written as KTX2 under the cache folder, named by a hash of the spec's text, and read back
// by later runs instead of baking again. The folder is $HATCH_CACHE_DIR, else
// $XDG_CACHE_HOME/hatch, else ~/.cache/hatch; HATCH_CACHE_DIR=off turns the cache off.
#pragma once

#include "render_failure.hpp"

#include "hatch/bake/stroke_profile.hpp"
#include "hatch/bake/tam.hpp"
#include "hatch/device.hpp"

#include <filesystem>
#include <optional>
#include <string>
#include <variant>

namespace hatch::render_cli {

/// The cache folder (see above), or none when the cache is off or there is no home.
std::optional<std::filesystem::path> cacheFolder();

/// The cached bake of `spec` when there is a valid one, else a GPU bake of it (stored in the
/// cache when the spec uses the built-in profile; a cache that cannot be written is skipped
/// with a warning on stderr). `cachedFrom` is set to the file the TAM came from, or cleared.
std::variant<bake::Tam, RenderFailure> bakeOrReuse(const DeviceHandles& device,
                                                   const bake::TamSpec& spec,
                                                   const bake::StrokeProfile& profile,
                                                   std::string& cachedFrom);

} // namespace hatch::render_cli
