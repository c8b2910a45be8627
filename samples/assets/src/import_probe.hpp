// probeImport: assimp's import of a file run first in a child process, under a time budget
// and (outside sanitizer builds) an address-space limit. assimp's parsers have bugs that no
// pre-scan can know in advance (a mutated Collada or .x file can crash it); a crash, a hang
// or a memory blow-up then ends the child, not the program, and the file is refused. The
// import is deterministic: when the child's import returns, the program's own import
// returns too, with the same scene or the same error.
#pragma once

#include "hatch/result.hpp"

#include <functional>

namespace hatch::assets {

struct ProbeLimits {
    double seconds = 30;                            ///< wall-clock budget of the child
    uint64_t addressSpaceBytes = uint64_t(8) << 30; ///< RLIMIT_AS of the child
};

/// Runs `import` (which must return true when the import succeeded) in a forked child.
/// Errors: the child was killed by a signal (a crash), ran out of its time or memory, or
/// could not be started.
Result<void> probeImport(const std::function<bool()>& import, const ProbeLimits& limits = {});

} // namespace hatch::assets
