#include "test_paths.hpp"

#include <filesystem>

namespace hatch::test {

std::string dataDir() {
    return HATCH_TEST_DATA_DIR;
}
std::string binaryDir() {
    return HATCH_BINARY_DIR;
}

std::string scratchDir(const std::string& name) {
    const auto dir = std::filesystem::path(HATCH_BINARY_DIR) / "test-scratch" / name;
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    return dir.string();
}

} // namespace hatch::test
