// Mesh data: the vertex format the renderer consumes, procedural test meshes and the
// helpers that derive normals and tangents.
//
// Conventions used throughout: right-handed coordinates, +Y up; an indexed triangle list
// whose front faces are counter-clockwise when seen from outside; unit normals; tangents in
// the glTF convention (bitangent = cross(normal, tangent.xyz) * tangent.w, pointing along
// +v, with tangent.xyz pointing along +u). Every generator fills positions, normals, UVs and
// tangents, centres the mesh at the origin and makes it about unit size. UV seams are
// duplicated vertices (same position, different uv), so uv is continuous within every
// triangle; closed meshes are watertight once such duplicates are welded by position.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <type_traits>
#include <vector>

namespace hatch {

/// One vertex, 48 bytes, tightly packed (usable directly as a Vulkan vertex buffer element:
/// position at offset 0, normal at 12, uv at 24, tangent at 32).
struct Vertex {
    float position[3];
    /// Unit length.
    float normal[3];
    float uv[2];
    /// xyz: unit tangent along +u, orthogonal to the normal; w: handedness, +1 or -1.
    float tangent[4];
};
static_assert(sizeof(Vertex) == 48, "Vertex must stay 48 bytes (it is the GPU layout)");
static_assert(std::is_standard_layout_v<Vertex>, "Vertex must be standard layout");

/// The skinning influences of one vertex (linear blend skinning): up to four joints of the
/// mesh's skeleton and their weights. 24 bytes, tightly packed (the GPU layout: joints at
/// offset 0 as four uint16, weights at 8). Weights are not negative and sum to 1; unused
/// slots have weight 0 (their joint index must still be in range).
struct VertexSkin {
    uint16_t joints[4] = {0, 0, 0, 0};
    float weights[4] = {1, 0, 0, 0};
};
static_assert(sizeof(VertexSkin) == 24, "VertexSkin must stay 24 bytes (it is the GPU layout)");
static_assert(std::is_standard_layout_v<VertexSkin>, "VertexSkin must be standard layout");

/// The stroke coordinates of one vertex for TextureMapping::Field: up to two overlapping
/// lapped patches, each with the vertex's position in that patch's field-aligned
/// parameterisation and the patch's splotch weight there (hatch::form::buildStrokeMapping
/// computes them; docs/form_mapping.md). Coordinates are in object-space (bind-pose) length
/// units; the renderer scales them like triplanar positions (Material::tiling and tilingUnit).
/// The fragment shader blends the two patches' strokes by their sharpened, interpolated
/// weights; a triangle whose provoking (first) vertex has slot 1 weight exactly 0 draws
/// slot 0 alone (one TAM lookup), so slot 1's weight should be 0 at all of its corners or at
/// none (buildStrokeMapping keeps to that). 24 bytes, tightly packed (the GPU layout: coords at 0,
/// weights at 16).
struct VertexPatchCoords {
    /// Slot 0's (x, y), then slot 1's; x runs along the patch's stroke direction.
    float coords[4] = {0, 0, 0, 0};
    /// The two slots' weights, finite and not negative; an unused slot has weight 0.
    float weights[2] = {1, 0};
};
static_assert(sizeof(VertexPatchCoords) == 24, "VertexPatchCoords must stay 24 bytes (GPU layout)");
static_assert(std::is_standard_layout_v<VertexPatchCoords>,
              "VertexPatchCoords must be standard layout");

/// The colour of one vertex (MeshData::colors): RGBA8, 0 … 255 standing for 0 … 1, in the
/// space of DrawItem::objectColor (linear, as glTF's COLOR_0), which it multiplies. 4 bytes
/// (the GPU layout: VK_FORMAT_R8G8B8A8_UNORM). The alpha is kept but not drawn.
struct VertexColor {
    uint8_t rgba[4] = {255, 255, 255, 255};
};
static_assert(sizeof(VertexColor) == 4, "VertexColor must stay 4 bytes (it is the GPU layout)");

/// The most joints one skinned mesh may have.
inline constexpr uint32_t kMaxJointsPerMesh = 1024;

/// An indexed triangle list.
struct MeshData {
    std::vector<Vertex> vertices;
    /// Three per triangle, counter-clockwise seen from the front.
    std::vector<uint32_t> indices;
    /// False when the uv attribute carries no parameterisation; the renderer then falls back
    /// to object-space triplanar mapping and computeTangents() picks arbitrary tangents.
    bool hasUvs = true;
    /// Empty for a rigid mesh. For a skinned mesh, one entry per vertex, and the vertices are
    /// the bind pose: each draw then passes a palette of `jointCount` joint matrices
    /// (DrawItem::joints). Strokes stay on the surface as it deforms: UVs and patch
    /// coordinates move with it, and triplanar mapping projects the bind pose.
    std::vector<VertexSkin> skin;
    /// Joints of the skeleton (1 … kMaxJointsPerMesh) when skinned; every joint index is
    /// below it. 0 for a rigid mesh.
    uint32_t jointCount = 0;
    /// Optional: empty, or one entry per vertex, the stroke coordinates that
    /// TextureMapping::Field draws with (draw() refuses that mapping for a mesh without them).
    std::vector<VertexPatchCoords> patchCoords;
    /// Optional: empty, or one colour per vertex. The renderer multiplies the item's object
    /// colour by it, interpolated over the faces (what Material::showObjectColor shows and
    /// Material::objectColorInLookup darkens by). A mesh without colours draws with pipelines
    /// that neither read nor interpolate them.
    std::vector<VertexColor> colors;
};

/// A UV sphere of the given radius.
///
/// u in [0, 2] runs once around the Y axis (u = 0 and u = 2 lie on the +X half of the XY
/// plane; u grows towards -Z, i.e. counter-clockwise seen from below); v in [0, 1] runs from
/// the south pole (v = 0, -Y) to the north pole (v = 1). The equator is twice as long as a
/// meridian, so texels are square there. The u seam is duplicated. Each pole
/// is a ring of `longitudeSegments` coincident vertices, one per pole triangle, with the exact
/// pole normal, u at the middle of its triangle and a tangent along that meridian's +u
/// direction, so there are no degenerate triangles and no NaNs.
///
/// Counts: (latitudeSegments - 1) * (longitudeSegments + 1) + 2 * longitudeSegments
/// vertices, 2 * longitudeSegments * (latitudeSegments - 1) triangles.
/// longitudeSegments is clamped to at least 3, latitudeSegments to at least 2.
MeshData makeSphere(uint32_t longitudeSegments = 64, uint32_t latitudeSegments = 32,
                    float radius = 1.0f);

/// A torus around the Y axis: a tube of radius minorRadius whose core circle (radius
/// majorRadius) lies in the XZ plane.
///
/// u in [0, n] runs once around the Y axis (the same direction as the sphere's u), with n the
/// whole number nearest to majorRadius / minorRadius (at least 1), so texels are about square
/// along the tube's core; v in [0, 1] runs once around the tube, starting on the outer
/// equator and going up first. Both
/// seams are duplicated. Counts: (majorSegments + 1) * (minorSegments + 1) vertices,
/// 2 * majorSegments * minorSegments triangles; both segment counts are clamped to at least 3.
MeshData makeTorus(uint32_t majorSegments = 96, uint32_t minorSegments = 48,
                   float majorRadius = 0.7f, float minorRadius = 0.3f);

/// A square in the XZ plane, side `size`, facing +Y, split into subdivisions x subdivisions
/// quads of two triangles each.
///
/// u in [0, 1] grows with +X; v in [0, 1] grows towards -Z (so seen from above with -Z "up"
/// the texture is upright); handedness +1. The renderer applies any texture tiling.
/// Counts: (subdivisions + 1)^2 vertices, 2 * subdivisions^2 triangles; subdivisions is
/// clamped to at least 1.
MeshData makePlane(uint32_t subdivisions = 1, float size = 2.0f);

/// A tube of radius tubeRadius around a trefoil knot, scaled so that the whole tube fits in
/// the unit sphere (the curve's farthest point lies at 1 - tubeRadius from the origin).
///
/// The curve is sampled at equal arc-length steps. The tube's frame is parallel-transported
/// along the curve (no Frenet flips) and its holonomy is spread evenly along the length, so
/// the tube closes without a twist jump. u runs along the curve from 0 to k, where k is the
/// positive integer nearest to length / (2 pi tubeRadius), which makes texels roughly square
/// and lets a repeating texture wrap seamlessly; v in [0, 1] runs once around the tube. Both
/// seams are duplicated. Tubes thicker than about 0.17 intersect themselves.
/// Counts: (segments + 1) * (tubeSegments + 1) vertices, 2 * segments * tubeSegments
/// triangles; both counts are clamped to at least 3 and tubeRadius to [0.001, 0.5].
MeshData makeTrefoilKnot(uint32_t segments = 256, uint32_t tubeSegments = 24,
                         float tubeRadius = 0.12f);

/// Replaces every normal by the angle-weighted average of the adjacent face normals (each
/// face counts by its angle at the vertex: independent of how a surface is triangulated, and
/// on a UV sphere ten times closer to the true normal next to the poles than area weighting).
/// Vertices with bit-identical positions (UV-seam duplicates) are treated as one, so the
/// result is smooth across seams; author hard edges explicitly if you need them. A vertex
/// with no non-degenerate adjacent face gets +Y. Out-of-range indices are ignored.
void computeNormals(MeshData& mesh);

/// Replaces every tangent by one derived from the UVs: the per-vertex sum of the faces'
/// dP/du, made orthogonal to the normal (Gram-Schmidt) and normalised, with w = +1 when the
/// faces' dP/dv agrees with cross(normal, tangent) and -1 when it opposes it. Where the UVs
/// are degenerate, or mesh.hasUvs is false, the tangent is an arbitrary unit vector
/// perpendicular to the normal (w = +1). Needs unit normals; out-of-range indices are ignored.
void computeTangents(MeshData& mesh);

/// The number of triangles, indices.size() / 3.
size_t triangleCount(const MeshData& mesh);

/// How well a mesh's UVs parameterise its surface, per triangle from the Jacobian J of the map
/// from UV to the surface (3×2: the surface's dP/du and dP/dv) and its singular values
/// σmax ≥ σmin (surface length per UV unit along the UV directions that stretch most and
/// least). A triangle's scale is sqrt(σmax σmin) (its surface area per UV area, square
/// rooted); the mesh's median scale m is the area-weighted median of them. Per triangle:
///  - stretch: sqrt((σmax² + σmin²) / 2) / m (Sander et al.'s L2 stretch, normalised by m):
///    1 where the triangle is mapped like the median, 2 where strokes come out twice as
///    long;
///  - anisotropy: σmax / σmin (1: square texels);
///  - scale against the median: sqrt(σmax σmin) / m.
/// Medians, percentiles and fractions are weighted by surface area (what shows on screen).
/// Triangles without surface area are not measured.
struct UvQuality {
    size_t triangles = 0;  ///< all of the mesh's triangles
    size_t measured = 0;   ///< with surface area and non-degenerate UVs
    size_t degenerate = 0; ///< with surface area but UVs of (nearly) no area
    size_t flipped = 0;    ///< measured, and wound against the UV orientation of most area
    float medianScale = 0; ///< m: surface length per UV unit
    float medianStretch = 0, p90Stretch = 0;
    float medianAnisotropy = 0, p90Anisotropy = 0;
    float anisotropicArea = 0; ///< the fraction of area with anisotropy > 2
    float offScaleArea = 0;    ///< the fraction of area whose scale is not within m/2 … 2m
    float flippedArea = 0;     ///< the fraction of area of the flipped triangles
    float degenerateArea = 0;  ///< the fraction of area of the degenerate triangles
    /// Whether TextureMapping::Auto maps by these UVs: the mesh has UVs and at most
    /// kUvAutoMaxBadArea of its area is off scale, anisotropic beyond 2 or degenerate (each
    /// counted once). Flipped triangles alone do not disqualify: mirrored UV halves, common
    /// on symmetric models, hatch as well as unmirrored ones.
    bool fitForAuto = false;
};

/// The most area (a fraction) whose UVs may be off scale, anisotropic or degenerate for
/// TextureMapping::Auto to use them: beyond it strokes change size or shape visibly over the
/// surface, and the object-space triplanar mapping is the better choice.
inline constexpr float kUvAutoMaxBadArea = 0.25f;

/// Measures the UVs (see UvQuality); a mesh without UVs (hasUvs false) gives fitForAuto false
/// and only the triangle count. Out-of-range indices are skipped. Renderer::uploadMesh calls
/// it to decide TextureMapping::Auto.
UvQuality measureUvQuality(const MeshData& mesh);

/// Checks the mesh; returns an empty string when it is valid, otherwise a one-line
/// description of the first problem found: no vertices or no indices, an index count that is
/// not a multiple of 3, an index out of range, a non-finite position, normal or (when
/// hasUvs) uv, or a normal whose length differs from 1 by more than 1e-3; for skinning, a
/// skin array whose size is neither 0 nor the vertex count, a jointCount of 0 or above
/// kMaxJointsPerMesh with skin (or not 0 without), a joint index not below jointCount, or
/// weights that are negative, not finite or do not sum to 1 within 1e-3; for patchCoords, a
/// size that is neither 0 nor the vertex count, or a non-finite coordinate or weight, or a
/// negative weight, or a vertex whose weights are both 0; colors of a size that is neither 0
/// nor the vertex count.
std::string validateMesh(const MeshData& mesh);

} // namespace hatch
