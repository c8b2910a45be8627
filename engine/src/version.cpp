#include "hatch/version.hpp"

#define HATCH_STR2(x) #x
#define HATCH_STR(x) HATCH_STR2(x)

namespace hatch {

int version() {
    return HATCH_VERSION;
}

const char* versionString() {
    return HATCH_STR(HATCH_VERSION_MAJOR) "." HATCH_STR(HATCH_VERSION_MINOR) "." HATCH_STR(
        HATCH_VERSION_PATCH);
}

} // namespace hatch
