// quoted.
#include "hatch/samples/failure.hpp"

namespace hatch::samples {

std::string quoted(std::string_view text) {
    // Built by appending: GCC 12 warns falsely (-Wrestrict, PR 105651) on "'" + string at -O3.
    std::string out;
    out.reserve(text.size() + 2);
    out.push_back('\'');
    out.append(text);
    out.push_back('\'');
    return out;
}

} // namespace hatch::samples
