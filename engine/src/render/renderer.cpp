// The hatching renderer: resources on the caller's device; draw() and recordInPass() record
// only.
#include "hatch/renderer.hpp"

#include "hatch/vk/layouts.hpp"
#include "hatch/vk/one_shot.hpp"
#include "render/draw_plan.hpp"
#include "render/draw_recorder.hpp"
#include "render/frame_slots.hpp"
#include "render/pipeline_set.hpp"
#include "resources/gpu_mesh.hpp"
#include "resources/id_table.hpp"
#include "resources/retire_queue.hpp"
#include "resources/samplers.hpp"
#include "resources/surface_textures.hpp"
#include "resources/tam_images.hpp"
#include "resources/tam_packer.hpp"

#include <algorithm>
#include <array>
#include <functional>
#include <optional>
#include <string>

namespace hatch {

using namespace detail;

namespace {

/// The most joints RendererDesc::maxJointsPerFrame may ask for (64 MiB per frame slot, within
/// every device's guaranteed storage-buffer range).
constexpr uint32_t kMaxJointsPerFrameLimit = 1u << 20;

} // namespace

struct Renderer::Impl {
    std::unique_ptr<vk::Dispatch> fn;
    vk::DeviceRef device;
    vk::MemoryContext memory;
    VkQueue queue = VK_NULL_HANDLE;
    uint32_t queueFamily = 0;
    RendererDesc desc;
    MessageCallback onMessage;

    vk::Unique<VkDescriptorSetLayout> frameSetLayout;   // set 0: view, materials, joints
    vk::Unique<VkDescriptorSetLayout> tamSetLayout;     // set 1: the item's TAM
    vk::Unique<VkDescriptorSetLayout> textureSetLayout; // set 2: the item's surface texture
    vk::Unique<VkPipelineLayout> layout;
    PipelineSet pipelines;
    vk::Unique<VkSampler> tamSampler;
    FrameSlots frames;
    IdTable<GpuMesh> meshes;
    IdTable<TamImages> tams;
    std::optional<TamImages> whiteTam; // bound for items drawn without hatching
    TamPacker packer;                  // TAMs from images on the device
    std::optional<SurfaceTextures> textures;
    RetireQueue retired;
    DrawPlan plan; // kept to reuse its storage

    Result<void> submitOnce(const std::function<void(VkCommandBuffer)>& record) {
        auto oneShot = vk::OneShot::create(device, queue, queueFamily);
        if (!oneShot)
            return oneShot.error();
        auto cmd = oneShot->begin();
        if (!cmd)
            return cmd.error();
        record(*cmd);
        return oneShot->submitAndWait();
    }
    SubmitOnce submitter() {
        return [this](const std::function<void(VkCommandBuffer)>& record) {
            return submitOnce(record);
        };
    }
    /// The first frame index from which a resource retired now may be freed.
    uint64_t freeFrom() const {
        return frames.anyFrame() ? frames.lastFrame() + desc.framesInFlight : 0;
    }
    /// The same for what a command buffer recorded now uses: it may belong to the next frame.
    uint64_t freeFromNextFrame() const {
        return (frames.anyFrame() ? frames.lastFrame() + 1 : 0) + desc.framesInFlight;
    }
    PlanResources planResources() { return {meshes, tams, *whiteTam, *textures, pipelines}; }
    void message(MessageSeverity severity, const std::string& text) const {
        if (onMessage)
            onMessage(severity, text);
    }

    Result<void> record(VkCommandBuffer cmd, const PassState& pass, const FrameParams& frame,
                        std::span<const DrawItem> items, const RenderTarget* target);
};

Renderer::Renderer(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Renderer::Renderer(Renderer&&) noexcept = default;
Renderer& Renderer::operator=(Renderer&&) noexcept = default;
Renderer::~Renderer() = default;

Result<Renderer> Renderer::create(const DeviceHandles& handles, const RendererDesc& desc) {
    if (desc.framesInFlight < 1 || desc.framesInFlight > 16)
        return makeError("framesInFlight must be 1..16");
    if (desc.maxViewsPerFrame < 1 || desc.maxViewsPerFrame > 64)
        return makeError("maxViewsPerFrame must be 1..64");
    if (desc.maxMaterialsPerFrame < 1 || desc.maxMaterialsPerFrame > (1u << 20))
        return makeError("maxMaterialsPerFrame must be 1..2^20");
    if (desc.maxJointsPerFrame > kMaxJointsPerFrameLimit)
        return makeError("maxJointsPerFrame must be at most " +
                         std::to_string(kMaxJointsPerFrameLimit));
    if (!(desc.maxAnisotropy >= 1.0f))
        return makeError("maxAnisotropy must be at least 1 (1 turns anisotropic filtering off)");
    auto dispatch = vk::loadDispatch(handles);
    if (!dispatch)
        return dispatch.error();
    auto impl = std::make_unique<Impl>();
    impl->fn = std::make_unique<vk::Dispatch>(*dispatch);
    impl->device = {handles.device, impl->fn.get(), handles.allocator};
    impl->memory.device = impl->device;
    impl->fn->vkGetPhysicalDeviceMemoryProperties(handles.physicalDevice, &impl->memory.memory);
    impl->queue = handles.queue;
    impl->queueFamily = handles.queueFamily;
    impl->desc = desc;
    impl->onMessage = handles.onMessage;
    const vk::DeviceRef& d = impl->device;
    VkPhysicalDeviceProperties props{};
    impl->fn->vkGetPhysicalDeviceProperties(handles.physicalDevice, &props);
    VkSampleCountFlags samples =
        props.limits.framebufferColorSampleCounts & props.limits.framebufferDepthSampleCounts;
    if ((samples & desc.samples) == 0 || std::popcount(uint32_t(desc.samples)) != 1) {
        std::string allowed;
        for (uint32_t count = 1; count <= 64; count *= 2)
            if ((samples & count) != 0)
                allowed += (allowed.empty() ? "" : ", ") + std::to_string(count);
        return makeError(ErrorCode::Unsupported,
                         "RendererDesc::samples " + std::to_string(uint32_t(desc.samples)) +
                             " is not a sample count the device supports for colour and depth (" +
                             allowed + ")");
    }
    if (desc.maxAnisotropy > props.limits.maxSamplerAnisotropy) {
        impl->desc.maxAnisotropy = props.limits.maxSamplerAnisotropy;
        impl->message(MessageSeverity::Info, "maxAnisotropy clamped to the device's " +
                                                 std::to_string(props.limits.maxSamplerAnisotropy));
    }

    constexpr VkShaderStageFlags vertexAndFragment =
        VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT;
    const std::array<VkDescriptorSetLayoutBinding, 3> frameBindings{{
        {0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER_DYNAMIC, 1, vertexAndFragment, nullptr},
        {1, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER_DYNAMIC, 1, vertexAndFragment, nullptr},
        {2, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, VK_SHADER_STAGE_VERTEX_BIT, nullptr},
    }};
    const std::array<VkDescriptorSetLayoutBinding, 2> tamBindings{{
        {0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, VK_SHADER_STAGE_FRAGMENT_BIT, nullptr},
        {1, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, VK_SHADER_STAGE_FRAGMENT_BIT, nullptr},
    }};
    const VkDescriptorSetLayoutBinding textureBinding{0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER,
                                                      1, VK_SHADER_STAGE_FRAGMENT_BIT, nullptr};
    auto frameLayout = vk::createSetLayout(d, frameBindings);
    if (!frameLayout)
        return frameLayout.error();
    impl->frameSetLayout = std::move(*frameLayout);
    auto tamLayout = vk::createSetLayout(d, tamBindings);
    if (!tamLayout)
        return tamLayout.error();
    impl->tamSetLayout = std::move(*tamLayout);
    auto textureLayout = vk::createSetLayout(d, std::span(&textureBinding, 1));
    if (!textureLayout)
        return textureLayout.error();
    impl->textureSetLayout = std::move(*textureLayout);
    const VkPushConstantRange push{vertexAndFragment, 0, sizeof(DrawPush)};
    const std::array<VkDescriptorSetLayout, 3> setLayouts{
        impl->frameSetLayout.get(), impl->tamSetLayout.get(), impl->textureSetLayout.get()};
    auto layout = vk::createPipelineLayout(d, setLayouts, push);
    if (!layout)
        return layout.error();
    impl->layout = std::move(*layout);
    auto shaders = RenderShaders::create(d);
    if (!shaders)
        return shaders.error();
    impl->pipelines =
        PipelineSet(d, std::move(*shaders), impl->layout.get(), impl->desc, &impl->onMessage);

    auto sampler = createRepeatingSampler(d, VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE,
                                          impl->desc.maxAnisotropy, "TAM");
    if (!sampler)
        return sampler.error();
    impl->tamSampler = std::move(*sampler);
    auto frames =
        FrameSlots::create(impl->memory, props.limits, impl->desc, impl->frameSetLayout.get());
    if (!frames)
        return frames.error();
    impl->frames = std::move(*frames);
    auto textures = SurfaceTextures::create(impl->memory, impl->textureSetLayout.get(),
                                            impl->desc.maxAnisotropy, impl->submitter());
    if (!textures)
        return textures.error();
    impl->textures.emplace(std::move(*textures));
    const uint8_t white = 255;
    auto whiteTam = uploadTam(impl->memory, TamTexture{1, 1, 1, std::span(&white, 1)},
                              impl->tamSetLayout.get(), impl->tamSampler.get(), impl->submitter());
    if (!whiteTam)
        return whiteTam.error();
    impl->whiteTam.emplace(std::move(*whiteTam));
    auto packer = TamPacker::create(impl->memory);
    if (!packer)
        return packer.error();
    impl->packer = std::move(*packer);
    return Renderer(std::move(impl));
}

Result<MeshId> Renderer::uploadMesh(const MeshData& mesh) {
    if (std::string problem = validateMesh(mesh); !problem.empty())
        return makeError("mesh: " + problem);
    Impl& m = *impl_;
    if (mesh.jointCount > m.frames.joints().capacity())
        return makeError("mesh: " + std::to_string(mesh.jointCount) +
                         " joints, more than RendererDesc::maxJointsPerFrame (" +
                         std::to_string(m.frames.joints().capacity()) + ") lets a frame draw");
    auto gpu = uploadGpuMesh(m.memory, *m.fn, mesh, m.submitter());
    if (!gpu)
        return gpu.error();
    return m.meshes.insert(std::move(*gpu));
}

Result<void> Renderer::destroyMesh(MeshId id) {
    auto mesh = impl_->meshes.take(id);
    if (!mesh)
        return makeError(ErrorCode::NotFound, "destroyMesh: unknown mesh id " + std::to_string(id));
    impl_->retired.retire(std::move(mesh), impl_->freeFrom());
    return {};
}

Result<TextureId> Renderer::uploadTexture(const TextureData& texture) {
    return impl_->textures->upload(texture, impl_->submitter());
}

Result<void> Renderer::destroyTexture(TextureId id) {
    auto texture = impl_->textures->take(id);
    if (!texture)
        return makeError(ErrorCode::NotFound,
                         "destroyTexture: unknown texture id " + std::to_string(id));
    impl_->retired.retire(std::move(texture), impl_->freeFrom());
    return {};
}

Result<TamId> Renderer::createTam(const TamTexture& tam) {
    Impl& m = *impl_;
    auto images = uploadTam(m.memory, tam, m.tamSetLayout.get(), m.tamSampler.get(), m.submitter());
    if (!images)
        return images.error();
    return m.tams.insert(std::move(*images));
}

Result<void> Renderer::updateTam(TamId id, const TamTexture& tam) {
    Impl& m = *impl_;
    TamImages* current = m.tams.find(id);
    if (!current)
        return makeError(ErrorCode::NotFound, "updateTam: unknown TAM id " + std::to_string(id));
    auto images = uploadTam(m.memory, tam, m.tamSetLayout.get(), m.tamSampler.get(), m.submitter());
    if (!images)
        return images.error();
    m.retired.retire(std::make_unique<TamImages>(std::move(*current)), m.freeFrom());
    *current = std::move(*images);
    return {};
}

Result<void> Renderer::destroyTam(TamId id) {
    auto tam = impl_->tams.take(id);
    if (!tam)
        return makeError(ErrorCode::NotFound, "destroyTam: unknown TAM id " + std::to_string(id));
    impl_->retired.retire(std::move(tam), impl_->freeFrom());
    return {};
}

Result<TamId> Renderer::createTam(VkCommandBuffer cmd, const TamImageSource& source) {
    Impl& m = *impl_;
    auto packed = m.packer.record(cmd, source, m.tamSetLayout.get(), m.tamSampler.get());
    if (!packed)
        return packed.error();
    m.retired.retire(std::move(packed->second), m.freeFromNextFrame());
    return m.tams.insert(std::move(packed->first));
}

Result<void> Renderer::updateTam(VkCommandBuffer cmd, TamId id, const TamImageSource& source) {
    Impl& m = *impl_;
    TamImages* current = m.tams.find(id);
    if (!current)
        return makeError(ErrorCode::NotFound, "updateTam: unknown TAM id " + std::to_string(id));
    auto packed = m.packer.record(cmd, source, m.tamSetLayout.get(), m.tamSampler.get());
    if (!packed)
        return packed.error();
    m.retired.retire(std::move(packed->second), m.freeFromNextFrame());
    m.retired.retire(std::make_unique<TamImages>(std::move(*current)), m.freeFrom());
    *current = std::move(packed->first);
    return {};
}

void Renderer::releaseRetired() {
    impl_->retired.releaseAll();
}

Result<void> Renderer::prepare(std::span<const Material> materials, std::span<const Light> lights,
                               bool depthPrepass) {
    Impl& m = *impl_;
    const bool skinnedToo = m.meshes.any([](const GpuMesh& mesh) { return mesh.jointCount > 0; });
    const bool colorsToo =
        m.meshes.any([](const GpuMesh& mesh) { return mesh.colors.get() != VK_NULL_HANDLE; });
    return preparePipelines(m.planResources(), materials, lights, depthPrepass, skinnedToo,
                            colorsToo);
}

Result<void> Renderer::Impl::record(VkCommandBuffer cmd, const PassState& pass,
                                    const FrameParams& frame, std::span<const DrawItem> items,
                                    const RenderTarget* target) {
    if (pass.extent.width == 0 || pass.extent.height == 0)
        return makeError("draw: the pass needs an extent");
    auto view = packView(frame, pass.extent);
    if (!view)
        return view.error();
    if (auto planned = planDraw(planResources(), frame, items, plan); !planned)
        return planned.error();
    auto placement = frames.place(frame.frameIndex, uint32_t(plan.materials.size()), plan.joints);
    if (!placement)
        return placement.error();
    if (placement->newFrame)
        retired.collect(frame.frameIndex);

    // Everything is checked: write the view's data and record.
    for (uint32_t i = 0; i < plan.materials.size(); ++i)
        frames.writeMaterial(placement->slot, placement->firstMaterial + i, plan.materials[i]);
    for (PlannedItem& p : plan.items) {
        p.push.normalMatrix[7] += float(placement->firstJoint);
        p.materialOffset = frames.materialOffset(placement->firstMaterial + p.material);
        const DrawItem& item = items[p.item];
        if (!item.joints.empty())
            frames.joints().write(placement->slot, uint32_t(p.push.normalMatrix[7]), item.joints);
    }
    frames.commit(frame.frameIndex, *placement, *view, uint32_t(plan.materials.size()),
                  plan.joints);
    frames.flush();

    const RecordContext context{*fn, layout.get(), frames.set(placement->slot),
                                frames.dynamicOffset(*placement)};
    if (target)
        recordOwnPass(context, cmd, *target, frame.depthPrepass, plan);
    else
        recordPass(context, cmd, pass, frame.depthPrepass, plan);
    return {};
}

Result<void> Renderer::draw(VkCommandBuffer cmd, const RenderTarget& target,
                            const FrameParams& frame, std::span<const DrawItem> items) {
    if (impl_->desc.renderPass != VK_NULL_HANDLE)
        return makeError(ErrorCode::InvalidState,
                         "draw: this renderer was created for a render pass "
                         "(RendererDesc::renderPass); record with recordInPass()");
    if (target.color == VK_NULL_HANDLE || target.depth == VK_NULL_HANDLE)
        return makeError("draw: the render target needs colour and depth views");
    if (target.resolveColor != VK_NULL_HANDLE && impl_->desc.samples == VK_SAMPLE_COUNT_1_BIT)
        return makeError("draw: a resolve target needs RendererDesc::samples above 1");
    return impl_->record(cmd, passOf(target), frame, items, &target);
}

Result<void> Renderer::recordInPass(VkCommandBuffer cmd, const PassState& pass,
                                    const FrameParams& frame, std::span<const DrawItem> items) {
    return impl_->record(cmd, pass, frame, items, nullptr);
}

RendererStats Renderer::stats() const {
    const Impl& m = *impl_;
    return {m.meshes.live(), m.textures->count(), m.tams.live(), m.pipelines.count(),
            m.retired.pending()};
}

} // namespace hatch
