// pathIsUnder: the check behind sandboxed loading (LoadLimits::baseDir, hatch-render's
// --base-dir): a path stays under a folder once '..' is folded and every symlink of its
// existing part is followed.
#pragma once

#include <filesystem>

namespace hatch::assets {

/// Whether `path` (absolute, or relative to the working directory) names `root` or something
/// inside it, both resolved: '.' and '..' folded, symlinks followed wherever the path exists
/// (a symlink pointing out of `root` is out). A root that does not exist holds nothing.
bool pathIsUnder(const std::filesystem::path& root, const std::filesystem::path& path);

} // namespace hatch::assets
