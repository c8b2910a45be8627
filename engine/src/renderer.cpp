// The hatching renderer: resources on the caller's device, draw() records only.
#include "hatch/renderer.hpp"

#include "gpu_mesh.hpp"
#include "hatch/vk/buffer.hpp"
#include "hatch/vk/image.hpp"
#include "hatch/vk/layouts.hpp"
#include "hatch/vk/one_shot.hpp"
#include "hatch/vk/transfer.hpp"
#include "joint_palettes.hpp"
#include "render_pipeline.hpp"
#include "render_uniforms.hpp"
#include "render_variant.hpp"
#include "surface_textures.hpp"
#include "tam_layers.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <functional>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

namespace hatch {

using namespace detail;

namespace {

/// The most joints RendererDesc::maxJointsPerFrame may ask for (64 MiB per frame slot, within
/// every device's guaranteed storage-buffer range).
constexpr uint32_t kMaxJointsPerFrameLimit = 1u << 20;

/// Checks an item's joint palette against its mesh (jointCount 0: rigid) and what is left of
/// the frame's `capacity` after `used` joints.
Result<void> checkPalette(const DrawItem& item, uint32_t jointCount, uint32_t used,
                          uint32_t capacity) {
    const std::string mesh = "mesh id " + std::to_string(item.mesh);
    if (jointCount == 0) {
        if (!item.joints.empty())
            return makeError("draw: joint matrices given for the rigid " + mesh);
        return {};
    }
    if (item.joints.size() != size_t(jointCount) * 16)
        return makeError("draw: skinned " + mesh + " needs " + std::to_string(jointCount) +
                         " joint matrices (" + std::to_string(jointCount * 16) + " floats), got " +
                         std::to_string(item.joints.size()) + " floats");
    if (!std::all_of(item.joints.begin(), item.joints.end(),
                     [](float x) { return std::isfinite(x); }))
        return makeError("draw: the joint matrices of " + mesh + " are not all finite");
    if (uint64_t(used) + jointCount > capacity)
        return makeError("draw: the frame's skinned items need more than " +
                         std::to_string(capacity) +
                         " joint matrices (RendererDesc::maxJointsPerFrame)");
    return {};
}

} // namespace

struct Renderer::Impl {
    std::unique_ptr<vk::Dispatch> fn;
    vk::DeviceRef device;
    vk::MemoryContext memory;
    VkQueue queue = VK_NULL_HANDLE;
    uint32_t queueFamily = 0;
    RendererDesc desc;
    VkDeviceSize uniformStride = 0;

    RenderShaders shaders;
    vk::Unique<VkDescriptorSetLayout> setLayout;        // set 0: frame uniforms and the TAM
    vk::Unique<VkDescriptorSetLayout> textureSetLayout; // set 1: the item's surface texture
    vk::Unique<VkPipelineLayout> layout;
    std::unordered_map<uint32_t, vk::Unique<VkPipeline>> pipelines; // by variant key, compiled
                                                                    // on first use
    std::array<vk::Unique<VkPipeline>, 2> outlinePipelines; // [skinned], compiled on first use
    std::array<vk::Unique<VkPipeline>, 2> prepassPipelines; // [skinned], compiled on first use
    vk::Unique<VkSampler> sampler;
    vk::Unique<VkDescriptorPool> pool;
    std::vector<VkDescriptorSet> sets; // one per frame slot
    vk::Buffer uniforms;               // framesInFlight slots
    JointPalettes joints;              // framesInFlight slots
    vk::Image tam, boxTam;
    uint32_t toneCount = 0;
    uint32_t tamMipLevels = 0;
    std::vector<GpuMesh> meshes;
    std::optional<SurfaceTextures> textures;
    /// What draw() records per item, checked before recording; kept to reuse its storage.
    struct PreparedItem {
        VkPipeline pipeline;
        VkPipeline outline; ///< VK_NULL_HANDLE without outlines
        VkPipeline prepass; ///< VK_NULL_HANDLE without a depth prepass
        VkDescriptorSet textureSet;
        DrawPush push;
    };
    std::vector<PreparedItem> prepared;

    /// The pipeline in `slot`, compiled by `create` the first time it is asked for.
    template <class Create>
    static Result<VkPipeline> compiledOnce(vk::Unique<VkPipeline>& slot, const Create& create) {
        if (!slot) {
            auto created = create();
            if (!created)
                return created.error();
            slot = std::move(*created);
        }
        return slot.get();
    }

    Result<VkPipeline> pipelineFor(const PipelineVariant& variant) {
        return compiledOnce(pipelines[variant.key()], [&] {
            return createHatchPipeline(device, shaders, layout.get(), desc, variant);
        });
    }
    Result<VkPipeline> prepass(bool skinned) {
        return compiledOnce(prepassPipelines[skinned], [&] {
            return createDepthPrepassPipeline(device, shaders, layout.get(), desc, skinned);
        });
    }
    Result<VkPipeline> outline(bool skinned) {
        return compiledOnce(outlinePipelines[skinned], [&] {
            return createOutlinePipeline(device, shaders, layout.get(), desc, skinned);
        });
    }
    bool anySkinnedMesh() const {
        return std::any_of(meshes.begin(), meshes.end(),
                           [](const GpuMesh& mesh) { return mesh.jointCount > 0; });
    }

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

    void writeDescriptors() {
        for (uint32_t i = 0; i < sets.size(); ++i) {
            VkDescriptorBufferInfo ubo{uniforms.get(), uniformStride * i, sizeof(FrameUniforms)};
            VkDescriptorImageInfo images[2] = {
                {sampler.get(), tam.view(), VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL},
                {sampler.get(), boxTam.view(), VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL}};
            const VkDescriptorBufferInfo palette = joints.slotRange(i);
            std::array<VkWriteDescriptorSet, 4> writes{};
            for (uint32_t b = 0; b < 4; ++b) {
                writes[b] = {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
                writes[b].dstSet = sets[i];
                writes[b].dstBinding = b;
                writes[b].descriptorCount = 1;
                writes[b].descriptorType = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
                if (b == 0) {
                    writes[b].descriptorType = VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER;
                    writes[b].pBufferInfo = &ubo;
                } else if (b == 3) {
                    writes[b].descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
                    writes[b].pBufferInfo = &palette;
                } else {
                    writes[b].pImageInfo = &images[b - 1];
                }
            }
            fn->vkUpdateDescriptorSets(device.device, uint32_t(writes.size()), writes.data(), 0,
                                       nullptr);
        }
    }
};

Renderer::Renderer(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Renderer::Renderer(Renderer&&) noexcept = default;
Renderer& Renderer::operator=(Renderer&&) noexcept = default;
Renderer::~Renderer() = default;

Result<Renderer> Renderer::create(const DeviceHandles& handles, const RendererDesc& desc) {
    if (desc.framesInFlight < 1 || desc.framesInFlight > 16)
        return makeError("framesInFlight must be 1..16");
    if (desc.maxJointsPerFrame > kMaxJointsPerFrameLimit)
        return makeError("maxJointsPerFrame must be at most " +
                         std::to_string(kMaxJointsPerFrameLimit));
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
    const vk::DeviceRef& d = impl->device;
    VkPhysicalDeviceProperties props{};
    impl->fn->vkGetPhysicalDeviceProperties(handles.physicalDevice, &props);
    const VkDeviceSize align =
        std::max<VkDeviceSize>(props.limits.minUniformBufferOffsetAlignment, 16);
    impl->uniformStride = (sizeof(FrameUniforms) + align - 1) / align * align;

    std::array<VkDescriptorSetLayoutBinding, 4> bindings{};
    bindings[0] = {0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 1,
                   VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, nullptr};
    bindings[1] = {1, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, VK_SHADER_STAGE_FRAGMENT_BIT,
                   nullptr};
    bindings[2] = {2, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, VK_SHADER_STAGE_FRAGMENT_BIT,
                   nullptr};
    bindings[3] = {3, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, VK_SHADER_STAGE_VERTEX_BIT, nullptr};
    auto setLayout = vk::createSetLayout(d, bindings);
    if (!setLayout)
        return setLayout.error();
    impl->setLayout = std::move(*setLayout);
    const VkDescriptorSetLayoutBinding textureBinding{0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER,
                                                      1, VK_SHADER_STAGE_FRAGMENT_BIT, nullptr};
    auto textureSetLayout = vk::createSetLayout(d, std::span(&textureBinding, 1));
    if (!textureSetLayout)
        return textureSetLayout.error();
    impl->textureSetLayout = std::move(*textureSetLayout);
    const VkPushConstantRange push{VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0,
                                   sizeof(DrawPush)};
    const std::array<VkDescriptorSetLayout, 2> setLayouts{impl->setLayout.get(),
                                                          impl->textureSetLayout.get()};
    auto layout = vk::createPipelineLayout(d, setLayouts, push);
    if (!layout)
        return layout.error();
    impl->layout = std::move(*layout);
    auto shaders = RenderShaders::create(d);
    if (!shaders)
        return shaders.error();
    impl->shaders = std::move(*shaders);

    VkSamplerCreateInfo samplerInfo{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
    samplerInfo.magFilter = VK_FILTER_LINEAR;
    samplerInfo.minFilter = VK_FILTER_LINEAR;
    samplerInfo.mipmapMode = VK_SAMPLER_MIPMAP_MODE_LINEAR; // trilinear (hardware LOD)
    samplerInfo.addressModeU = VK_SAMPLER_ADDRESS_MODE_REPEAT;
    samplerInfo.addressModeV = VK_SAMPLER_ADDRESS_MODE_REPEAT;
    samplerInfo.addressModeW = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
    samplerInfo.maxLod = VK_LOD_CLAMP_NONE;
    VkSampler sampler = VK_NULL_HANDLE;
    if (VkResult r = d.fn->vkCreateSampler(d.device, &samplerInfo, d.allocator, &sampler);
        r != VK_SUCCESS)
        return vk::vkError("vkCreateSampler", r);
    impl->sampler = vk::Unique<VkSampler>(d, sampler);

    auto uniforms = vk::Buffer::create(impl->memory, impl->uniformStride * desc.framesInFlight,
                                       VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, vk::MemoryUse::Upload);
    if (!uniforms)
        return uniforms.error();
    impl->uniforms = std::move(*uniforms);
    auto joints = JointPalettes::create(impl->memory, desc.framesInFlight, desc.maxJointsPerFrame,
                                        props.limits.minStorageBufferOffsetAlignment);
    if (!joints)
        return joints.error();
    impl->joints = std::move(*joints);

    const std::array<VkDescriptorPoolSize, 3> sizes{{
        {VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, desc.framesInFlight},
        {VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 2 * desc.framesInFlight},
        {VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, desc.framesInFlight},
    }};
    VkDescriptorPoolCreateInfo poolInfo{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
    poolInfo.maxSets = desc.framesInFlight;
    poolInfo.poolSizeCount = uint32_t(sizes.size());
    poolInfo.pPoolSizes = sizes.data();
    VkDescriptorPool pool = VK_NULL_HANDLE;
    if (VkResult r = d.fn->vkCreateDescriptorPool(d.device, &poolInfo, d.allocator, &pool);
        r != VK_SUCCESS)
        return vk::vkError("vkCreateDescriptorPool", r);
    impl->pool = vk::Unique<VkDescriptorPool>(d, pool);
    std::vector<VkDescriptorSetLayout> layouts(desc.framesInFlight, impl->setLayout.get());
    impl->sets.resize(desc.framesInFlight);
    VkDescriptorSetAllocateInfo alloc{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
    alloc.descriptorPool = pool;
    alloc.descriptorSetCount = desc.framesInFlight;
    alloc.pSetLayouts = layouts.data();
    if (VkResult r = d.fn->vkAllocateDescriptorSets(d.device, &alloc, impl->sets.data());
        r != VK_SUCCESS)
        return vk::vkError("vkAllocateDescriptorSets", r);
    Impl* raw = impl.get();
    auto textures =
        SurfaceTextures::create(impl->memory, impl->textureSetLayout.get(),
                                [raw](const std::function<void(VkCommandBuffer)>& record) {
                                    return raw->submitOnce(record);
                                });
    if (!textures)
        return textures.error();
    impl->textures.emplace(std::move(*textures));
    return Renderer(std::move(impl));
}

Result<MeshId> Renderer::uploadMesh(const MeshData& mesh) {
    if (std::string problem = validateMesh(mesh); !problem.empty())
        return makeError("mesh: " + problem);
    Impl& m = *impl_;
    if (mesh.jointCount > m.joints.capacity())
        return makeError("mesh: " + std::to_string(mesh.jointCount) +
                         " joints, more than RendererDesc::maxJointsPerFrame (" +
                         std::to_string(m.joints.capacity()) + ") lets a frame draw");
    auto gpu = uploadGpuMesh(m.memory, *m.fn, mesh,
                             [&m](const auto& record) { return m.submitOnce(record); });
    if (!gpu)
        return gpu.error();
    m.meshes.push_back(std::move(*gpu));
    return MeshId(m.meshes.size() - 1);
}

Result<void> Renderer::setTam(const TamTexture& tam) {
    Impl& m = *impl_;
    vk::ImageDesc desc;
    desc.format = VK_FORMAT_R8_UNORM;
    desc.width = desc.height = tam.size;
    desc.mipLevels = tam.mipLevels;
    desc.layers = tam.layers;
    uint32_t fullChain = 1;
    for (uint32_t s = tam.size; s > 1; s >>= 1)
        ++fullChain;
    if (tam.size == 0 || (tam.size & (tam.size - 1)) != 0 || tam.layers == 0 ||
        tam.mipLevels != fullChain)
        return makeError("TAM texture must be a power-of-two square with a full mip chain");
    if (tam.texels.size() != vk::packedSize(desc, 1))
        return makeError("TAM texture holds " + std::to_string(tam.texels.size()) +
                         " bytes, expected " + std::to_string(vk::packedSize(desc, 1)));
    const std::vector<uint8_t> pairs = tonePairs(tam.texels, tam.size, tam.layers, tam.mipLevels);
    const std::vector<uint8_t> boxPairs =
        tonePairs(boxFilteredMips(tam), tam.size, tam.layers, tam.mipLevels);
    desc.format = VK_FORMAT_R8G8B8A8_UNORM;
    auto image = vk::Image::create(m.memory, desc);
    auto boxImage = vk::Image::create(m.memory, desc);
    auto stage = vk::makeStagingBuffer(m.memory, pairs);
    auto boxStage = vk::makeStagingBuffer(m.memory, boxPairs);
    for (const Error* e :
         {image ? nullptr : &image.error(), boxImage ? nullptr : &boxImage.error(),
          stage ? nullptr : &stage.error(), boxStage ? nullptr : &boxStage.error()})
        if (e)
            return *e;
    const auto regions = vk::packedRegions(desc, 4);
    auto r = m.submitOnce([&](VkCommandBuffer cmd) {
        for (auto [img, buf] : {std::pair{&*image, &*stage}, std::pair{&*boxImage, &*boxStage}})
            vk::recordImageUpload(*m.fn, cmd, buf->get(), *img, regions, VK_IMAGE_LAYOUT_UNDEFINED,
                                  VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                                  VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
                                  VK_ACCESS_2_SHADER_SAMPLED_READ_BIT);
    });
    if (!r)
        return r.error();
    m.tam = std::move(*image);
    m.boxTam = std::move(*boxImage);
    m.toneCount = tam.layers;
    m.tamMipLevels = tam.mipLevels;
    m.writeDescriptors();
    return {};
}

Result<TextureId> Renderer::uploadTexture(const TextureData& texture) {
    Impl& m = *impl_;
    return m.textures->upload(texture, [&m](const std::function<void(VkCommandBuffer)>& record) {
        return m.submitOnce(record);
    });
}

Result<void> Renderer::prepare(const Shading& shading, std::span<const Light> lights) {
    Impl& m = *impl_;
    if (m.toneCount == 0)
        return makeError("prepare: no TAM bound (call setTam first)");
    if (lights.size() > kMaxLights)
        return makeError("prepare: " + std::to_string(lights.size()) + " lights given; at most " +
                         std::to_string(kMaxLights) + " are supported");
    if (!std::all_of(lights.begin(), lights.end(), knownLightType))
        return makeError("prepare: a light has an unknown type");
    // Skinned variants only once a skinned mesh exists.
    const bool skinnedToo = m.anySkinnedMesh();
    for (bool skinned : {false, true}) {
        if (skinned && !skinnedToo)
            break;
        for (bool hasUvs : {true, false})
            for (bool hasTexture : {false, true}) {
                const ItemTraits traits{hasUvs, skinned, hasTexture};
                if (auto p = m.pipelineFor(chooseVariant(shading, lights, traits, m.tamMipLevels));
                    !p)
                    return p.error();
            }
        if (shading.outlineWidth > 0)
            if (auto p = m.outline(skinned); !p)
                return p.error();
        if (shading.depthPrepass)
            if (auto p = m.prepass(skinned); !p)
                return p.error();
    }
    return {};
}

Result<void> Renderer::draw(VkCommandBuffer cmd, const RenderTarget& target,
                            const FrameParams& frame, std::span<const DrawItem> items) {
    Impl& m = *impl_;
    if (m.toneCount == 0)
        return makeError("draw: no TAM bound (call setTam first)");
    if (target.color == VK_NULL_HANDLE || target.depth == VK_NULL_HANDLE ||
        target.extent.width == 0 || target.extent.height == 0)
        return makeError("draw: the render target needs colour and depth views and an extent");
    auto uniforms = packFrame(frame, m.toneCount, target.extent);
    if (!uniforms)
        return uniforms.error();

    // Everything that can fail happens before recording starts, so an error never leaves a
    // half-recorded pass in the caller's command buffer.
    std::vector<Impl::PreparedItem>& prepared = m.prepared;
    prepared.clear();
    uint32_t jointsUsed = 0; // this frame's palettes, packed one after the other
    for (const DrawItem& item : items) {
        if (item.mesh >= m.meshes.size())
            return makeError("draw: unknown mesh id " + std::to_string(item.mesh));
        if (item.texture != kNoTexture && !m.textures->contains(item.texture))
            return makeError("draw: unknown texture id " + std::to_string(item.texture));
        const GpuMesh& mesh = m.meshes[item.mesh];
        const bool skinned = mesh.jointCount > 0;
        if (auto palette = checkPalette(item, mesh.jointCount, jointsUsed, m.joints.capacity());
            !palette)
            return palette.error();
        const ItemTraits traits{mesh.hasUvs, skinned, item.texture != kNoTexture};
        const PipelineVariant variant =
            chooseVariant(frame.shading, frame.lights, traits, m.tamMipLevels);
        auto pipeline = m.pipelineFor(variant);
        if (!pipeline)
            return pipeline.error();
        auto push = packDraw(item, frame.shading.tiling);
        if (!push)
            return push.error();
        push->normalMatrix[7] = float(jointsUsed); // the palette's first joint (exact in float)
        jointsUsed += mesh.jointCount;
        Impl::PreparedItem p{*pipeline, VK_NULL_HANDLE, VK_NULL_HANDLE, VK_NULL_HANDLE, *push};
        if (frame.shading.outlineWidth > 0) {
            auto outline = m.outline(skinned);
            if (!outline)
                return outline.error();
            p.outline = *outline;
        }
        if (frame.shading.depthPrepass) {
            auto prepass = m.prepass(skinned);
            if (!prepass)
                return prepass.error();
            p.prepass = *prepass;
        }
        const TextureId texture =
            variant.surface == SurfaceTexture::Off ? kNoTexture : item.texture;
        p.textureSet = m.textures->set(texture);
        prepared.push_back(p);
    }

    const uint32_t slot = frame.frameIndex % m.desc.framesInFlight;
    std::memcpy(static_cast<uint8_t*>(m.uniforms.mapped()) + m.uniformStride * slot, &*uniforms,
                sizeof(FrameUniforms));
    m.uniforms.flush();
    if (jointsUsed > 0) {
        for (size_t i = 0; i < items.size(); ++i)
            if (!items[i].joints.empty())
                m.joints.write(slot, uint32_t(prepared[i].push.normalMatrix[7]), items[i].joints);
        m.joints.flush();
    }

    const vk::Dispatch& fn = *m.fn;
    VkRenderingAttachmentInfo color{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
    color.imageView = target.color;
    color.imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
    color.loadOp = target.clear ? VK_ATTACHMENT_LOAD_OP_CLEAR : VK_ATTACHMENT_LOAD_OP_LOAD;
    color.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
    std::memcpy(color.clearValue.color.float32, target.clearColor, sizeof target.clearColor);
    VkRenderingAttachmentInfo depth{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
    depth.imageView = target.depth;
    depth.imageLayout = VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL;
    depth.loadOp = target.clearDepth ? VK_ATTACHMENT_LOAD_OP_CLEAR : VK_ATTACHMENT_LOAD_OP_LOAD;
    depth.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
    depth.clearValue.depthStencil = {1.0f, 0};
    VkRenderingInfo rendering{VK_STRUCTURE_TYPE_RENDERING_INFO};
    rendering.renderArea = {{0, 0}, target.extent};
    rendering.layerCount = 1;
    rendering.colorAttachmentCount = 1;
    rendering.pColorAttachments = &color;
    rendering.pDepthAttachment = &depth;
    fn.vkCmdBeginRendering(cmd, &rendering);
    const VkViewport viewport{0, 0, float(target.extent.width), float(target.extent.height), 0, 1};
    const VkRect2D scissor{{0, 0}, target.extent};
    fn.vkCmdSetViewport(cmd, 0, 1, &viewport);
    fn.vkCmdSetScissor(cmd, 0, 1, &scissor);
    fn.vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, m.layout.get(), 0, 1,
                               &m.sets[slot], 0, nullptr);
    constexpr VkShaderStageFlags pushStages =
        VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT;
    auto drawMesh = [&](const DrawItem& item, const DrawPush& push) {
        fn.vkCmdPushConstants(cmd, m.layout.get(), pushStages, 0, sizeof push, &push);
        const GpuMesh& mesh = m.meshes[item.mesh];
        const std::array<VkBuffer, 2> vertexBuffers{mesh.vertices.get(), mesh.skin.get()};
        const std::array<VkDeviceSize, 2> offsets{0, 0};
        fn.vkCmdBindVertexBuffers(cmd, 0, mesh.jointCount > 0 ? 2u : 1u, vertexBuffers.data(),
                                  offsets.data());
        fn.vkCmdBindIndexBuffer(cmd, mesh.indices.get(), 0, VK_INDEX_TYPE_UINT32);
        fn.vkCmdDrawIndexed(cmd, mesh.indexCount, 1, 0, 0, 0);
    };
    VkPipeline bound = VK_NULL_HANDLE;
    auto bind = [&](VkPipeline pipeline) {
        if (pipeline != bound)
            fn.vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline);
        bound = pipeline;
    };
    if (frame.shading.depthPrepass)
        for (size_t i = 0; i < items.size(); ++i) {
            bind(prepared[i].prepass);
            drawMesh(items[i], prepared[i].push);
        }
    VkDescriptorSet boundTexture = VK_NULL_HANDLE;
    for (size_t i = 0; i < items.size(); ++i) {
        const Impl::PreparedItem& p = prepared[i];
        bind(p.pipeline);
        if (p.textureSet != boundTexture) {
            fn.vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, m.layout.get(), 1, 1,
                                       &p.textureSet, 0, nullptr);
            boundTexture = p.textureSet;
        }
        drawMesh(items[i], p.push);
    }
    // Outlines after the surfaces: the hulls' back faces only pass the depth test around
    // the silhouettes.
    if (frame.shading.outlineWidth > 0)
        for (size_t i = 0; i < items.size(); ++i) {
            bind(prepared[i].outline);
            drawMesh(items[i], prepared[i].push);
        }
    fn.vkCmdEndRendering(cmd);
    return {};
}

} // namespace hatch
