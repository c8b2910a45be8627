// Fuzzes decodeKtx2 and tamFromKtx2 (the --tam and --spec FILE.ktx2 readers).
#include "hatch/bake/ktx2.hpp"

#include <cstddef>
#include <cstdint>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    auto image = hatch::bake::decodeKtx2(std::span<const uint8_t>(data, size));
    if (image)
        (void)hatch::bake::tamFromKtx2(*image);
    return 0;
}
