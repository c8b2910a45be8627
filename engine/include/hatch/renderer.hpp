// Renderer: draws meshes hatched with a Tonal Art Map into the caller's frame (GUIDE §3, §5).
//
// The host engine owns the instance, the device, the queue and the frame. The renderer
// creates its pipelines, samplers, mesh buffers and TAM images on the caller's device, and
// draw() only *records* into the caller's command buffer: it never submits or waits.
//
// Synchronization contract of draw():
//  - `RenderTarget::color` is in VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL and `depth` in
//    VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL when the recorded commands execute. The
//    caller's barriers must make earlier accesses available and visible to:
//      colour: stage COLOR_ATTACHMENT_OUTPUT, access COLOR_ATTACHMENT_READ | _WRITE (LOAD
//              reads it, CLEAR and drawing write it);
//      depth:  stages EARLY_FRAGMENT_TESTS | LATE_FRAGMENT_TESTS, access
//              DEPTH_STENCIL_ATTACHMENT_READ | _WRITE.
//  - draw() begins and ends one dynamic-rendering pass (vkCmdBeginRendering) over the whole
//    extent, with loadOp CLEAR or LOAD as RenderTarget::clear / clearDepth ask and storeOp
//    STORE for both. It leaves both attachments in the same layouts, last written at
//    COLOR_ATTACHMENT_OUTPUT (COLOR_ATTACHMENT_WRITE) and EARLY | LATE_FRAGMENT_TESTS
//    (DEPTH_STENCIL_ATTACHMENT_WRITE). The caller's barrier must cover those before the next
//    use of the attachments.
//  - The renderer samples only its own images (TAM, surface textures), which are ready
//    once setTam() / uploadTexture() return.
//  - Per-frame data (uniforms, and the joint palettes of skinned items) goes to slot
//    `frameIndex % framesInFlight`. The caller must not reuse a slot while the GPU may still
//    be reading it: wait for the fence of the frame that last used it, as engines do for
//    their own per-frame buffers. So call draw() once per frameIndex: a second draw() with
//    the same slot before the first has executed overwrites its uniforms and palettes.
//  - uploadMesh(), uploadTexture() and setTam() copy through a staging buffer and submit to
//    the queue given in DeviceHandles, then wait. Call them outside frame recording; they
//    must not run concurrently with other submissions to that queue. setTam() replaces
//    images that frames in flight may still sample: wait for them (vkDeviceWaitIdle or
//    their fences) before calling it again.
//
// Threads: a Renderer is not internally synchronised. Call its functions from one thread at
// a time (draw() may compile pipeline variants and writes its frame slot).
#pragma once

#include "hatch/device.hpp"
#include "hatch/mesh.hpp"
#include "hatch/result.hpp"

#include <cstdint>
#include <memory>
#include <span>

namespace hatch {

inline constexpr uint32_t kMaxLights = 8;

/// Formats and counts fixed when the renderer is created.
struct RendererDesc {
    VkFormat colorFormat = VK_FORMAT_R8G8B8A8_UNORM;
    VkFormat depthFormat = VK_FORMAT_D32_SFLOAT;
    uint32_t framesInFlight = 2;
    /// Joint matrices one frame may pass over all its skinned draw items (each frame slot
    /// holds this many, 64 bytes each); 0 allows no skinned meshes. create() refuses more
    /// than 2^20.
    uint32_t maxJointsPerFrame = 4096;
};

/// A Tonal Art Map ready to sample: R8 intensities (255 = white paper), `layers` tones from
/// light to dark, a full mip chain from `size` down to 1×1. Texels are mip-major: for mip m,
/// for layer t, (size >> m)² bytes row-major (the layout of hatch::bake::Tam and of KTX2).
struct TamTexture {
    uint32_t size = 0;
    uint32_t layers = 0;
    uint32_t mipLevels = 0;
    std::span<const uint8_t> texels;
};

/// How the tone is evaluated (thesis §6.5).
enum class ToneEvaluation : uint32_t {
    PerVertex = 0,   ///< lookup value at the vertices, interpolated
    PerFragment = 1, ///< lookup per fragment (sharp, but can skip TAM columns: dots)
    Filtered = 2,    ///< ours: per fragment, and where a pixel spans more than one TAM
                     ///< column the blend filtered across tones is mixed in, so steep tone
                     ///< gradients blend columns instead of skipping them; same cost
};

enum class LookupSource : uint32_t { Diffuse = 0, Specular = 1, DiffuseAndSpecular = 2 };

/// How a draw item's surface texture (DrawItem::texture) appears (thesis §5.2.3, §6.4).
enum class SurfaceTexture : uint32_t {
    Off = 0,     ///< ignored
    AsIs = 1,    ///< shown as it is, under the hatching (the hatching is multiplied by it)
    Hatched = 2, ///< drawn with hatching: its luminance scales the lookup, so dark texels
                 ///< select dark tones
};

/// Where the TAM's texture coordinates come from.
enum class TextureMapping : uint32_t {
    Auto = 0,      ///< the mesh's UVs, or triplanar for meshes without them (MeshData::hasUvs)
    Uv = 1,        ///< always the mesh's UVs
    Triplanar = 2, ///< always object-space triplanar projection (three planar lookups
                   ///< blended by the normal; strokes stay fixed to the object as it moves)
};
enum class LightCombine : uint32_t { Max = 0, Sum = 1 };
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

/// Every shading option of GUIDE §5; all switchable per frame.
struct Shading {
    float ambientColor[3] = {1, 1, 1};
    float ambientStrength = 0.0f;
    float diffuseStrength = 1.0f;
    float specularStrength = 0.0f;
    float specularIndex = 32.0f;
    LookupSource lookup = LookupSource::Diffuse;
    LightCombine combine = LightCombine::Max;
    ToneEvaluation tone = ToneEvaluation::PerFragment;
    bool objectColorInLookup = false;     ///< darker object colours select darker tones
    bool showObjectColor = false;         ///< multiply the hatching by the object colour
    bool showLightColors = false;         ///< multiply the hatching by the lights' colour
    bool plainPhong = false;              ///< "no hatching": ordinary Phong shading
    float hatchForeground[3] = {0, 0, 0}; ///< ink colour
    float hatchBackground[3] = {1, 1, 1}; ///< paper colour
    float tiling = 1.0f;                  ///< TAM repetitions per UV unit
    float lodBias = 0.0f;                 ///< added to the hardware-selected mip level
    /// Mip level from which box-filtered mips replace the TAM's (thesis §6.2.5), with a
    /// one-level transition; a large value never switches.
    float boxFilterLevel = 1000.0f;
    SurfaceTexture surface = SurfaceTexture::AsIs; ///< for items with a texture
    TextureMapping mapping = TextureMapping::Auto;
    /// Outline (silhouette) width in pixels, drawn as an inverted hull behind the surface;
    /// 0 draws none.
    float outlineWidth = 0.0f;
    float outlineColor[3] = {0, 0, 0};
    /// Lay down depth first (positions only), then shade only the visible surface (depth
    /// test EQUAL): each pixel is shaded once however much the scene overlaps itself.
    /// Worth it when shading dominates (many lights, per-fragment tone, CPU devices); the
    /// positions are transformed twice.
    bool depthPrepass = false;
};

/// Column-major 4×4 matrices (OpenGL/GLM convention), Vulkan clip space (y down, z 0…1).
struct Camera {
    float view[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
    float projection[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
    float position[3] = {0, 0, 0};
};

struct FrameParams {
    Camera camera;
    Shading shading;
    std::span<const Light> lights; ///< at most kMaxLights
    uint32_t frameIndex = 0;
};

struct RenderTarget {
    VkImageView color = VK_NULL_HANDLE;
    VkImageView depth = VK_NULL_HANDLE;
    VkExtent2D extent{0, 0};
    bool clear = true;      ///< clear colour to clearColor (else load it)
    bool clearDepth = true; ///< clear depth to 1 (else load it, e.g. the host's own depth)
    float clearColor[4] = {1, 1, 1, 1};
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
    float model[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
    float objectColor[4] = {1, 1, 1, 1};
    TextureId texture = kNoTexture; ///< surface texture on the mesh's UVs (Shading::surface)
    /// TAM repetitions per UV unit (per object-space unit with triplanar mapping) for this
    /// item; 0 uses Shading::tiling.
    float tiling = 0.0f;
    /// Skinned meshes only: the joint palette, the mesh's jointCount column-major 4×4
    /// matrices (16 floats each). Joint j's matrix takes a bind-pose vertex into the mesh's
    /// object space for this frame (the joint's current transform times its inverse bind
    /// matrix); the model matrix applies after. Normals use the same matrices, so joints
    /// should be rigid or uniformly scaled. The span is read during draw() only. draw()
    /// fails on a palette of the wrong size, non-finite matrices, a palette for a rigid mesh,
    /// or a frame whose palettes together exceed RendererDesc::maxJointsPerFrame.
    std::span<const float> joints;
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

    /// Uploads a TAM (replacing the previous one). Also builds the box-filtered mips that
    /// Shading::boxFilterLevel switches to.
    Result<void> setTam(const TamTexture& tam);

    /// Uploads a surface texture (mipmapped, trilinear, repeating) and returns its id.
    Result<TextureId> uploadTexture(const TextureData& texture);

    /// Compiles the pipeline variants that `shading` with `lights` needs for meshes with and
    /// without UVs, so the first draw() with these options does not. Only the number of
    /// lights of each type matters, not their positions, colours or order. The skinned
    /// variants are compiled too once a skinned mesh has been uploaded, so upload meshes
    /// first. draw() compiles missing variants itself.
    Result<void> prepare(const Shading& shading, std::span<const Light> lights);

    /// Records the items into `cmd` (see the synchronization contract above).
    ///
    /// Each combination of tone evaluation (or plain Phong), mapping, box-filter blending,
    /// surface texture use, outlines, skinning and the number of lights of each type is a
    /// pipeline variant specialised at compile time (specialization constants), so unused
    /// features cost nothing and the light loops unroll. A variant is compiled
    /// the first time a draw() needs it, which can take milliseconds to tens of milliseconds;
    /// call prepare() ahead of time to avoid that hitch.
    Result<void> draw(VkCommandBuffer cmd, const RenderTarget& target, const FrameParams& frame,
                      std::span<const DrawItem> items);

private:
    struct Impl;
    explicit Renderer(std::unique_ptr<Impl> impl);
    std::unique_ptr<Impl> impl_;
};

} // namespace hatch
