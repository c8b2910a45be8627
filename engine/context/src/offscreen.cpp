#include "hatch/offscreen.hpp"

#include "hatch/vk/one_shot.hpp"
#include "hatch/vk/transfer.hpp"

#include <cmath>
#include <cstring>

namespace hatch {

Result<Offscreen> Offscreen::create(const DeviceHandles& handles, uint32_t width, uint32_t height) {
    auto fn = vk::loadDispatch(handles);
    if (!fn)
        return fn.error();
    Offscreen o;
    o.handles_ = handles;
    o.fn_ = std::make_shared<vk::Dispatch>(*fn);
    o.memory_.device = {handles.device, o.fn_.get(), nullptr};
    o.fn_->vkGetPhysicalDeviceMemoryProperties(handles.physicalDevice, &o.memory_.memory);
    o.width_ = width;
    o.height_ = height;
    vk::ImageDesc color;
    color.format = VK_FORMAT_R8G8B8A8_UNORM;
    color.width = width;
    color.height = height;
    color.usage = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
    color.viewType = VK_IMAGE_VIEW_TYPE_2D;
    vk::ImageDesc depth = color;
    depth.format = VK_FORMAT_D32_SFLOAT;
    depth.usage = VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT;
    depth.aspect = VK_IMAGE_ASPECT_DEPTH_BIT;
    auto c = vk::Image::create(o.memory_, color);
    if (!c)
        return c.error();
    auto d = vk::Image::create(o.memory_, depth);
    if (!d)
        return d.error();
    auto rb = vk::Buffer::create(o.memory_, VkDeviceSize(width) * height * 4,
                                 VK_BUFFER_USAGE_TRANSFER_DST_BIT, vk::MemoryUse::Readback);
    if (!rb)
        return rb.error();
    o.color_ = std::move(*c);
    o.depth_ = std::move(*d);
    o.readback_ = std::move(*rb);
    return o;
}

RenderTarget Offscreen::target() const {
    RenderTarget t;
    t.color = color_.view();
    t.depth = depth_.view();
    t.extent = {width_, height_};
    return t;
}

Result<std::vector<uint8_t>>
Offscreen::render(const std::function<void(VkCommandBuffer)>& drawInto) {
    const vk::Dispatch& fn = *fn_;
    auto oneShot = vk::OneShot::create(memory_.device, handles_.queue, handles_.queueFamily);
    if (!oneShot)
        return oneShot.error();
    auto cmd = oneShot->begin();
    if (!cmd)
        return cmd.error();
    vk::transitionImage(fn, *cmd, color_, VK_IMAGE_LAYOUT_UNDEFINED,
                        VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_PIPELINE_STAGE_2_NONE,
                        VK_ACCESS_2_NONE, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                        VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT);
    vk::transitionImage(
        fn, *cmd, depth_, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL,
        VK_PIPELINE_STAGE_2_NONE, VK_ACCESS_2_NONE,
        VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT,
        VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT |
            VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT);
    drawInto(*cmd);
    VkBufferImageCopy region{};
    region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    region.imageExtent = {width_, height_, 1};
    vk::recordImageReadback(fn, *cmd, color_, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                            VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                            VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, readback_.get(),
                            std::span<const VkBufferImageCopy>(&region, 1));
    if (auto r = oneShot->submitAndWait(); !r)
        return r.error();
    readback_.invalidate();
    std::vector<uint8_t> pixels(size_t(width_) * height_ * 4);
    std::memcpy(pixels.data(), readback_.mapped(), pixels.size());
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
