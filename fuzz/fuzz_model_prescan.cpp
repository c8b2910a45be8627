// Fuzzes the model pre-scan (glTF JSON and GLB, XML, .x, OBJ, PLY, STL), the first byte
// choosing the format; it must never crash or hang whatever assimp would make of the file.
#include "model_prescan.hpp"

#include <cstddef>
#include <cstdint>

using namespace hatch::assets;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    if (size == 0)
        return 0;
    constexpr PrescanFormat kFormats[] = {
        PrescanFormat::Gltf, PrescanFormat::Glb, PrescanFormat::Collada, PrescanFormat::DirectX,
        PrescanFormat::Obj,  PrescanFormat::Ply, PrescanFormat::Stl};
    const PrescanFormat format = kFormats[data[0] % (sizeof kFormats / sizeof kFormats[0])];
    (void)prescanModel(format, std::span<const uint8_t>(data + 1, size - 1));
    return 0;
}
