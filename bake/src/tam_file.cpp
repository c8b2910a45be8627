#include "hatch/bake/tam_file.hpp"

#include "hatch/bake/ktx2.hpp"

namespace hatch::bake {

Result<Tam> loadTamKtx2(const std::string& path) {
    auto image = readKtx2(path);
    if (!image)
        return image.error();
    auto tam = tamFromKtx2(*image);
    if (!tam)
        return Error{tam.error().code, path + ": " + tam.error().message, VK_SUCCESS};
    return std::move(tam).value();
}

} // namespace hatch::bake
