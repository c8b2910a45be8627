#include "render/pipeline.hpp"

#include <hatch_spv/depth_cutout_frag.h>
#include <hatch_spv/depth_cutout_skinned_vert.h>
#include <hatch_spv/depth_cutout_vert.h>
#include <hatch_spv/depth_skinned_vert.h>
#include <hatch_spv/depth_vert.h>
#include <hatch_spv/hatch_colors_frag.h>
#include <hatch_spv/hatch_colors_vert.h>
#include <hatch_spv/hatch_field_colors_vert.h>
#include <hatch_spv/hatch_field_skinned_colors_vert.h>
#include <hatch_spv/hatch_field_skinned_vert.h>
#include <hatch_spv/hatch_field_vert.h>
#include <hatch_spv/hatch_frag.h>
#include <hatch_spv/hatch_skinned_colors_vert.h>
#include <hatch_spv/hatch_skinned_vert.h>
#include <hatch_spv/hatch_vert.h>
#include <hatch_spv/hatch_weights_colors_frag.h>
#include <hatch_spv/hatch_weights_colors_vert.h>
#include <hatch_spv/hatch_weights_field_colors_vert.h>
#include <hatch_spv/hatch_weights_field_skinned_colors_vert.h>
#include <hatch_spv/hatch_weights_field_skinned_vert.h>
#include <hatch_spv/hatch_weights_field_vert.h>
#include <hatch_spv/hatch_weights_frag.h>
#include <hatch_spv/hatch_weights_skinned_colors_vert.h>
#include <hatch_spv/hatch_weights_skinned_vert.h>
#include <hatch_spv/hatch_weights_vert.h>
#include <hatch_spv/outline_frag.h>
#include <hatch_spv/outline_skinned_vert.h>
#include <hatch_spv/outline_vert.h>

#include <array>
#include <cstddef>
#include <vector>

namespace hatch::detail {

namespace {

Result<vk::Unique<VkShaderModule>> module(const vk::DeviceRef& d, std::span<const uint32_t> code,
                                          const char* name) {
    VkShaderModuleCreateInfo info{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
    info.codeSize = code.size_bytes();
    info.pCode = code.data();
    VkShaderModule m = VK_NULL_HANDLE;
    if (VkResult r = d.fn->vkCreateShaderModule(d.device, &info, d.allocator, &m); r != VK_SUCCESS)
        return vk::vkError(name, r);
    return vk::Unique<VkShaderModule>(d, m);
}

/// What differs between the renderer's pipelines.
struct PipelineShape {
    VkShaderModule vert = VK_NULL_HANDLE;
    VkShaderModule frag = VK_NULL_HANDLE;
    const VkSpecializationInfo* specialization = nullptr;
    /// The Vertex attributes read, a bit per location: position 1, normal 2, uv 4.
    uint32_t attributes = 7;
    bool skinned = false; ///< joints and weights from binding 1
    bool field = false;   ///< lapped patch coordinates from binding 2
    bool colors = false;  ///< per-vertex colours from binding 3
    bool colorWrite = true;
    const char* name = "";
};

Result<vk::Unique<VkPipeline>> createPipeline(const vk::DeviceRef& d, VkPipelineLayout layout,
                                              const RendererDesc& desc,
                                              const PipelineShape& shape) {
    std::array<VkPipelineShaderStageCreateInfo, 2> stages{}; // no fragment stage: depth only
    for (auto& s : stages) {
        s.sType = VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO;
        s.pName = "main";
        s.pSpecializationInfo = shape.specialization;
    }
    stages[0].stage = VK_SHADER_STAGE_VERTEX_BIT;
    stages[0].module = shape.vert;
    stages[1].stage = VK_SHADER_STAGE_FRAGMENT_BIT;
    stages[1].module = shape.frag;

    std::vector<VkVertexInputBindingDescription> bindings{
        {0, sizeof(Vertex), VK_VERTEX_INPUT_RATE_VERTEX}};
    if (shape.skinned)
        bindings.push_back({1, sizeof(VertexSkin), VK_VERTEX_INPUT_RATE_VERTEX});
    if (shape.field)
        bindings.push_back({2, sizeof(VertexPatchCoords), VK_VERTEX_INPUT_RATE_VERTEX});
    if (shape.colors)
        bindings.push_back({3, sizeof(VertexColor), VK_VERTEX_INPUT_RATE_VERTEX});
    // The tangent stays in the vertex layout for normal-mapped surfaces; no shader reads it
    // yet, so it is not bound as an attribute.
    const std::array<VkVertexInputAttributeDescription, 3> vertexAttributes{{
        {0, 0, VK_FORMAT_R32G32B32_SFLOAT, uint32_t(offsetof(Vertex, position))},
        {1, 0, VK_FORMAT_R32G32B32_SFLOAT, uint32_t(offsetof(Vertex, normal))},
        {2, 0, VK_FORMAT_R32G32_SFLOAT, uint32_t(offsetof(Vertex, uv))},
    }};
    std::vector<VkVertexInputAttributeDescription> attributes;
    for (const VkVertexInputAttributeDescription& a : vertexAttributes)
        if (shape.attributes & (1u << a.location))
            attributes.push_back(a);
    if (shape.skinned) {
        attributes.push_back(
            {3, 1, VK_FORMAT_R16G16B16A16_UINT, uint32_t(offsetof(VertexSkin, joints))});
        attributes.push_back(
            {4, 1, VK_FORMAT_R32G32B32A32_SFLOAT, uint32_t(offsetof(VertexSkin, weights))});
    }
    if (shape.field) {
        attributes.push_back(
            {5, 2, VK_FORMAT_R32G32B32A32_SFLOAT, uint32_t(offsetof(VertexPatchCoords, coords))});
        attributes.push_back(
            {6, 2, VK_FORMAT_R32G32_SFLOAT, uint32_t(offsetof(VertexPatchCoords, weights))});
    }
    if (shape.colors)
        attributes.push_back({7, 3, VK_FORMAT_R8G8B8A8_UNORM, 0});
    VkPipelineVertexInputStateCreateInfo vertexInput{
        VK_STRUCTURE_TYPE_PIPELINE_VERTEX_INPUT_STATE_CREATE_INFO};
    vertexInput.vertexBindingDescriptionCount = uint32_t(bindings.size());
    vertexInput.pVertexBindingDescriptions = bindings.data();
    vertexInput.vertexAttributeDescriptionCount = uint32_t(attributes.size());
    vertexInput.pVertexAttributeDescriptions = attributes.data();
    VkPipelineInputAssemblyStateCreateInfo assembly{
        VK_STRUCTURE_TYPE_PIPELINE_INPUT_ASSEMBLY_STATE_CREATE_INFO};
    assembly.topology = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;
    VkPipelineViewportStateCreateInfo viewport{
        VK_STRUCTURE_TYPE_PIPELINE_VIEWPORT_STATE_CREATE_INFO};
    viewport.viewportCount = 1;
    viewport.scissorCount = 1;
    VkPipelineRasterizationStateCreateInfo raster{
        VK_STRUCTURE_TYPE_PIPELINE_RASTERIZATION_STATE_CREATE_INFO};
    raster.polygonMode = VK_POLYGON_MODE_FILL;
    raster.cullMode = VK_CULL_MODE_BACK_BIT; // dynamic
    raster.frontFace = VK_FRONT_FACE_COUNTER_CLOCKWISE;
    raster.lineWidth = 1.0f;
    VkPipelineMultisampleStateCreateInfo multisample{
        VK_STRUCTURE_TYPE_PIPELINE_MULTISAMPLE_STATE_CREATE_INFO};
    multisample.rasterizationSamples = desc.samples;
    VkPipelineDepthStencilStateCreateInfo depth{
        VK_STRUCTURE_TYPE_PIPELINE_DEPTH_STENCIL_STATE_CREATE_INFO};
    depth.depthTestEnable = VK_TRUE;
    depth.depthWriteEnable = VK_TRUE;          // dynamic
    depth.depthCompareOp = VK_COMPARE_OP_LESS; // dynamic
    VkPipelineColorBlendAttachmentState blendAttachment{};
    if (shape.colorWrite)
        blendAttachment.colorWriteMask = VK_COLOR_COMPONENT_R_BIT | VK_COLOR_COMPONENT_G_BIT |
                                         VK_COLOR_COMPONENT_B_BIT | VK_COLOR_COMPONENT_A_BIT;
    VkPipelineColorBlendStateCreateInfo blend{
        VK_STRUCTURE_TYPE_PIPELINE_COLOR_BLEND_STATE_CREATE_INFO};
    blend.attachmentCount = 1;
    blend.pAttachments = &blendAttachment;
    const std::array<VkDynamicState, 5> dynamicStates{
        VK_DYNAMIC_STATE_VIEWPORT, VK_DYNAMIC_STATE_SCISSOR, VK_DYNAMIC_STATE_DEPTH_COMPARE_OP,
        VK_DYNAMIC_STATE_DEPTH_WRITE_ENABLE, VK_DYNAMIC_STATE_CULL_MODE};
    VkPipelineDynamicStateCreateInfo dynamic{VK_STRUCTURE_TYPE_PIPELINE_DYNAMIC_STATE_CREATE_INFO};
    dynamic.dynamicStateCount = uint32_t(dynamicStates.size());
    dynamic.pDynamicStates = dynamicStates.data();
    VkPipelineRenderingCreateInfo rendering{VK_STRUCTURE_TYPE_PIPELINE_RENDERING_CREATE_INFO};
    rendering.colorAttachmentCount = 1;
    rendering.pColorAttachmentFormats = &desc.colorFormat;
    rendering.depthAttachmentFormat = desc.depthFormat;

    VkGraphicsPipelineCreateInfo info{VK_STRUCTURE_TYPE_GRAPHICS_PIPELINE_CREATE_INFO};
    if (desc.renderPass != VK_NULL_HANDLE) {
        info.renderPass = desc.renderPass;
        info.subpass = desc.subpass;
    } else {
        info.pNext = &rendering;
    }
    info.stageCount = shape.frag == VK_NULL_HANDLE ? 1u : uint32_t(stages.size());
    info.pStages = stages.data();
    info.pVertexInputState = &vertexInput;
    info.pInputAssemblyState = &assembly;
    info.pViewportState = &viewport;
    info.pRasterizationState = &raster;
    info.pMultisampleState = &multisample;
    info.pDepthStencilState = &depth;
    info.pColorBlendState = &blend;
    info.pDynamicState = &dynamic;
    info.layout = layout;
    VkPipeline pipeline = VK_NULL_HANDLE;
    if (VkResult r = d.fn->vkCreateGraphicsPipelines(d.device, desc.pipelineCache, 1, &info,
                                                     d.allocator, &pipeline);
        r != VK_SUCCESS)
        return vk::vkError(shape.name, r);
    return vk::Unique<VkPipeline>(d, pipeline);
}

} // namespace

Result<RenderShaders> RenderShaders::create(const vk::DeviceRef& d) {
    struct Source {
        std::span<const uint32_t> code;
        const char* name;
        vk::Unique<VkShaderModule> RenderShaders::*slot;
    };
    const std::array<Source, 28> sources{{
        {hatch_spv_hatch_colors_vert, "vkCreateShaderModule hatch_colors.vert",
         &RenderShaders::hatchColorsVert},
        {hatch_spv_hatch_skinned_colors_vert, "vkCreateShaderModule hatch_skinned_colors.vert",
         &RenderShaders::hatchSkinnedColorsVert},
        {hatch_spv_hatch_field_colors_vert, "vkCreateShaderModule hatch_field_colors.vert",
         &RenderShaders::hatchFieldColorsVert},
        {hatch_spv_hatch_field_skinned_colors_vert,
         "vkCreateShaderModule hatch_field_skinned_colors.vert",
         &RenderShaders::hatchFieldSkinnedColorsVert},
        {hatch_spv_hatch_weights_colors_vert, "vkCreateShaderModule hatch_weights_colors.vert",
         &RenderShaders::weightsColorsVert},
        {hatch_spv_hatch_weights_skinned_colors_vert,
         "vkCreateShaderModule hatch_weights_skinned_colors.vert",
         &RenderShaders::weightsSkinnedColorsVert},
        {hatch_spv_hatch_weights_field_colors_vert,
         "vkCreateShaderModule hatch_weights_field_colors.vert",
         &RenderShaders::weightsFieldColorsVert},
        {hatch_spv_hatch_weights_field_skinned_colors_vert,
         "vkCreateShaderModule hatch_weights_field_skinned_colors.vert",
         &RenderShaders::weightsFieldSkinnedColorsVert},
        {hatch_spv_hatch_colors_frag, "vkCreateShaderModule hatch_colors.frag",
         &RenderShaders::hatchColorsFrag},
        {hatch_spv_hatch_weights_colors_frag, "vkCreateShaderModule hatch_weights_colors.frag",
         &RenderShaders::weightsColorsFrag},
        {hatch_spv_hatch_field_vert, "vkCreateShaderModule hatch_field.vert",
         &RenderShaders::hatchFieldVert},
        {hatch_spv_hatch_field_skinned_vert, "vkCreateShaderModule hatch_field_skinned.vert",
         &RenderShaders::hatchFieldSkinnedVert},
        {hatch_spv_hatch_weights_field_vert, "vkCreateShaderModule hatch_weights_field.vert",
         &RenderShaders::weightsFieldVert},
        {hatch_spv_hatch_weights_field_skinned_vert,
         "vkCreateShaderModule hatch_weights_field_skinned.vert",
         &RenderShaders::weightsFieldSkinnedVert},
        {hatch_spv_hatch_vert, "vkCreateShaderModule hatch.vert", &RenderShaders::hatchVert},
        {hatch_spv_hatch_skinned_vert, "vkCreateShaderModule hatch_skinned.vert",
         &RenderShaders::hatchSkinnedVert},
        {hatch_spv_hatch_frag, "vkCreateShaderModule hatch.frag", &RenderShaders::hatchFrag},
        {hatch_spv_hatch_weights_vert, "vkCreateShaderModule hatch_weights.vert",
         &RenderShaders::weightsVert},
        {hatch_spv_hatch_weights_skinned_vert, "vkCreateShaderModule hatch_weights_skinned.vert",
         &RenderShaders::weightsSkinnedVert},
        {hatch_spv_hatch_weights_frag, "vkCreateShaderModule hatch_weights.frag",
         &RenderShaders::weightsFrag},
        {hatch_spv_outline_vert, "vkCreateShaderModule outline.vert", &RenderShaders::outlineVert},
        {hatch_spv_outline_skinned_vert, "vkCreateShaderModule outline_skinned.vert",
         &RenderShaders::outlineSkinnedVert},
        {hatch_spv_outline_frag, "vkCreateShaderModule outline.frag", &RenderShaders::outlineFrag},
        {hatch_spv_depth_vert, "vkCreateShaderModule depth.vert", &RenderShaders::depthVert},
        {hatch_spv_depth_skinned_vert, "vkCreateShaderModule depth_skinned.vert",
         &RenderShaders::depthSkinnedVert},
        {hatch_spv_depth_cutout_vert, "vkCreateShaderModule depth_cutout.vert",
         &RenderShaders::depthCutoutVert},
        {hatch_spv_depth_cutout_skinned_vert, "vkCreateShaderModule depth_cutout_skinned.vert",
         &RenderShaders::depthCutoutSkinnedVert},
        {hatch_spv_depth_cutout_frag, "vkCreateShaderModule depth_cutout.frag",
         &RenderShaders::depthCutoutFrag},
    }};
    RenderShaders shaders;
    for (const Source& source : sources) {
        auto created = module(d, source.code, source.name);
        if (!created)
            return created.error();
        shaders.*source.slot = std::move(*created);
    }
    return shaders;
}

Result<vk::Unique<VkPipeline>>
createHatchPipeline(const vk::DeviceRef& d, const RenderShaders& shaders, VkPipelineLayout layout,
                    const RendererDesc& desc, const PipelineVariant& variant) {
    const SpecializationValues values = specializationValues(variant);
    const std::array<VkSpecializationMapEntry, 12> entries{{
        {0, uint32_t(offsetof(SpecializationValues, path)), sizeof(uint32_t)},
        {1, uint32_t(offsetof(SpecializationValues, boxBlend)), sizeof(VkBool32)},
        {2, uint32_t(offsetof(SpecializationValues, triplanar)), sizeof(VkBool32)},
        {3, uint32_t(offsetof(SpecializationValues, surface)), sizeof(uint32_t)},
        {4, uint32_t(offsetof(SpecializationValues, lodBias)), sizeof(VkBool32)},
        {5, uint32_t(offsetof(SpecializationValues, directionalLights)), sizeof(uint32_t)},
        {6, uint32_t(offsetof(SpecializationValues, pointLights)), sizeof(uint32_t)},
        {7, uint32_t(offsetof(SpecializationValues, spotLights)), sizeof(uint32_t)},
        {8, uint32_t(offsetof(SpecializationValues, specular)), sizeof(VkBool32)},
        {9, uint32_t(offsetof(SpecializationValues, lightColors)), sizeof(VkBool32)},
        {10, uint32_t(offsetof(SpecializationValues, field)), sizeof(VkBool32)},
        {11, uint32_t(offsetof(SpecializationValues, cutout)), sizeof(VkBool32)},
    }};
    const VkSpecializationInfo specialization{uint32_t(entries.size()), entries.data(),
                                              sizeof values, &values};
    using Module = vk::Unique<VkShaderModule> RenderShaders::*;
    // [weights][field][skinned][colours]
    constexpr std::array<Module, 16> vertexShaders{&RenderShaders::hatchVert,
                                                   &RenderShaders::hatchColorsVert,
                                                   &RenderShaders::hatchSkinnedVert,
                                                   &RenderShaders::hatchSkinnedColorsVert,
                                                   &RenderShaders::hatchFieldVert,
                                                   &RenderShaders::hatchFieldColorsVert,
                                                   &RenderShaders::hatchFieldSkinnedVert,
                                                   &RenderShaders::hatchFieldSkinnedColorsVert,
                                                   &RenderShaders::weightsVert,
                                                   &RenderShaders::weightsColorsVert,
                                                   &RenderShaders::weightsSkinnedVert,
                                                   &RenderShaders::weightsSkinnedColorsVert,
                                                   &RenderShaders::weightsFieldVert,
                                                   &RenderShaders::weightsFieldColorsVert,
                                                   &RenderShaders::weightsFieldSkinnedVert,
                                                   &RenderShaders::weightsFieldSkinnedColorsVert};
    constexpr std::array<Module, 4> fragmentShaders{
        // [weights][colours]
        &RenderShaders::hatchFrag, &RenderShaders::hatchColorsFrag, &RenderShaders::weightsFrag,
        &RenderShaders::weightsColorsFrag};
    PipelineShape shape;
    const size_t weights = variant.path == ShadingPath::PerVertex ? 1 : 0;
    const size_t colors = variant.vertexColors ? 1 : 0;
    shape.vert = (shaders.*vertexShaders[weights * 8 + size_t(variant.field) * 4 +
                                         size_t(variant.skinned) * 2 + colors])
                     .get();
    shape.frag = (shaders.*fragmentShaders[weights * 2 + colors]).get();
    shape.skinned = variant.skinned;
    shape.field = variant.field;
    shape.colors = variant.vertexColors;
    shape.specialization = &specialization;
    shape.name = "vkCreateGraphicsPipelines (hatch)";
    return createPipeline(d, layout, desc, shape);
}

Result<vk::Unique<VkPipeline>> createDepthPrepassPipeline(const vk::DeviceRef& d,
                                                          const RenderShaders& shaders,
                                                          VkPipelineLayout layout,
                                                          const RendererDesc& desc, bool skinned,
                                                          bool cutout) {
    PipelineShape shape;
    if (cutout) { // the UVs too, and a fragment shader that discards what the cutout cuts
        shape.vert = skinned ? shaders.depthCutoutSkinnedVert.get() : shaders.depthCutoutVert.get();
        shape.frag = shaders.depthCutoutFrag.get();
        shape.attributes = 1 | 4; // position, uv
    } else {
        shape.vert = skinned ? shaders.depthSkinnedVert.get() : shaders.depthVert.get();
        shape.attributes = 1; // position
    }
    shape.skinned = skinned;
    shape.colorWrite = false;
    shape.name = "vkCreateGraphicsPipelines (depth prepass)";
    return createPipeline(d, layout, desc, shape);
}

Result<vk::Unique<VkPipeline>>
createOutlinePipeline(const vk::DeviceRef& d, const RenderShaders& shaders, VkPipelineLayout layout,
                      const RendererDesc& desc, bool skinned, bool cutout) {
    // ALPHA_CUTOUT (constant 11 of render_common.glsl) in outline.frag.
    const VkBool32 cut = cutout ? VK_TRUE : VK_FALSE;
    const VkSpecializationMapEntry entry{11, 0, sizeof(VkBool32)};
    const VkSpecializationInfo specialization{1, &entry, sizeof cut, &cut};
    PipelineShape shape;
    shape.vert = skinned ? shaders.outlineSkinnedVert.get() : shaders.outlineVert.get();
    shape.skinned = skinned;
    shape.frag = shaders.outlineFrag.get();
    shape.specialization = &specialization;
    shape.name = "vkCreateGraphicsPipelines (outline)";
    return createPipeline(d, layout, desc, shape);
}

} // namespace hatch::detail
