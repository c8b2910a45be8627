// Fuzzes applySceneText (--scene FILE.json): JSON parsing, every section's reader and the
// flag parsers it calls. Paths in the scene are only resolved, never opened here.
#include "render_options.hpp"
#include "scene_json.hpp"

#include <cstddef>
#include <cstdint>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    hatch::render_cli::RenderOptions options;
    (void)hatch::render_cli::applySceneText(
        std::string_view(reinterpret_cast<const char*>(data), size), "/fuzz/scene.json", options);
    return 0;
}
