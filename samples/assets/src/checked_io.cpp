// CheckedIOSystem::Exists / Open.
#include "checked_io.hpp"

#include "hatch/assets/confine.hpp"

#include <string_view>

#include <sys/stat.h>

namespace hatch::assets {

bool CheckedIOSystem::allowed(const char* file) const {
    if (!file)
        return false;
    struct stat st {};
    if (::stat(file, &st) != 0 || !S_ISREG(st.st_mode))
        return false;
    return baseDir_.empty() || pathIsUnder(baseDir_, file);
}

bool CheckedIOSystem::Exists(const char* file) const {
    return allowed(file);
}

Assimp::IOStream* CheckedIOSystem::Open(const char* file, const char* mode) {
    // Reading only: assimp's importers never write.
    if (!mode || std::string_view(mode).find_first_of("wa+") != std::string_view::npos)
        return nullptr;
    return allowed(file) ? DefaultIOSystem::Open(file, mode) : nullptr;
}

} // namespace hatch::assets
