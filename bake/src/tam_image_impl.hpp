// The Vulkan objects behind a TamImage.
#pragma once

#include "hatch/bake/tam_image.hpp"
#include "hatch/vk/image.hpp"

namespace hatch::bake {

struct TamImage::Impl {
    vk::Image image;
};

} // namespace hatch::bake
