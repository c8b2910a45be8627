// Renderer: draws meshes hatched with Tonal Art Maps into the caller's frame.
//
// The host engine owns the instance, the device, the queue and the frame. The renderer
// creates its pipelines, samplers, mesh buffers and TAM images on the caller's device, and
// draw() / recordInPass() only *record* into the caller's command buffer: they never submit or
// wait. docs/embedding.md walks through a host frame.
//
// Synchronization contract:
//  - draw() begins and ends one dynamic-rendering pass over RenderTarget::extent. When the
//    recorded commands execute, `color` (and `resolveColor`) must be in
//    VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL and `depth` in
//    VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL, with earlier accesses made available and
//    visible to:
//      colour: stage COLOR_ATTACHMENT_OUTPUT, access COLOR_ATTACHMENT_READ | _WRITE (LOAD
//              reads it, CLEAR, drawing and the resolve write it);
//      depth:  stages EARLY_FRAGMENT_TESTS | LATE_FRAGMENT_TESTS, access
//              DEPTH_STENCIL_ATTACHMENT_READ | _WRITE.
//    loadOp is CLEAR or LOAD as RenderTarget::clear / clearDepth ask, storeOp STORE (the
//    multisampled colour too). The pass leaves the attachments in the same layouts, last
//    written at COLOR_ATTACHMENT_OUTPUT (COLOR_ATTACHMENT_WRITE) and EARLY | LATE_FRAGMENT_TESTS
//    (DEPTH_STENCIL_ATTACHMENT_WRITE).
//  - recordInPass() records into a rendering pass the host has begun (vkCmdBeginRendering with
//    RendererDesc's formats and sample count, or RendererDesc::renderPass and subpass). It
//    sets the viewport, scissor, depth compare op, depth write enable and cull mode (dynamic
//    state) and binds its own pipelines and descriptor sets; the host must set its own state
//    again for geometry it draws after it in the same pass.
//  - The renderer samples only its own images (TAMs, surface textures), which are ready once
//    createTam() / updateTam() / uploadTexture() return.
//  - Frames: `FrameParams::frameIndex` counts the host's frames (0, 1, 2, …, never going
//    back). Before recording frame f the host must have waited for the fence of frame
//    f - framesInFlight, as engines do for their own per-frame buffers. Per-frame data (view
//    uniforms, materials, joint palettes) goes to slot `frameIndex % framesInFlight`. Several
//    draw() / recordInPass() calls with the same frameIndex are several views of that frame
//    (shadow, reflection, split screen): each takes the next view slot, at most
//    RendererDesc::maxViewsPerFrame, and they share the frame's material and joint capacity.
//  - Lifetimes: destroyMesh(), destroyTexture(), destroyTam() and updateTam() never wait.
//    What frames in flight may still read is retired and freed once the host has waited for
//    every frame that could use it: at the first draw of frame (last frame seen +
//    framesInFlight) or later, or at releaseRetired() after vkDeviceWaitIdle. A destroyed id is
//    an ErrorCode::NotFound error wherever it is used, never a crash; ids are never reused.
//  - uploadMesh(), uploadTexture(), createTam() and updateTam() copy through a staging buffer
//    and submit to the queue given in DeviceHandles, then wait for that one submission only.
//    Call them outside frame recording; they must not run concurrently with other submissions
//    to that queue.
//
// Threads: a Renderer is not internally synchronised. Call its functions from one thread at a
// time (draw() may compile pipeline variants and writes its frame slot). Different Renderers
// on one device are independent, apart from the queue rule above.
#pragma once

#include "hatch/device.hpp"
#include "hatch/material.hpp"
#include "hatch/mesh.hpp"
#include "hatch/result.hpp"
#include "hatch/tam_texture.hpp"

#include <cstdint>
#include <memory>
#include <span>

namespace hatch {

inline constexpr uint32_t kMaxLights = 8;

/// Formats, counts and host conventions fixed when the renderer is created.
struct RendererDesc {
    VkFormat colorFormat = VK_FORMAT_R8G8B8A8_UNORM;
    VkFormat depthFormat = VK_FORMAT_D32_SFLOAT;
    /// Samples of the colour and depth attachments (MSAA). draw() resolves the colour into
    /// RenderTarget::resolveColor when one is given.
    VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT;
    /// Build the pipelines for this render pass and subpass instead of dynamic rendering (for
    /// hosts, or UI libraries, that draw in a VkRenderPass). Then only recordInPass() draws.
    VkRenderPass renderPass = VK_NULL_HANDLE;
    uint32_t subpass = 0;
    uint32_t framesInFlight = 2; ///< 1 … 16
    /// draw() / recordInPass() calls one frameIndex may make (views: shadow, reflection,
    /// split screen), each with its own camera; 1 … 64.
    uint32_t maxViewsPerFrame = 4;
    /// Materials one frame may pass over all its views (96 bytes each per frame slot).
    uint32_t maxMaterialsPerFrame = 1024;
    /// Joint matrices one frame may pass over all its skinned draw items (each frame slot
    /// holds this many, 64 bytes each); 0 allows no skinned meshes. create() refuses more
    /// than 2^20.
    uint32_t maxJointsPerFrame = 4096;
    /// The host's pipeline cache, used for every pipeline the renderer compiles (optional).
    VkPipelineCache pipelineCache = VK_NULL_HANDLE;
    /// Anisotropic filtering of the TAMs and surface textures: above 1 only if the host
    /// enabled the samplerAnisotropy feature. Clamped to the device's maxSamplerAnisotropy.
    float maxAnisotropy = 1.0f;
};

enum class LightType : uint32_t { Directional = 0, Point = 1, Spot = 2 };

struct Light {
    LightType type = LightType::Directional;
    float position[3] = {0, 0, 0};   ///< point and spot
    float direction[3] = {0, -1, 0}; ///< direction the light travels (directional, spot)
    float color[3] = {1, 1, 1};
    float intensity = 1;
    float attenuationStart = 0; ///< point/spot: full strength up to this distance …
    float range = 10;           ///< … fading smoothly (smoothstep) to zero at this distance
    float spotInnerCos = 0.95f; ///< spot: full strength inside this cone (cosine)
    float spotOuterCos = 0.85f; ///< spot: zero outside this cone
};

/// Column-major 4×4 matrices (OpenGL/GLM convention), Vulkan clip space (y down, z 0…1).
struct Camera {
    float view[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
    float projection[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
    float position[3] = {0, 0, 0};
};

/// What one draw() shares across its items: the view, the lights and the materials.
struct FrameParams {
    Camera camera;
    std::span<const Light> lights; ///< at most kMaxLights
    float ambientColor[3] = {1, 1, 1};
    float ambientStrength = 0.0f; ///< added to every lookup value (× Material::ambientScale)
    std::span<const Material> materials; ///< DrawItem::material indexes these
    uint64_t frameIndex = 0;             ///< see the synchronization contract
    /// Lay down depth first (positions only), then shade only the visible surface (depth
    /// test EQUAL): each pixel is shaded once however much the scene overlaps itself.
    /// Worth it when shading dominates (many lights, per-fragment tone, CPU devices); the
    /// positions are transformed twice.
    bool depthPrepass = false;
};

/// The state of a pass recordInPass() draws into.
struct PassState {
    VkExtent2D extent{0, 0}; ///< the attachments' size (outline widths are in its pixels)
    VkViewport viewport{};   ///< width 0: the whole extent, depth 0…1
    VkRect2D scissor{};      ///< width 0: the viewport's rectangle
    VkCompareOp depthCompare = VK_COMPARE_OP_LESS; ///< GREATER (_OR_EQUAL) for reverse-Z
    bool depthWrite = true;
};

/// The attachments of the pass draw() begins itself.
struct RenderTarget {
    VkImageView color = VK_NULL_HANDLE;
    VkImageView depth = VK_NULL_HANDLE;
    /// With RendererDesc::samples above 1: the single-sample image the colour resolves into
    /// (average), or VK_NULL_HANDLE to keep the samples only.
    VkImageView resolveColor = VK_NULL_HANDLE;
    VkExtent2D extent{0, 0};
    bool clear = true;      ///< clear colour to clearColor (else load it)
    bool clearDepth = true; ///< clear depth to clearDepthValue (else load the host's depth)
    float clearColor[4] = {1, 1, 1, 1};
    float clearDepthValue = 1.0f;                  ///< 0 with reverse-Z
    VkViewport viewport{};                         ///< width 0: the whole extent, depth 0…1
    VkRect2D scissor{};                            ///< width 0: the viewport's rectangle
    VkCompareOp depthCompare = VK_COMPARE_OP_LESS; ///< GREATER (_OR_EQUAL) for reverse-Z
    bool depthWrite = true;
};

using MeshId = uint32_t;
using TextureId = uint32_t;
inline constexpr TextureId kNoTexture = ~0u;

/// An RGBA8 image, row-major with the top row first (v = 0 at the top, as Vulkan samples it).
struct TextureData {
    uint32_t width = 0, height = 0;
    std::span<const uint8_t> rgba; ///< width × height × 4 bytes
    bool srgb = true;              ///< colour data in sRGB (photos, albedo maps)
};

struct DrawItem {
    MeshId mesh = 0;
    uint32_t material = 0; ///< index into FrameParams::materials
    float model[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
    float objectColor[4] = {1, 1, 1, 1};
    TextureId texture = kNoTexture; ///< surface texture on the mesh's UVs (Material::surface)
    /// TAM repetitions for this item, counted as Material::tiling is (per UV unit, or with
    /// triplanar and field mapping as Material::tilingUnit says); 0 uses Material::tiling.
    float tiling = 0.0f;
    /// Skinned meshes only: the joint palette, the mesh's jointCount column-major 4×4
    /// matrices (16 floats each). Joint j's matrix takes a bind-pose vertex into the mesh's
    /// object space for this frame (the joint's current transform times its inverse bind
    /// matrix); the model matrix applies after. Normals use the same matrices, so joints
    /// should be rigid or uniformly scaled. The span is read during the call only. A palette
    /// of the wrong size, non-finite matrices, a palette for a rigid mesh, or a frame whose
    /// palettes together exceed RendererDesc::maxJointsPerFrame are errors.
    std::span<const float> joints;
};

/// A TAM already on the device, as a GPU bake leaves it (hatch::bake::TamImage): an
/// R8_UNORM 2D-array image, layer = tone from light to dark, a full mip chain from `size`
/// down to 1×1 (mip 0 the finest), with `view` a 2D-array view of every level and layer,
/// created with VK_IMAGE_USAGE_SAMPLED_BIT, in `layout` (SHADER_READ_ONLY_OPTIMAL or GENERAL),
/// last written at `stage` / `access`, owned by the renderer's queue family.
struct TamImageSource {
    VkImageView view = VK_NULL_HANDLE;
    uint32_t size = 0, layers = 0, mipLevels = 0;
    VkImageLayout layout = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL;
    VkPipelineStageFlags2 stage = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT;
    VkAccessFlags2 access = VK_ACCESS_2_MEMORY_WRITE_BIT;
};

/// What the renderer holds, for tools and tests.
struct RendererStats {
    uint32_t meshes = 0, textures = 0, tams = 0;
    uint32_t pipelines = 0;      ///< compiled pipeline variants
    uint32_t retiredPending = 0; ///< retired resources not yet freed
};

class Renderer {
public:
    /// Creates pipelines for the target formats. The device must have the features of
    /// requiredDeviceFeatures() enabled and the queue must support graphics.
    static Result<Renderer> create(const DeviceHandles& device, const RendererDesc& desc = {});

    Renderer(Renderer&&) noexcept;
    Renderer& operator=(Renderer&&) noexcept;
    ~Renderer();

    /// Uploads a mesh (validated: see validateMesh) and returns its id. A skinned mesh with
    /// more joints than RendererDesc::maxJointsPerFrame is refused (it could never be drawn).
    Result<MeshId> uploadMesh(const MeshData& mesh);
    Result<void> destroyMesh(MeshId mesh);

    /// Uploads a surface texture (mipmapped, trilinear, repeating) and returns its id.
    Result<TextureId> uploadTexture(const TextureData& texture);
    Result<void> destroyTexture(TextureId texture);

    /// Uploads a TAM, with the box-filtered mips Material::boxFilterCellSize switches to.
    Result<TamId> createTam(const TamTexture& tam);
    /// Replaces a TAM's contents (a re-bake, another size or tone count) under the same id.
    /// Frames already recorded keep sampling the old images until they are retired.
    Result<void> updateTam(TamId id, const TamTexture& tam);
    Result<void> destroyTam(TamId id);

    /// createTam / updateTam from a TAM on the device, with no CPU round trip: records compute
    /// passes and copies into `cmd` (recording, outside any render pass, on the renderer's
    /// queue family) that build the renderer's images from `source`, byte for byte what
    /// createTam() makes of the same texels. Nothing waits: the TAM is ready for draws recorded
    /// after it into `cmd` or into later submissions to the same queue. `source` must stay
    /// alive until `cmd` has executed; the renderer's scratch is retired like a destroyed
    /// resource, so record this into the command buffer of the frame about to be drawn (or of
    /// an earlier one).
    Result<TamId> createTam(VkCommandBuffer cmd, const TamImageSource& source);
    Result<void> updateTam(VkCommandBuffer cmd, TamId id, const TamImageSource& source);

    /// Frees every retired resource now. Only when the device no longer uses them (after
    /// vkDeviceWaitIdle or the fences of every frame recorded so far).
    void releaseRetired();

    /// Compiles the pipeline variants that `materials` with `lights` need for meshes with and
    /// without UVs, so the first draw() with these options does not. Only the number of
    /// lights of each type matters, not their positions, colours or order. The skinned
    /// variants are compiled too once a skinned mesh has been uploaded, and the vertex-colour
    /// ones once a mesh with MeshData::colors has, so upload meshes first. draw() compiles missing
    /// variants itself (and says so through onMessage).
    Result<void> prepare(std::span<const Material> materials, std::span<const Light> lights,
                         bool depthPrepass = false);

    /// Begins a rendering pass on `target`, records the items and ends it (see the
    /// synchronization contract above). Items are drawn sorted by pipeline, TAM and texture.
    ///
    /// Each combination of tone evaluation (or no hatching), mapping, box-filter blending,
    /// surface texture use, alpha cutout, skinning, per-vertex colours (MeshData::colors)
    /// and the number of lights of each type is a pipeline variant specialised at compile
    /// time (specialization constants; shader forms for the optional vertex streams), so
    /// unused features cost nothing and the light loops unroll. A variant is compiled the first
    /// time a draw needs it, which can take milliseconds to tens of milliseconds; call prepare()
    /// ahead of time to avoid that hitch.
    Result<void> draw(VkCommandBuffer cmd, const RenderTarget& target, const FrameParams& frame,
                      std::span<const DrawItem> items);

    /// Records the items into a pass the host has begun on its own attachments, so the host
    /// can draw its own geometry in the same pass before and after.
    Result<void> recordInPass(VkCommandBuffer cmd, const PassState& pass, const FrameParams& frame,
                              std::span<const DrawItem> items);

    RendererStats stats() const;

private:
    struct Impl;
    explicit Renderer(std::unique_ptr<Impl> impl);
    std::unique_ptr<Impl> impl_;
};

} // namespace hatch
