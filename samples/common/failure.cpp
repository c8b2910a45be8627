// quoted.
#include "hatch/samples/failure.hpp"

#include "hatch/samples/message_text.hpp"

namespace hatch::samples {

std::string quoted(std::string_view text) {
    // Built by appending: GCC 12 warns falsely (-Wrestrict, PR 105651) on "'" + string at -O3.
    std::string out;
    out.push_back('\'');
    out.append(escapedText(text, kMaxQuotedBytes));
    out.push_back('\'');
    return out;
}

} // namespace hatch::samples
