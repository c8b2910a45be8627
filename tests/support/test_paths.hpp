// Paths for tests: the source tests/ folder, the build folder, fresh scratch folders.
#pragma once

#include <string>

namespace hatch::test {

std::string dataDir();   ///< tests/ in the source tree (golden files live in tests/golden)
std::string binaryDir(); ///< top of the build tree
/// An empty folder under the build tree for one test (removed and re-created).
std::string scratchDir(const std::string& name);

} // namespace hatch::test
