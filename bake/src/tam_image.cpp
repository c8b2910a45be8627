#include "tam_image_impl.hpp"

namespace hatch::bake {

TamImage::TamImage() = default;
TamImage::TamImage(TamImage&&) noexcept = default;
TamImage& TamImage::operator=(TamImage&&) noexcept = default;
TamImage::~TamImage() = default;

TamImage::TamImage(std::unique_ptr<Impl> impl, uint32_t size, uint32_t mipCount, uint32_t layers,
                   const TamImageState& state)
    : impl_(std::move(impl)), size_(size), mipCount_(mipCount), layers_(layers), state_(state) {}

VkImage TamImage::image() const {
    return impl_ ? impl_->image.get() : VK_NULL_HANDLE;
}

VkImageView TamImage::view() const {
    return impl_ ? impl_->image.view() : VK_NULL_HANDLE;
}

} // namespace hatch::bake
