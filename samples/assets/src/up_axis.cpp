// parseUpAxis, upAxisName, uprightRotation.
#include "hatch/assets/up_axis.hpp"

#include <array>
#include <cctype>

namespace hatch::assets {

Result<UpAxis> parseUpAxis(std::string_view text) {
    std::string lower;
    for (char c : text)
        lower.push_back(char(std::tolower(static_cast<unsigned char>(c))));
    UpAxis up;
    std::string_view rest = lower;
    if (!rest.empty() && (rest.front() == '-' || rest.front() == '+')) {
        up.negative = rest.front() == '-';
        rest.remove_prefix(1);
    }
    if (rest == "x" || rest == "y" || rest == "z") {
        up.axis = uint32_t(rest.front() - 'x');
        return up;
    }
    return makeError("expected x, y, z, -x, -y or -z");
}

std::string upAxisName(const UpAxis& up) {
    return std::string(up.negative ? "-" : "+") + char('X' + up.axis);
}

Matrix4 uprightRotation(const UpAxis& up) {
    // Rows of the 3×3 rotation R with R * up = +Y, then stored column-major.
    using Rows = std::array<std::array<float, 3>, 3>;
    Rows r = {{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};
    const float s = up.negative ? -1.0f : 1.0f;
    if (up.axis == 2) // (x, y, z) -> (x, s z, -s y)
        r = {{{1, 0, 0}, {0, 0, s}, {0, -s, 0}}};
    else if (up.axis == 0) // (x, y, z) -> (-s y, s x, z)
        r = {{{0, -s, 0}, {s, 0, 0}, {0, 0, 1}}};
    else if (up.negative) // (x, y, z) -> (x, -y, -z)
        r = {{{1, 0, 0}, {0, -1, 0}, {0, 0, -1}}};
    Matrix4 m{};
    for (size_t row = 0; row < 3; ++row)
        for (size_t column = 0; column < 3; ++column)
            m[column * 4 + row] = r[row][column];
    m[15] = 1;
    return m;
}

} // namespace hatch::assets
