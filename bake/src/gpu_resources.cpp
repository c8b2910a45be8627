#include "gpu_resources.hpp"

#include "hatch/vk/layouts.hpp"

#include "bake_plan.hpp"

#include <hatch_spv/control_comp.h>
#include <hatch_spv/draw_comp.h>
#include <hatch_spv/expand_comp.h>
#include <hatch_spv/expand_h_comp.h>
#include <hatch_spv/expand_v_comp.h>
#include <hatch_spv/pyramid_small_comp.h>
#include <hatch_spv/reduce_comp.h>
#include <hatch_spv/reduce_h_comp.h>
#include <hatch_spv/reduce_v_comp.h>
#include <hatch_spv/score_comp.h>
#include <hatch_spv/select_comp.h>
#include <hatch_spv/small_mips_comp.h>
#include <hatch_spv/snapshot_comp.h>

#include <algorithm>
#include <cstring>
#include <vector>

namespace hatch::bake::detail {

namespace {

/// Bindings 7, 8 and 13…16 are texel buffers (see bake_bindings.glsl), the rest storage
/// buffers.
bool isTexelBinding(uint32_t binding) {
    return binding == 7 || binding == 8 || binding >= 13;
}

VkDescriptorType descriptorType(uint32_t binding) {
    return isTexelBinding(binding) ? VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER
                                   : VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
}

} // namespace

Result<GpuContext> GpuContext::create(const DeviceHandles& handles) {
    auto dispatch = vk::loadDispatch(handles);
    if (!dispatch)
        return dispatch.error();
    GpuContext ctx;
    ctx.fn = std::make_unique<vk::Dispatch>(*dispatch);
    ctx.device = {handles.device, ctx.fn.get(), handles.allocator};
    auto job = loadJobDispatch(*ctx.fn, handles.device);
    if (!job)
        return job.error();
    ctx.job = std::make_unique<JobDispatch>(*job);
    ctx.memory.device = ctx.device;
    ctx.fn->vkGetPhysicalDeviceMemoryProperties(handles.physicalDevice, &ctx.memory.memory);
    VkPhysicalDeviceFeatures2 features{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2};
    ctx.fn->vkGetPhysicalDeviceFeatures2(handles.physicalDevice, &features);
    if (!features.features.shaderInt64)
        return makeError("the GPU baker needs shaderInt64, which this device lacks");
    VkPhysicalDeviceVulkan13Properties props13{
        VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_PROPERTIES};
    VkPhysicalDeviceSubgroupProperties subgroup{
        VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_SUBGROUP_PROPERTIES};
    subgroup.pNext = &props13;
    VkPhysicalDeviceProperties2 props{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2};
    props.pNext = &subgroup;
    ctx.fn->vkGetPhysicalDeviceProperties2(handles.physicalDevice, &props);
    if ((subgroup.supportedOperations & VK_SUBGROUP_FEATURE_ARITHMETIC_BIT) == 0 ||
        (subgroup.supportedStages & VK_SHADER_STAGE_COMPUTE_BIT) == 0)
        return makeError("the GPU baker needs subgroup arithmetic in compute shaders");
    ctx.maxSubgroupSize =
        std::clamp(std::max(props13.maxSubgroupSize, subgroup.subgroupSize), 1u, 64u);
    ctx.deviceName = props.properties.deviceName;
    ctx.maxTexelBufferElements = props.properties.limits.maxTexelBufferElements;
    // A CPU device pays a fixed cost per workgroup: give each invocation several texels.
    ctx.itemsPerInvocation =
        props.properties.deviceType == VK_PHYSICAL_DEVICE_TYPE_CPU ? kCpuItemsPerInvocation : 1;
    uint32_t familyCount = 0;
    ctx.fn->vkGetPhysicalDeviceQueueFamilyProperties(handles.physicalDevice, &familyCount, nullptr);
    std::vector<VkQueueFamilyProperties> families(familyCount);
    ctx.fn->vkGetPhysicalDeviceQueueFamilyProperties(handles.physicalDevice, &familyCount,
                                                     families.data());
    if (handles.queueFamily < familyCount && families[handles.queueFamily].timestampValidBits > 0)
        ctx.timestampPeriodNs = props.properties.limits.timestampPeriod;
    ctx.queue = handles.queue;
    ctx.queueFamily = handles.queueFamily;
    return ctx;
}

Result<GpuPipelines> GpuPipelines::create(const GpuContext& ctx) {
    const vk::DeviceRef& d = ctx.device;
    GpuPipelines p;
    std::array<VkDescriptorSetLayoutBinding, kBindingCount> bindings{};
    for (uint32_t i = 0; i < kBindingCount; ++i) {
        bindings[i].binding = i;
        bindings[i].descriptorType = descriptorType(i);
        bindings[i].descriptorCount = 1;
        bindings[i].stageFlags = VK_SHADER_STAGE_COMPUTE_BIT;
    }
    auto setLayout = vk::createSetLayout(d, bindings);
    if (!setLayout)
        return setLayout.error();
    p.setLayout = std::move(*setLayout);
    VkPushConstantRange push{VK_SHADER_STAGE_COMPUTE_BIT, 0, 2 * sizeof(uint32_t)};
    auto layout = vk::createPipelineLayout(d, p.setLayout.get(), push);
    if (!layout)
        return layout.error();
    p.layout = std::move(*layout);

    struct Entry {
        vk::ComputePipeline* target;
        std::span<const uint32_t> code;
        const char* name;
    };
    const Entry entries[] = {
        {&p.control, hatch_spv_control_comp, "control.comp"},
        {&p.snapshot, hatch_spv_snapshot_comp, "snapshot.comp"},
        {&p.smallMips, hatch_spv_small_mips_comp, "small_mips.comp"},
        {&p.reduceH, hatch_spv_reduce_h_comp, "reduce_h.comp"},
        {&p.reduceV, hatch_spv_reduce_v_comp, "reduce_v.comp"},
        {&p.reduce, hatch_spv_reduce_comp, "reduce.comp"},
        {&p.pyramidSmall, hatch_spv_pyramid_small_comp, "pyramid_small.comp"},
        {&p.expand, hatch_spv_expand_comp, "expand.comp"},
        {&p.expandH, hatch_spv_expand_h_comp, "expand_h.comp"},
        {&p.expandV, hatch_spv_expand_v_comp, "expand_v.comp"},
        {&p.score, hatch_spv_score_comp, "score.comp"},
        {&p.select, hatch_spv_select_comp, "select.comp"},
        {&p.draw, hatch_spv_draw_comp, "draw.comp"},
    };
    for (const Entry& e : entries) {
        auto pipeline = vk::ComputePipeline::create(d, p.layout.get(), e.code, e.name);
        if (!pipeline)
            return pipeline.error();
        *e.target = std::move(*pipeline);
    }
    return p;
}

namespace {

constexpr VkBufferUsageFlags kStorage =
    VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_UNIFORM_TEXEL_BUFFER_BIT |
    VK_BUFFER_USAGE_TRANSFER_SRC_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT;

template <class T> Result<vk::Buffer> uploadBuffer(const GpuContext& ctx, std::span<const T> data) {
    auto b = vk::Buffer::create(ctx.memory, std::max<VkDeviceSize>(data.size_bytes(), 16), kStorage,
                                vk::MemoryUse::Upload);
    if (!b)
        return b.error();
    std::memcpy(b->mapped(), data.data(), data.size_bytes());
    b->flush();
    return b;
}

void copy(const GpuContext& ctx, VkCommandBuffer cmd, const vk::Buffer& src, VkDeviceSize srcOffset,
          const vk::Buffer& dst, VkDeviceSize dstOffset, VkDeviceSize size) {
    if (size == 0)
        return;
    VkBufferCopy region{srcOffset, dstOffset, size};
    ctx.fn->vkCmdCopyBuffer(cmd, src.get(), dst.get(), 1, &region);
}

} // namespace

Result<GpuBakeBuffers> GpuBakeBuffers::create(const GpuContext& ctx, const GpuPipelines& pl,
                                              const TamSpec& spec, const TamTables& tables,
                                              std::span<const uvec4> dispatchTemplates) {
    GpuBakeBuffers b;
    LevelLayout layout{};
    uint32_t images = 0, pyramid = 0;
    for (uint32_t l = 0; l < spec.levelCount; ++l) {
        const uint32_t sizeLog = log2u(levelSize(spec, l));
        const uint32_t n = 1u << (2 * sizeLog);
        layout.sizeLog[l] = sizeLog;
        layout.imageOffset[l] = images;
        images += n;
        const uint32_t depth = pyramidDepth(sizeLog);
        for (uint32_t k = 0; k <= depth; ++k) {
            layout.reduceOffset[l * kPyramidSlots + k] = pyramid;
            pyramid += n >> (2 * k);
        }
        for (uint32_t k = 0; k < depth; ++k) {
            layout.expandOffset[l * kPyramidSlots + k] = pyramid;
            pyramid += n >> (2 * k);
        }
        layout.tmpOffset[l] = pyramid;
        pyramid += n / 2;
    }
    b.cellCount = spec.toneCount * spec.levelCount;
    b.strokeCapacity = 1u << 18;
    const uint32_t candidateCapacity = std::max(spec.candidates, spec.candidatesDark);

    // The control block's static part.
    BakeControl& c = b.controlInit;
    c.cellCount = b.cellCount;
    c.levelCount = spec.levelCount;
    c.toneCount = spec.toneCount;
    c.strokeLimit = b.strokeCapacity - 1;
    c.dispatchCount = static_cast<uint32_t>(dispatchTemplates.size());
    c.texelWords = images / 4;
    const Tam shape = makeEmptyTam(spec);
    if (shape.mipCount > HATCH_MAX_MIPS || dispatchTemplates.size() > HATCH_MAX_DISPATCHES)
        return makeError("the GPU baker cannot hold this spec's mips or passes");
    for (uint32_t m = 0; m < shape.mipCount; ++m)
        c.mipByteOffset[m] = static_cast<uint32_t>(shape.mipOffset(m));
    std::copy(dispatchTemplates.begin(), dispatchTemplates.end(), c.templates);
    b.texelBytes = static_cast<uint32_t>(shape.texels.size());

    std::vector<CellParams> cells;
    for (uint32_t tone = 0; tone < spec.toneCount; ++tone)
        for (uint32_t level = 0; level < spec.levelCount; ++level)
            cells.push_back(makeCellParams(spec, tone, level));

    auto make = [&](vk::Buffer& out, VkDeviceSize size, VkBufferUsageFlags extra) -> Result<void> {
        auto buf = vk::Buffer::create(ctx.memory, size, kStorage | extra, vk::MemoryUse::Device);
        if (!buf)
            return buf.error();
        out = std::move(*buf);
        return {};
    };
    for (auto r : {make(b.params, sizeof(CellParams), 0), make(b.state, sizeof(CellState), 0),
                   make(b.images, VkDeviceSize(images) * 4, 0),
                   make(b.pyramid, VkDeviceSize(pyramid) * 4, 0),
                   make(b.scores, VkDeviceSize(candidateCapacity) * sizeof(CandidateScore), 0),
                   make(b.strokes, VkDeviceSize(b.strokeCapacity) * 16, 0),
                   make(b.control, sizeof(BakeControl), VK_BUFFER_USAGE_INDIRECT_BUFFER_BIT),
                   make(b.cellResults, VkDeviceSize(b.cellCount) * 16, 0),
                   make(b.texels, (VkDeviceSize(b.texelBytes) + 3) / 4 * 4, 0)})
        if (!r)
            return r.error();
    auto layoutBuf = uploadBuffer(ctx, std::span<const LevelLayout>(&layout, 1));
    auto trig = uploadBuffer(ctx, std::span<const int32_t>(tables.trig));
    auto profile = uploadBuffer(ctx, std::span<const uint32_t>(tables.profile));
    auto cellTable = uploadBuffer(ctx, std::span<const CellParams>(cells));
    if (!layoutBuf || !trig || !profile || !cellTable)
        return makeError("could not upload the bake tables");
    b.layout = std::move(*layoutBuf);
    b.trig = std::move(*trig);
    b.profile = std::move(*profile);
    b.cellTable = std::move(*cellTable);

    const vk::DeviceRef& d = ctx.device;
    if (pyramid > ctx.maxTexelBufferElements || images > ctx.maxTexelBufferElements)
        return makeError("the device's texel buffers are too small for a " +
                         std::to_string(spec.finestSize) + " px bake");
    struct View {
        JobBufferView* out;
        const vk::Buffer* buffer;
        VkFormat format;
    };
    for (const View& v : {View{&b.trigView, &b.trig, VK_FORMAT_R32_SINT},
                          View{&b.profileView, &b.profile, VK_FORMAT_R32_UINT},
                          View{&b.imagesView, &b.images, VK_FORMAT_R32_UINT},
                          View{&b.pyramidView, &b.pyramid, VK_FORMAT_R32_UINT},
                          View{&b.paramsView, &b.params, VK_FORMAT_R32_UINT},
                          View{&b.stateView, &b.state, VK_FORMAT_R32_UINT}}) {
        auto view = createTexelView(d, *ctx.job, v.buffer->get(), v.format);
        if (!view)
            return view.error();
        *v.out = std::move(*view);
    }
    const VkDescriptorPoolSize poolSizes[2] = {
        {VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, kBindingCount - 6},
        {VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER, 6}};
    VkDescriptorPoolCreateInfo poolInfo{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
    poolInfo.maxSets = 1;
    poolInfo.poolSizeCount = 2;
    poolInfo.pPoolSizes = poolSizes;
    VkDescriptorPool pool = VK_NULL_HANDLE;
    if (VkResult r = d.fn->vkCreateDescriptorPool(d.device, &poolInfo, d.allocator, &pool);
        r != VK_SUCCESS)
        return vk::vkError("vkCreateDescriptorPool", r);
    b.pool = vk::Unique<VkDescriptorPool>(d, pool);
    VkDescriptorSetLayout setLayout = pl.setLayout.get();
    VkDescriptorSetAllocateInfo alloc{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
    alloc.descriptorPool = pool;
    alloc.descriptorSetCount = 1;
    alloc.pSetLayouts = &setLayout;
    if (VkResult r = d.fn->vkAllocateDescriptorSets(d.device, &alloc, &b.set); r != VK_SUCCESS)
        return vk::vkError("vkAllocateDescriptorSets", r);
    const vk::Buffer* bound[kBindingCount] = {
        &b.params,  &b.state, &b.images, &b.pyramid,   &b.layout,  &b.scores,
        &b.strokes, nullptr,  nullptr,   &b.cellTable, &b.control, &b.cellResults,
        &b.texels,  nullptr,  nullptr,   nullptr,      nullptr};
    const VkBufferView views[kBindingCount] = {{},
                                               {},
                                               {},
                                               {},
                                               {},
                                               {},
                                               {},
                                               b.trigView.get(),
                                               b.profileView.get(),
                                               {},
                                               {},
                                               {},
                                               {},
                                               b.imagesView.get(),
                                               b.pyramidView.get(),
                                               b.paramsView.get(),
                                               b.stateView.get()};
    std::array<VkDescriptorBufferInfo, kBindingCount> infos{};
    std::array<VkWriteDescriptorSet, kBindingCount> writes{};
    for (uint32_t i = 0; i < kBindingCount; ++i) {
        writes[i] = {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
        writes[i].dstSet = b.set;
        writes[i].dstBinding = i;
        writes[i].descriptorCount = 1;
        writes[i].descriptorType = descriptorType(i);
        if (isTexelBinding(i)) {
            writes[i].pTexelBufferView = &views[i];
        } else {
            infos[i] = {bound[i]->get(), 0, VK_WHOLE_SIZE};
            writes[i].pBufferInfo = &infos[i];
        }
    }
    d.fn->vkUpdateDescriptorSets(d.device, kBindingCount, writes.data(), 0, nullptr);
    return b;
}

void GpuBakeBuffers::recordClear(const GpuContext& ctx, VkCommandBuffer cmd) const {
    const vk::Dispatch& fn = *ctx.fn;
    fn.vkCmdFillBuffer(cmd, state.get(), 0, VK_WHOLE_SIZE, 0);
    fn.vkCmdFillBuffer(cmd, images.get(), 0, VK_WHOLE_SIZE, 0);
    fn.vkCmdFillBuffer(cmd, pyramid.get(), 0, VK_WHOLE_SIZE, 0);
    fn.vkCmdFillBuffer(cmd, scores.get(), 0, VK_WHOLE_SIZE, 0);
    fn.vkCmdFillBuffer(cmd, params.get(), 0, VK_WHOLE_SIZE, 0);
    fn.vkCmdFillBuffer(cmd, cellResults.get(), 0, VK_WHOLE_SIZE, 0);
    fn.vkCmdFillBuffer(cmd, texels.get(), 0, VK_WHOLE_SIZE, 0xffffffffu); // white paper
    ctx.job->vkCmdUpdateBuffer(cmd, control.get(), 0, sizeof(BakeControl), &controlInit);
    vk::computeBarrier(fn, cmd);
}

void GpuBakeBuffers::recordStatusCopy(const GpuContext& ctx, VkCommandBuffer cmd,
                                      const vk::Buffer& dst, VkDeviceSize offset) const {
    copy(ctx, cmd, control, 0, dst, offset + offsetof(BakeStatus, control), sizeof(BakeControl));
    copy(ctx, cmd, state, 0, dst, offset + offsetof(BakeStatus, state), sizeof(CellState));
}

} // namespace hatch::bake::detail
