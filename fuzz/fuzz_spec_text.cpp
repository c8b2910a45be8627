// Fuzzes specFromText and validate (spec files, the KTX2 "hatch.spec" entry), and the text
// round trip of every spec it accepts.
#include "hatch/bake/spec_text.hpp"
#include "hatch/bake/tam_spec.hpp"

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    auto spec = hatch::bake::specFromText(text);
    if (!spec)
        return 0;
    if (hatch::bake::validate(*spec).empty()) {
        (void)hatch::bake::toneTargets(*spec);
        (void)hatch::bake::columnLayerMasks(*spec);
        (void)hatch::bake::mipCount(*spec);
    }
    const std::string again = hatch::bake::specToText(*spec);
    auto reparsed = hatch::bake::specFromText(again);
    if (!reparsed || hatch::bake::specToText(*reparsed) != again)
        std::abort(); // a spec that does not survive its own text
    return 0;
}
