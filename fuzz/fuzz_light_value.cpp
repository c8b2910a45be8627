// Fuzzes the --light parser and the value parsers every flag uses (numbers, counts, lists,
// colours). The first byte picks the parser.
#include "light_parse.hpp"
#include "value_parse.hpp"

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

using namespace hatch::render_cli;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    if (size == 0)
        return 0;
    const std::string_view text(reinterpret_cast<const char*>(data + 1), size - 1);
    switch (data[0] % 5) {
    case 0:
        if (auto light = parseLight(text)) {
            const float length =
                std::hypot(light->direction[0], light->direction[1], light->direction[2]);
            if (light->type != hatch::LightType::Point && !(std::fabs(length - 1) < 1e-3f))
                std::abort(); // a parsed direction is a unit vector
        }
        break;
    case 1:
        if (auto value = parseNumber(text, {0.0f, 1.0f}); value && !(*value >= 0 && *value <= 1))
            std::abort();
        break;
    case 2:
        (void)parseCount(text, 1, 1000);
        break;
    case 3:
        (void)parseNumbers(text, 3, kCoordinateRange);
        break;
    default:
        (void)parseColor(text);
        break;
    }
    return 0;
}
