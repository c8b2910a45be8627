// pathIsUnder on std::filesystem::canonical / weakly_canonical.
#include "hatch/assets/confine.hpp"

#include <system_error>

namespace fs = std::filesystem;

namespace hatch::assets {

bool pathIsUnder(const fs::path& root, const fs::path& path) {
    std::error_code ec;
    const fs::path base = fs::canonical(root, ec);
    if (ec)
        return false;
    const fs::path resolved = fs::weakly_canonical(fs::absolute(path, ec), ec);
    if (ec)
        return false;
    // Component by component: "/a/bc" is not under "/a/b".
    auto r = resolved.begin();
    for (const fs::path& part : base) {
        if (r == resolved.end() || *r != part)
            return false;
        ++r;
    }
    return true;
}

} // namespace hatch::assets
