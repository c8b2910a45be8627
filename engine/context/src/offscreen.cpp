#include "hatch/offscreen.hpp"

#include "hatch/vk/buffer.hpp"
#include "hatch/vk/image.hpp"
#include "hatch/vk/one_shot.hpp"
#include "hatch/vk/transfer.hpp"

#include <cmath>
#include <cstring>

namespace hatch {

struct Offscreen::Impl {
    DeviceHandles handles;
    std::shared_ptr<vk::Dispatch> fn;
    vk::MemoryContext memory;
    vk::Image color, depth, resolve; ///< resolve: with MSAA only
    vk::Buffer readback;
    OffscreenDesc desc;
};

Offscreen::Offscreen(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Offscreen::Offscreen(Offscreen&&) noexcept = default;
Offscreen& Offscreen::operator=(Offscreen&&) noexcept = default;
Offscreen::~Offscreen() = default;
uint32_t Offscreen::width() const {
    return impl_->desc.width;
}
uint32_t Offscreen::height() const {
    return impl_->desc.height;
}

Result<Offscreen> Offscreen::create(const DeviceHandles& handles, uint32_t width, uint32_t height) {
    return create(handles, OffscreenDesc{width, height});
}

Result<Offscreen> Offscreen::create(const DeviceHandles& handles, const OffscreenDesc& desc) {
    auto fn = vk::loadDispatch(handles);
    if (!fn)
        return fn.error();
    auto o = std::make_unique<Impl>();
    o->handles = handles;
    o->fn = std::make_shared<vk::Dispatch>(*fn);
    o->memory.device = {handles.device, o->fn.get(), nullptr};
    o->fn->vkGetPhysicalDeviceMemoryProperties(handles.physicalDevice, &o->memory.memory);
    o->desc = desc;
    const bool msaa = desc.samples != VK_SAMPLE_COUNT_1_BIT;
    vk::ImageDesc color;
    color.format = VK_FORMAT_R8G8B8A8_UNORM;
    color.width = desc.width;
    color.height = desc.height;
    color.samples = desc.samples;
    color.usage = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT;
    if (!msaa)
        color.usage |= VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
    color.viewType = VK_IMAGE_VIEW_TYPE_2D;
    vk::ImageDesc depth = color;
    depth.format = VK_FORMAT_D32_SFLOAT;
    depth.usage = VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT;
    depth.aspect = VK_IMAGE_ASPECT_DEPTH_BIT;
    auto c = vk::Image::create(o->memory, color);
    if (!c)
        return c.error();
    auto d = vk::Image::create(o->memory, depth);
    if (!d)
        return d.error();
    if (msaa) {
        vk::ImageDesc resolve = color;
        resolve.samples = VK_SAMPLE_COUNT_1_BIT;
        resolve.usage = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
        auto r = vk::Image::create(o->memory, resolve);
        if (!r)
            return r.error();
        o->resolve = std::move(*r);
    }
    auto rb = vk::Buffer::create(o->memory, VkDeviceSize(desc.width) * desc.height * 4,
                                 VK_BUFFER_USAGE_TRANSFER_DST_BIT, vk::MemoryUse::Readback);
    if (!rb)
        return rb.error();
    o->color = std::move(*c);
    o->depth = std::move(*d);
    o->readback = std::move(*rb);
    return Offscreen(std::move(o));
}

RenderTarget Offscreen::target() const {
    RenderTarget t;
    t.color = impl_->color.view();
    t.depth = impl_->depth.view();
    t.resolveColor = impl_->resolve.view();
    t.extent = {impl_->desc.width, impl_->desc.height};
    return t;
}

Result<std::vector<uint8_t>>
Offscreen::render(const std::function<void(VkCommandBuffer)>& drawInto) {
    Impl& o = *impl_;
    const vk::Dispatch& fn = *o.fn;
    auto oneShot = vk::OneShot::create(o.memory.device, o.handles.queue, o.handles.queueFamily);
    if (!oneShot)
        return oneShot.error();
    auto cmd = oneShot->begin();
    if (!cmd)
        return cmd.error();
    const bool msaa = o.desc.samples != VK_SAMPLE_COUNT_1_BIT;
    for (const vk::Image* image : {&o.color, msaa ? &o.resolve : nullptr})
        if (image)
            vk::transitionImage(fn, *cmd, *image, VK_IMAGE_LAYOUT_UNDEFINED,
                                VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_PIPELINE_STAGE_2_NONE,
                                VK_ACCESS_2_NONE, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                                VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT);
    vk::transitionImage(
        fn, *cmd, o.depth, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL,
        VK_PIPELINE_STAGE_2_NONE, VK_ACCESS_2_NONE,
        VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT,
        VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT |
            VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT);
    drawInto(*cmd);
    VkBufferImageCopy region{};
    region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    region.imageExtent = {o.desc.width, o.desc.height, 1};
    vk::recordImageReadback(
        fn, *cmd, msaa ? o.resolve : o.color, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
        VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT,
        o.readback.get(), std::span<const VkBufferImageCopy>(&region, 1));
    if (auto r = oneShot->submitAndWait(); !r)
        return r.error();
    o.readback.invalidate();
    std::vector<uint8_t> pixels(size_t(o.desc.width) * o.desc.height * 4);
    std::memcpy(pixels.data(), o.readback.mapped(), pixels.size());
    return pixels;
}

namespace {

std::array<float, 3> sub(const std::array<float, 3>& a, const std::array<float, 3>& b) {
    return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
}
std::array<float, 3> cross(const std::array<float, 3>& a, const std::array<float, 3>& b) {
    return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
float dot(const std::array<float, 3>& a, const std::array<float, 3>& b) {
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
std::array<float, 3> normalize(const std::array<float, 3>& a) {
    const float l = std::sqrt(dot(a, a));
    return {a[0] / l, a[1] / l, a[2] / l};
}

} // namespace

Mat4 lookAt(const std::array<float, 3>& eye, const std::array<float, 3>& center,
            const std::array<float, 3>& up) {
    const auto f = normalize(sub(center, eye));
    const auto s = normalize(cross(f, up));
    const auto u = cross(s, f);
    return {s[0], u[0], -f[0], 0, s[1],         u[1],         -f[1],       0,
            s[2], u[2], -f[2], 0, -dot(s, eye), -dot(u, eye), dot(f, eye), 1};
}

Mat4 perspective(float fovY, float aspect, float n, float f) {
    const float t = 1.0f / std::tan(fovY / 2);
    Mat4 m{};
    m[0] = t / aspect;
    m[5] = -t; // Vulkan: y points down in clip space
    m[10] = f / (n - f);
    m[11] = -1;
    m[14] = n * f / (n - f);
    return m;
}

Camera cameraAt(const std::array<float, 3>& eye, float aspect) {
    Camera c;
    const Mat4 v = lookAt(eye, {0, 0, 0}, {0, 1, 0});
    const Mat4 p = perspective(0.8f, aspect, 0.1f, 50.0f);
    std::memcpy(c.view, v.data(), sizeof c.view);
    std::memcpy(c.projection, p.data(), sizeof c.projection);
    std::memcpy(c.position, eye.data(), sizeof c.position);
    return c;
}

} // namespace hatch
