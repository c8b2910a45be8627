// The input checks of output paths, made before any work and creating nothing that stays:
// names within NAME_MAX and PATH_MAX, no directory at a file's path, and a folder that is, or
// can be created under, a writable directory of an ordinary file system (not /proc, /sys or
// another kernel file system, where root's access() says yes to everything).
#pragma once

#include "hatch/samples/failure.hpp"

#include <optional>
#include <string>

namespace hatch::samples {

/// The output file `path`: its file name and every other component at most NAME_MAX bytes,
/// the whole at most PATH_MAX, and not a directory.
std::optional<Failure> checkOutputFile(const std::string& path);

/// The folder `directory` exists as a directory, or its nearest existing ancestor is one (it
/// is then created after the work); that directory is on an ordinary file system and a file
/// can be created in it (proven by creating and removing an unpredictably named probe).
std::optional<Failure> checkOutputFolder(const std::string& directory);

} // namespace hatch::samples
