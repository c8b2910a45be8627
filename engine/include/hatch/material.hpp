// Material: how one draw item is shaded. Every option the thesis keeps per material (Wang,
// "Real-Time Hatch Rendering", 2022, §6.1 and Fig. 6.3), plus ours; one draw() may mix any
// number of materials and TAMs (DrawItem::material indexes FrameParams::materials).
#pragma once

#include <cstdint>

namespace hatch {

/// A TAM created with Renderer::createTam.
using TamId = uint32_t;

/// How the tone is evaluated (thesis §6.5).
enum class ToneEvaluation : uint32_t {
    /// Praun et al.'s scheme, as the thesis runs it: the lighting and the tone blend weights
    /// are computed at the vertices and the weights are interpolated, so one face mixes the
    /// tones of all three vertices (up to six tones: Praun's 6-way blend). Soft, never dotty.
    /// For TAMs of at most 16 tones (draw() refuses more); three TAM samples a fragment.
    PerVertex = 0,
    /// The lookup value per fragment: sharp, but steep tone gradients can skip TAM columns and
    /// cut strokes into dots (thesis Fig. 6.20a).
    PerFragment = 1,
    /// Ours: per fragment, and where a pixel spans more than one TAM column the blend filtered
    /// across tones is mixed in, so steep gradients blend columns instead of skipping them.
    Filtered = 2,
    /// The lookup value computed at the vertices and interpolated, then blended per fragment
    /// like PerFragment: per-vertex lighting cost with per-fragment-like strokes.
    InterpolatedLookup = 3,
};

/// What the hatch lookup value is made of (thesis §5.2).
enum class LookupSource : uint32_t { Diffuse = 0, Specular = 1, DiffuseAndSpecular = 2 };

/// How the lights' values combine: the maximum over lights, or their sum (thesis §5.1.1).
enum class LightCombine : uint32_t { Max = 0, Sum = 1 };

/// How a draw item's surface texture (DrawItem::texture) appears (thesis §5.2.3, §6.4).
enum class SurfaceTexture : uint32_t {
    Off = 0,     ///< ignored
    AsIs = 1,    ///< shown as it is, under the hatching (the hatching is multiplied by it)
    Hatched = 2, ///< drawn with hatching: its luminance scales the lookup, so dark texels
                 ///< select dark tones
};

/// Where the TAM's texture coordinates come from.
enum class TextureMapping : uint32_t {
    /// The mesh's UVs, or triplanar for meshes without them (MeshData::hasUvs) or whose UVs
    /// measureUvQuality finds unfit (UvQuality::fitForAuto: stretched, atlased at mixed
    /// scales, degenerate), as uploadMesh measured them.
    Auto = 0,
    Uv = 1,        ///< always the mesh's UVs (draw() refuses a mesh without UVs)
    Triplanar = 2, ///< always object-space triplanar projection (three planar lookups
                   ///< blended by the normal; strokes stay fixed to the object as it moves)
    /// Strokes that follow the surface's form: lapped patches aligned with a smooth
    /// principal-curvature cross field (hatch::form::buildStrokeMapping fills the mesh's
    /// MeshData::patchCoords; draw() refuses a mesh without them). Two TAM lookups per
    /// fragment, blended by the patches' sharpened splotch weights; skinned meshes carry the
    /// patches along (the coordinates are per vertex of the bind pose).
    Field = 3,
};

/// What Material::tiling counts its repetitions against, for the mappings that have no UV
/// units of their own (triplanar and field).
enum class TilingUnit : uint32_t {
    /// Repetitions across the mesh's bounding size (the largest side of the bind pose's
    /// bounding box, which uploadMesh measures): the default, because it makes the stroke
    /// density independent of the file's units (a model exported in millimetres and the same
    /// model in metres hatch alike) and tells the user what to expect: tiling 8 puts about
    /// eight TAM widths across the object.
    ObjectSize = 0,
    /// Repetitions per object-space (mesh) unit: for scenes whose meshes share one scale and
    /// must share one stroke size whatever their extent.
    ObjectUnit = 1,
};

/// How the TAM gives way to ordinary box-filtered mips for small cells (thesis §6.2.5).
enum class BoxFilterTransition : uint32_t {
    Crossfade = 0, ///< blended in over the mip level above the first replaced one
    Hard = 1,      ///< switched where the nearest mip is a replaced one
};

struct Material {
    /// The TAM this material hatches with (ignored when `hatching` is false).
    TamId tam = 0;
    /// False renders "without hatch" (thesis §6.3): the same lookup value, lookup source and
    /// combine choice, shown as a continuous tone instead of TAM strokes, with the same
    /// colour options. For comparison with the hatched image.
    bool hatching = true;
    LookupSource lookup = LookupSource::Diffuse;
    LightCombine combine = LightCombine::Max;
    ToneEvaluation tone = ToneEvaluation::PerFragment;
    float diffuseStrength = 1.0f;
    /// Scales every light's specular term. A specular lookup needs it above 0 (draw() refuses
    /// LookupSource::Specular with 0: every pixel would get the darkest tone).
    float specularStrength = 1.0f;
    float specularIndex = 32.0f; ///< the Phong exponent ("spec index"), > 0
    /// Scales the frame's ambient light (FrameParams::ambientStrength) for this material.
    float ambientScale = 1.0f;
    bool objectColorInLookup = false; ///< darker object colours select darker tones
    bool showObjectColor = false;     ///< multiply the hatching by the object colour
    /// Multiply the hatching by the light colours as the thesis composes them (§5.1.1): the
    /// ambient colour × strength plus, per light, colour × intensity × attenuation.
    bool showLightColors = false;
    float hatchForeground[3] = {0, 0, 0}; ///< ink colour
    float hatchBackground[3] = {1, 1, 1}; ///< paper colour
    /// TAM repetitions per UV unit with UV mapping; with triplanar and field mapping, across
    /// the mesh's bounding size or per object-space unit, as tilingUnit says.
    float tiling = 1.0f;
    TilingUnit tilingUnit = TilingUnit::ObjectSize;
    float lodBias = 0.0f; ///< added to the hardware-selected mip level
    /// TAM cells of this size in texels and smaller are replaced by ordinary box-filtered mips
    /// of the finest level (thesis §6.2.5: "switch at level 5, 32×32"); 0 never replaces.
    /// A power of two from 1 to the TAM's finest size.
    uint32_t boxFilterCellSize = 0;
    BoxFilterTransition boxFilterTransition = BoxFilterTransition::Crossfade;
    SurfaceTexture surface = SurfaceTexture::AsIs; ///< for items with a texture
    TextureMapping mapping = TextureMapping::Auto;
    /// Outline (silhouette) width in pixels, drawn as an inverted hull behind the surface;
    /// 0 draws none.
    float outlineWidth = 0.0f;
    float outlineColor[3] = {0, 0, 0};
    /// Draw back faces too (cloth, leaves): their normals are flipped towards the viewer.
    bool doubleSided = false;
    /// Above 0: a cutout (leaves, glTF alphaMode MASK): fragments where the item's surface
    /// texture (DrawItem::texture, on the mesh's UVs) has an alpha below it are discarded,
    /// whatever `surface` shows. 0 (the default) cuts nothing; items without a texture or a
    /// mesh without UVs are not cut. In [0, 1]. The outline hull and the depth prepass cut
    /// the same fragments away (they sample the texture's alpha on the UVs too), so a cut-away
    /// texel is neither outlined nor hides what lies behind it.
    float alphaCutoff = 0.0f;
};

} // namespace hatch
