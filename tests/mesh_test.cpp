// Procedural meshes and the normal/tangent/validation helpers (hatch/mesh.hpp).
#include "hatch/mesh.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <numbers>
#include <utility>
#include <vector>

namespace {

using hatch::MeshData;
using hatch::Vertex;

constexpr double kPi = std::numbers::pi;

struct V3 {
    double x, y, z;
};
V3 operator+(V3 a, V3 b) {
    return {a.x + b.x, a.y + b.y, a.z + b.z};
}
V3 operator-(V3 a, V3 b) {
    return {a.x - b.x, a.y - b.y, a.z - b.z};
}
V3 operator*(double s, V3 a) {
    return {s * a.x, s * a.y, s * a.z};
}
double dot(V3 a, V3 b) {
    return a.x * b.x + a.y * b.y + a.z * b.z;
}
V3 cross(V3 a, V3 b) {
    return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
double length(V3 a) {
    return std::sqrt(dot(a, a));
}
V3 normalize(V3 a) {
    return (1.0 / length(a)) * a;
}
V3 position(const Vertex& v) {
    return {v.position[0], v.position[1], v.position[2]};
}
V3 normal(const Vertex& v) {
    return {v.normal[0], v.normal[1], v.normal[2]};
}
V3 tangent(const Vertex& v) {
    return {v.tangent[0], v.tangent[1], v.tangent[2]};
}

const Vertex& corner(const MeshData& mesh, size_t triangle, int c) {
    return mesh.vertices[mesh.indices[3 * triangle + size_t(c)]];
}

V3 faceCross(const MeshData& mesh, size_t t) {
    const V3 p0 = position(corner(mesh, t, 0));
    return cross(position(corner(mesh, t, 1)) - p0, position(corner(mesh, t, 2)) - p0);
}

double surfaceArea(const MeshData& mesh) {
    double area = 0.0;
    for (size_t t = 0; t < hatch::triangleCount(mesh); ++t)
        area += 0.5 * length(faceCross(mesh, t));
    return area;
}

/// dP/du and dP/dv of one triangle.
std::pair<V3, V3> uvGradients(const MeshData& mesh, size_t t) {
    const Vertex& a = corner(mesh, t, 0);
    const Vertex& b = corner(mesh, t, 1);
    const Vertex& c = corner(mesh, t, 2);
    const V3 e1 = position(b) - position(a);
    const V3 e2 = position(c) - position(a);
    const double du1 = double(b.uv[0]) - a.uv[0], dv1 = double(b.uv[1]) - a.uv[1];
    const double du2 = double(c.uv[0]) - a.uv[0], dv2 = double(c.uv[1]) - a.uv[1];
    const double r = 1.0 / (du1 * dv2 - du2 * dv1);
    return {r * (dv2 * e1 - dv1 * e2), r * (du1 * e2 - du2 * e1)};
}

/// A welded id per vertex: vertices closer than eps share one.
std::vector<uint32_t> weld(const MeshData& mesh, double eps = 1e-5) {
    std::map<std::array<int64_t, 3>, std::vector<uint32_t>> cells;
    std::vector<V3> representatives;
    std::vector<uint32_t> ids(mesh.vertices.size());
    for (size_t v = 0; v < mesh.vertices.size(); ++v) {
        const V3 p = position(mesh.vertices[v]);
        const std::array<int64_t, 3> cell = {int64_t(std::floor(p.x / eps)),
                                             int64_t(std::floor(p.y / eps)),
                                             int64_t(std::floor(p.z / eps))};
        uint32_t found = std::numeric_limits<uint32_t>::max();
        for (int64_t dx = -1; dx <= 1 && found == std::numeric_limits<uint32_t>::max(); ++dx)
            for (int64_t dy = -1; dy <= 1; ++dy)
                for (int64_t dz = -1; dz <= 1; ++dz) {
                    auto it = cells.find({cell[0] + dx, cell[1] + dy, cell[2] + dz});
                    if (it == cells.end())
                        continue;
                    for (uint32_t id : it->second)
                        if (length(representatives[id] - p) <= eps)
                            found = id;
                }
        if (found == std::numeric_limits<uint32_t>::max()) {
            found = static_cast<uint32_t>(representatives.size());
            representatives.push_back(p);
            cells[cell].push_back(found);
        }
        ids[v] = found;
    }
    return ids;
}

/// Directed edge counts over welded vertices.
std::map<std::pair<uint32_t, uint32_t>, int> directedEdges(const MeshData& mesh,
                                                           const std::vector<uint32_t>& ids) {
    std::map<std::pair<uint32_t, uint32_t>, int> edges;
    for (size_t f = 0; f < mesh.indices.size(); f += 3)
        for (int c = 0; c < 3; ++c)
            ++edges[{ids[mesh.indices[f + size_t(c)]], ids[mesh.indices[f + size_t((c + 1) % 3)]]}];
    return edges;
}

/// Every welded edge is used exactly twice, once in each direction (so the surface is closed
/// and consistently oriented), and no triangle collapses after welding.
void expectWatertight(const MeshData& mesh) {
    const std::vector<uint32_t> ids = weld(mesh);
    for (size_t f = 0; f < mesh.indices.size(); f += 3) {
        const uint32_t a = ids[mesh.indices[f]], b = ids[mesh.indices[f + 1]],
                       c = ids[mesh.indices[f + 2]];
        ASSERT_TRUE(a != b && b != c && c != a) << "triangle " << f / 3 << " collapses";
    }
    const auto edges = directedEdges(mesh, ids);
    for (const auto& [edge, count] : edges) {
        ASSERT_EQ(count, 1) << "edge " << edge.first << "-" << edge.second << " repeated";
        const auto twin = edges.find({edge.second, edge.first});
        ASSERT_NE(twin, edges.end()) << "edge " << edge.first << "-" << edge.second << " open";
    }
}

/// The face normal of every triangle (from its winding) agrees with its vertex normals.
void expectWindingMatchesNormals(const MeshData& mesh) {
    for (size_t t = 0; t < hatch::triangleCount(mesh); ++t) {
        const V3 face = normalize(faceCross(mesh, t));
        for (int c = 0; c < 3; ++c)
            ASSERT_GT(dot(face, normal(corner(mesh, t, c))), 0.5) << "triangle " << t;
    }
}

/// Tangents are unit, orthogonal to the normal, w = +-1, along +du; bitangents along +dv.
/// minCosine bounds the angle to the triangles' uv gradients; coarse meshes need a looser one
/// (next to a pole the bitangent lies in the tangent plane, the pole triangle is tilted).
void expectTangentsFollowUvs(const MeshData& mesh, double minCosine = 0.9) {
    for (const Vertex& v : mesh.vertices) {
        ASSERT_NEAR(length(tangent(v)), 1.0, 1e-3);
        ASSERT_NEAR(dot(tangent(v), normal(v)), 0.0, 1e-3);
        ASSERT_EQ(std::abs(v.tangent[3]), 1.0f);
    }
    for (size_t t = 0; t < hatch::triangleCount(mesh); ++t) {
        const auto [dPdu, dPdv] = uvGradients(mesh, t);
        for (int c = 0; c < 3; ++c) {
            const Vertex& v = corner(mesh, t, c);
            const V3 bitangent = double(v.tangent[3]) * cross(normal(v), tangent(v));
            ASSERT_GT(dot(tangent(v), normalize(dPdu)), minCosine) << "triangle " << t;
            ASSERT_GT(dot(bitangent, normalize(dPdv)), minCosine) << "triangle " << t;
        }
    }
}

struct UvBox {
    float minU = 1e30f, maxU = -1e30f, minV = 1e30f, maxV = -1e30f;
};
UvBox uvBox(const MeshData& mesh) {
    UvBox box;
    for (const Vertex& v : mesh.vertices) {
        box.minU = std::min(box.minU, v.uv[0]);
        box.maxU = std::max(box.maxU, v.uv[0]);
        box.minV = std::min(box.minV, v.uv[1]);
        box.maxV = std::max(box.maxV, v.uv[1]);
    }
    return box;
}

void expectUvBox(const MeshData& mesh, float maxU, float maxV) {
    const UvBox box = uvBox(mesh);
    EXPECT_FLOAT_EQ(box.minU, 0.0f);
    EXPECT_FLOAT_EQ(box.maxU, maxU);
    EXPECT_FLOAT_EQ(box.minV, 0.0f);
    EXPECT_FLOAT_EQ(box.maxV, maxV);
}

/// The largest uv step within a triangle: small means no triangle straddles a seam.
double maxUvSpan(const MeshData& mesh) {
    double span = 0.0;
    for (size_t t = 0; t < hatch::triangleCount(mesh); ++t)
        for (int c = 0; c < 3; ++c)
            for (int k = 0; k < 2; ++k)
                span = std::max(span, std::abs(double(corner(mesh, t, c).uv[k]) -
                                               corner(mesh, t, (c + 1) % 3).uv[k]));
    return span;
}

double maxNormalDifference(const MeshData& a, const MeshData& b) {
    double worst = 0.0;
    for (size_t v = 0; v < a.vertices.size(); ++v)
        worst = std::max(worst, length(normal(a.vertices[v]) - normal(b.vertices[v])));
    return worst;
}

// --- Sphere -----------------------------------------------------------------------------

TEST(MeshSphere, IsValidWithExpectedCounts) {
    const MeshData small = hatch::makeSphere(8, 4);
    EXPECT_EQ(hatch::validateMesh(small), "");
    EXPECT_EQ(small.vertices.size(), 3u * 9u + 2u * 8u);
    EXPECT_EQ(hatch::triangleCount(small), 2u * 8u * 3u);

    const MeshData mesh = hatch::makeSphere();
    EXPECT_EQ(hatch::validateMesh(mesh), "");
    EXPECT_EQ(mesh.vertices.size(), 31u * 65u + 2u * 64u);
    EXPECT_EQ(hatch::triangleCount(mesh), 2u * 64u * 31u);
    EXPECT_TRUE(mesh.hasUvs);
}

TEST(MeshSphere, ClampsSegmentCounts) {
    const MeshData mesh = hatch::makeSphere(0, 0);
    EXPECT_EQ(hatch::validateMesh(mesh), "");
    EXPECT_EQ(hatch::triangleCount(mesh), 2u * 3u * 1u);
    expectWatertight(mesh);
}

TEST(MeshSphere, NormalsPointOutwardAndPositionsLieOnTheSphere) {
    const float radius = 1.5f;
    const MeshData mesh = hatch::makeSphere(64, 32, radius);
    for (const Vertex& v : mesh.vertices) {
        ASSERT_GT(dot(normal(v), position(v)), 0.0);
        ASSERT_NEAR(length(position(v)), radius, 1e-5);
        ASSERT_LT(length(normal(v) - (1.0 / radius) * position(v)), 1e-5);
    }
}

TEST(MeshSphere, IsWatertightAndConsistentlyWound) {
    const MeshData mesh = hatch::makeSphere();
    expectWatertight(mesh);
    expectWindingMatchesNormals(mesh);
}

TEST(MeshSphere, TangentsFollowUvs) {
    expectTangentsFollowUvs(hatch::makeSphere());
    expectTangentsFollowUvs(hatch::makeSphere(7, 3), 0.75);
}

TEST(MeshSphere, UvsCoverTwoByOneWithoutSeamCrossings) {
    const MeshData mesh = hatch::makeSphere(64, 32);
    expectUvBox(mesh, 2.0f, 1.0f); // u once around (twice a meridian's length), v pole to pole
    EXPECT_LE(maxUvSpan(mesh), 1.0 / 32.0 + 1e-6);
}

/// The ratio |dP/du| / |dP/dv| over the triangles whose centroid satisfies `where`: 1 for
/// square texels. Returns the smallest and the largest.
template <class Where> std::pair<double, double> texelAspect(const MeshData& mesh, Where where) {
    double lo = 1e30, hi = 0;
    for (size_t t = 0; t < hatch::triangleCount(mesh); ++t) {
        const V3 centroid =
            (1.0 / 3.0) * (position(corner(mesh, t, 0)) + position(corner(mesh, t, 1)) +
                           position(corner(mesh, t, 2)));
        if (!where(centroid))
            continue;
        const auto [dPdu, dPdv] = uvGradients(mesh, t);
        const double aspect = length(dPdu) / length(dPdv);
        lo = std::min(lo, aspect);
        hi = std::max(hi, aspect);
    }
    return {lo, hi};
}

TEST(MeshSphere, TexelsAreSquareAtTheEquator) {
    const MeshData mesh = hatch::makeSphere(64, 32);
    const auto [lo, hi] = texelAspect(mesh, [](V3 c) { return std::abs(c.y) < 0.1; });
    ASSERT_GT(hi, 0.0) << "no triangles at the equator";
    EXPECT_NEAR(lo, 1.0, 0.02);
    EXPECT_NEAR(hi, 1.0, 0.02);
}

TEST(MeshSphere, SurfaceAreaMatchesTheSphere) {
    const double r = 1.25;
    const MeshData mesh = hatch::makeSphere(64, 32, float(r));
    EXPECT_NEAR(surfaceArea(mesh) / (4.0 * kPi * r * r), 1.0, 0.01);
}

TEST(MeshSphere, ComputeNormalsReproducesTheGeneratorsNormals) {
    const MeshData reference = hatch::makeSphere();
    MeshData mesh = reference;
    for (Vertex& v : mesh.vertices)
        v.normal[0] = v.normal[1] = v.normal[2] = 0.0f;
    hatch::computeNormals(mesh);
    EXPECT_EQ(hatch::validateMesh(mesh), "");
    EXPECT_LT(maxNormalDifference(mesh, reference), 1e-2);
}

TEST(MeshSphere, ComputeTangentsReproducesTheGeneratorsTangents) {
    const MeshData reference = hatch::makeSphere();
    MeshData mesh = reference;
    for (Vertex& v : mesh.vertices)
        v.tangent[0] = v.tangent[1] = v.tangent[2] = v.tangent[3] = 0.0f;
    hatch::computeTangents(mesh);
    for (size_t v = 0; v < mesh.vertices.size(); ++v) {
        ASSERT_GT(dot(tangent(mesh.vertices[v]), tangent(reference.vertices[v])), 0.99);
        ASSERT_EQ(mesh.vertices[v].tangent[3], 1.0f);
    }
    expectTangentsFollowUvs(mesh);
}

// --- Torus ------------------------------------------------------------------------------

/// The point of the torus's core circle (radius R in the XZ plane) nearest to p.
V3 nearestCorePoint(V3 p, double majorRadius) {
    return majorRadius * normalize(V3{p.x, 0.0, p.z});
}

TEST(MeshTorus, IsValidWithExpectedCounts) {
    const MeshData small = hatch::makeTorus(5, 4);
    EXPECT_EQ(hatch::validateMesh(small), "");
    EXPECT_EQ(small.vertices.size(), 6u * 5u);
    EXPECT_EQ(hatch::triangleCount(small), 2u * 5u * 4u);

    const MeshData mesh = hatch::makeTorus();
    EXPECT_EQ(hatch::validateMesh(mesh), "");
    EXPECT_EQ(mesh.vertices.size(), 97u * 49u);
    EXPECT_EQ(hatch::triangleCount(mesh), 2u * 96u * 48u);
}

TEST(MeshTorus, NormalsPointAwayFromTheCoreCircle) {
    const double R = 0.7, r = 0.3;
    const MeshData mesh = hatch::makeTorus(96, 48, float(R), float(r));
    for (const Vertex& v : mesh.vertices) {
        const V3 offset = position(v) - nearestCorePoint(position(v), R);
        ASSERT_GT(dot(normal(v), offset), 0.0);
        ASSERT_NEAR(length(offset), r, 1e-5);
        ASSERT_LT(length(normal(v) - (1.0 / r) * offset), 1e-4);
    }
}

TEST(MeshTorus, IsWatertightAndConsistentlyWound) {
    const MeshData mesh = hatch::makeTorus();
    expectWatertight(mesh);
    expectWindingMatchesNormals(mesh);
}

TEST(MeshTorus, TangentsFollowUvs) {
    expectTangentsFollowUvs(hatch::makeTorus());
}

TEST(MeshTorus, UvsRunRoundRTimesOverRWithoutSeamCrossings) {
    const MeshData mesh = hatch::makeTorus(96, 48); // R / r = 0.7 / 0.3: u in [0, 2]
    expectUvBox(mesh, 2.0f, 1.0f);
    EXPECT_LE(maxUvSpan(mesh), 1.0 / 48.0 + 1e-6);
    expectUvBox(hatch::makeTorus(32, 16, 1.0f, 0.25f), 4.0f, 1.0f);
    expectUvBox(hatch::makeTorus(32, 16, 0.5f, 0.4f), 1.0f, 1.0f); // at least 1
}

TEST(MeshTorus, TexelsAreAboutSquareAlongTheCore) {
    // Where the tube is at the core's distance from the axis (its top and bottom), u runs
    // 2πR / 2 per unit and v 2πr: 0.7π against 0.6π.
    const double R = 0.7;
    const MeshData mesh = hatch::makeTorus(96, 48);
    const auto [lo, hi] = texelAspect(mesh, [R](V3 c) {
        return std::abs(std::sqrt(c.x * c.x + c.z * c.z) - R) < 0.03 && c.y > 0;
    });
    ASSERT_GT(hi, 0.0) << "no triangles along the core";
    EXPECT_NEAR(lo, 0.7 / 0.6, 0.1); // the band is a few segments wide
    EXPECT_NEAR(hi, 0.7 / 0.6, 0.1);
}

TEST(MeshTorus, SurfaceAreaMatchesTheTorus) {
    const double R = 0.7, r = 0.3;
    const MeshData mesh = hatch::makeTorus(96, 48, float(R), float(r));
    EXPECT_NEAR(surfaceArea(mesh) / (4.0 * kPi * kPi * R * r), 1.0, 0.01);
}

TEST(MeshTorus, ComputeNormalsReproducesTheGeneratorsNormals) {
    const MeshData reference = hatch::makeTorus();
    MeshData mesh = reference;
    hatch::computeNormals(mesh);
    EXPECT_LT(maxNormalDifference(mesh, reference), 1e-2);
}

// --- Plane ------------------------------------------------------------------------------

TEST(MeshPlane, IsValidWithExpectedCounts) {
    for (uint32_t n : {1u, 4u, 16u}) {
        const MeshData mesh = hatch::makePlane(n);
        EXPECT_EQ(hatch::validateMesh(mesh), "");
        EXPECT_EQ(mesh.vertices.size(), size_t(n + 1) * (n + 1));
        EXPECT_EQ(hatch::triangleCount(mesh), 2u * n * n);
    }
    EXPECT_EQ(hatch::triangleCount(hatch::makePlane(0)), 2u);
}

TEST(MeshPlane, LiesInXzFacingUpWithTheGivenSize) {
    const MeshData mesh = hatch::makePlane(4, 3.0f);
    for (const Vertex& v : mesh.vertices) {
        EXPECT_EQ(v.position[1], 0.0f);
        EXPECT_LE(std::abs(v.position[0]), 1.5f);
        EXPECT_LE(std::abs(v.position[2]), 1.5f);
        EXPECT_EQ(normal(v).y, 1.0);
    }
    EXPECT_NEAR(surfaceArea(mesh), 9.0, 1e-5);
    expectWindingMatchesNormals(mesh);
    expectTangentsFollowUvs(mesh);
    expectUvBox(mesh, 1.0f, 1.0f);
}

TEST(MeshPlane, IsOneConsistentlyWoundSheetWithAnOpenBorder) {
    const uint32_t n = 5;
    const MeshData mesh = hatch::makePlane(n);
    const auto edges = directedEdges(mesh, weld(mesh));
    size_t border = 0;
    for (const auto& [edge, count] : edges) {
        ASSERT_EQ(count, 1);
        if (edges.find({edge.second, edge.first}) == edges.end())
            ++border;
    }
    EXPECT_EQ(border, 4u * n);
}

TEST(MeshPlane, UvsGrowAlongPlusXAndMinusZ) {
    const MeshData mesh = hatch::makePlane(2, 2.0f);
    for (const Vertex& v : mesh.vertices) {
        EXPECT_FLOAT_EQ(v.uv[0], 0.5f * (v.position[0] + 1.0f));
        EXPECT_FLOAT_EQ(v.uv[1], 0.5f * (1.0f - v.position[2]));
    }
}

// --- Trefoil knot -----------------------------------------------------------------------

/// The centre of each ring of the tube (the vertices sharing one u, the v = 1 seam copy
/// left out): for a regular polygon, its centroid is the curve point.
std::map<float, V3> ringCentres(const MeshData& mesh) {
    std::map<float, std::pair<V3, int>> sums;
    for (const Vertex& v : mesh.vertices) {
        if (v.uv[1] == 1.0f)
            continue;
        auto& [sum, count] = sums[v.uv[0]];
        sum = sum + position(v);
        ++count;
    }
    std::map<float, V3> centres;
    for (const auto& [u, sum] : sums)
        centres[u] = (1.0 / sum.second) * sum.first;
    return centres;
}

TEST(MeshKnot, IsValidWithExpectedCounts) {
    const MeshData small = hatch::makeTrefoilKnot(32, 6);
    EXPECT_EQ(hatch::validateMesh(small), "");
    EXPECT_EQ(small.vertices.size(), 33u * 7u);
    EXPECT_EQ(hatch::triangleCount(small), 2u * 32u * 6u);

    const MeshData mesh = hatch::makeTrefoilKnot();
    EXPECT_EQ(hatch::validateMesh(mesh), "");
    EXPECT_EQ(mesh.vertices.size(), 257u * 25u);
    EXPECT_EQ(hatch::triangleCount(mesh), 2u * 256u * 24u);
}

TEST(MeshKnot, FitsInTheUnitSphere) {
    const MeshData mesh = hatch::makeTrefoilKnot();
    double farthest = 0.0;
    for (const Vertex& v : mesh.vertices)
        farthest = std::max(farthest, length(position(v)));
    EXPECT_LE(farthest, 1.0 + 1e-5);
    EXPECT_GT(farthest, 0.95);
}

TEST(MeshKnot, NormalsPointAwayFromTheCurve) {
    const double r = 0.12;
    const MeshData mesh = hatch::makeTrefoilKnot(256, 24, float(r));
    const std::map<float, V3> centres = ringCentres(mesh);
    ASSERT_EQ(centres.size(), 257u);
    for (const Vertex& v : mesh.vertices) {
        const V3 offset = position(v) - centres.at(v.uv[0]);
        ASSERT_GT(dot(normal(v), offset), 0.0);
        ASSERT_NEAR(length(offset), r, 1e-4);
        ASSERT_LT(length(normal(v) - (1.0 / r) * offset), 1e-3);
    }
}

TEST(MeshKnot, TubeDoesNotTouchItself) {
    // Ring centres farther apart along the curve than a few tube radii are more than a tube
    // diameter apart in space.
    const double r = 0.12;
    const MeshData mesh = hatch::makeTrefoilKnot(256, 24, float(r));
    std::vector<V3> curve;
    for (const auto& [u, centre] : ringCentres(mesh))
        curve.push_back(centre);
    curve.pop_back(); // the closing ring repeats the first
    const size_t n = curve.size();
    double curveLength = 0.0;
    for (size_t i = 0; i < n; ++i)
        curveLength += length(curve[(i + 1) % n] - curve[i]);
    for (size_t i = 0; i < n; ++i) {
        for (size_t j = i + 1; j < n; ++j) {
            const size_t steps = std::min(j - i, n - (j - i));
            if (double(steps) * curveLength / double(n) < 4.0 * r)
                continue;
            ASSERT_GT(length(curve[i] - curve[j]), 2.0 * r) << i << " " << j;
        }
    }
}

TEST(MeshKnot, IsWatertightAndConsistentlyWound) {
    const MeshData mesh = hatch::makeTrefoilKnot();
    expectWatertight(mesh);
    expectWindingMatchesNormals(mesh);
}

TEST(MeshKnot, FrameDoesNotFlipOrTwistSuddenly) {
    const uint32_t segments = 256, around = 24;
    const MeshData mesh = hatch::makeTrefoilKnot(segments, around);
    for (uint32_t i = 0; i < segments; ++i)
        for (uint32_t j = 0; j <= around; ++j) {
            const Vertex& a = mesh.vertices[i * (around + 1) + j];
            const Vertex& b = mesh.vertices[(i + 1) * (around + 1) + j];
            ASSERT_GT(dot(normal(a), normal(b)), 0.95) << "ring " << i << " vertex " << j;
        }
}

TEST(MeshKnot, TangentsFollowUvs) {
    expectTangentsFollowUvs(hatch::makeTrefoilKnot());
}

TEST(MeshKnot, UvsRunAlongTheCurveWithSquareTexels) {
    const MeshData mesh = hatch::makeTrefoilKnot();
    const UvBox box = uvBox(mesh);
    EXPECT_FLOAT_EQ(box.minU, 0.0f);
    EXPECT_GE(box.maxU, 1.0f);
    EXPECT_EQ(box.maxU, std::round(box.maxU)) << "u range is a whole number of repeats";
    EXPECT_FLOAT_EQ(box.minV, 0.0f);
    EXPECT_FLOAT_EQ(box.maxV, 1.0f);
    EXPECT_LE(maxUvSpan(mesh), double(box.maxU) / 256.0 + 1e-4);

    // |dP/du| / |dP/dv| is 1 for square texels; the tube's inner side is shorter.
    double ratioSum = 0.0;
    for (size_t t = 0; t < hatch::triangleCount(mesh); ++t) {
        const auto [dPdu, dPdv] = uvGradients(mesh, t);
        const double ratio = length(dPdu) / length(dPdv);
        ASSERT_GT(ratio, 0.5);
        ASSERT_LT(ratio, 2.0);
        ratioSum += ratio;
    }
    EXPECT_NEAR(ratioSum / double(hatch::triangleCount(mesh)), 1.0, 0.1);
}

TEST(MeshKnot, LargeTessellationIsCheapAndValid) {
    const MeshData mesh = hatch::makeTrefoilKnot(1024, 32);
    EXPECT_GE(hatch::triangleCount(mesh), 50000u);
    EXPECT_EQ(hatch::validateMesh(mesh), "");
    expectWatertight(mesh);
}

// --- computeTangents fallbacks ----------------------------------------------------------

TEST(MeshTangents, MirroredUvsGiveNegativeHandedness) {
    MeshData mesh = hatch::makePlane(2);
    for (Vertex& v : mesh.vertices)
        v.uv[0] = 1.0f - v.uv[0];
    // Mirroring u flips the winding in uv space; the geometry and normals stay.
    hatch::computeTangents(mesh);
    for (const Vertex& v : mesh.vertices) {
        EXPECT_NEAR(length(tangent(v) - V3{-1.0, 0.0, 0.0}), 0.0, 1e-6);
        EXPECT_EQ(v.tangent[3], -1.0f);
    }
    expectTangentsFollowUvs(mesh);
}

void expectPerpendicularUnitTangents(const MeshData& mesh) {
    for (const Vertex& v : mesh.vertices) {
        ASSERT_TRUE(std::isfinite(v.tangent[0]) && std::isfinite(v.tangent[1]) &&
                    std::isfinite(v.tangent[2]));
        ASSERT_NEAR(length(tangent(v)), 1.0, 1e-5);
        ASSERT_NEAR(dot(tangent(v), normal(v)), 0.0, 1e-5);
        ASSERT_EQ(v.tangent[3], 1.0f);
    }
}

TEST(MeshTangents, DegenerateUvsFallBackToAPerpendicular) {
    MeshData mesh = hatch::makeSphere(16, 8);
    for (Vertex& v : mesh.vertices)
        v.uv[0] = v.uv[1] = 0.25f;
    hatch::computeTangents(mesh);
    expectPerpendicularUnitTangents(mesh);
}

TEST(MeshTangents, MeshesWithoutUvsGetPerpendicularTangents) {
    MeshData mesh = hatch::makeTorus(12, 8);
    mesh.hasUvs = false;
    for (Vertex& v : mesh.vertices)
        v.uv[0] = v.uv[1] = std::numeric_limits<float>::quiet_NaN();
    hatch::computeTangents(mesh);
    expectPerpendicularUnitTangents(mesh);
    EXPECT_EQ(hatch::validateMesh(mesh), "") << "uvs are not checked without hasUvs";
}

// --- validateMesh -----------------------------------------------------------------------

MeshData oneTriangle() {
    MeshData mesh;
    mesh.vertices = {Vertex{{0, 0, 0}, {0, 0, 1}, {0, 0}, {1, 0, 0, 1}},
                     Vertex{{1, 0, 0}, {0, 0, 1}, {1, 0}, {1, 0, 0, 1}},
                     Vertex{{0, 1, 0}, {0, 0, 1}, {0, 1}, {1, 0, 0, 1}}};
    mesh.indices = {0, 1, 2};
    return mesh;
}

void expectRejected(const MeshData& mesh, const std::string& mentions) {
    const std::string problem = hatch::validateMesh(mesh);
    EXPECT_NE(problem.find(mentions), std::string::npos)
        << "problem \"" << problem << "\" should mention \"" << mentions << "\"";
    EXPECT_EQ(problem.find('\n'), std::string::npos) << "one line";
}

TEST(MeshValidate, AcceptsAGoodTriangle) {
    EXPECT_EQ(hatch::validateMesh(oneTriangle()), "");
    MeshData almostUnit = oneTriangle();
    almostUnit.vertices[1].normal[2] = 1.0005f;
    EXPECT_EQ(hatch::validateMesh(almostUnit), "");
}

TEST(MeshValidate, RejectsEmptyMeshes) {
    expectRejected(MeshData{}, "empty");
    MeshData noIndices = oneTriangle();
    noIndices.indices.clear();
    expectRejected(noIndices, "empty");
    MeshData noVertices = oneTriangle();
    noVertices.vertices.clear();
    expectRejected(noVertices, "empty");
}

TEST(MeshValidate, RejectsIndexCountsNotAMultipleOfThree) {
    MeshData mesh = oneTriangle();
    mesh.indices.push_back(0);
    expectRejected(mesh, "multiple of 3");
}

TEST(MeshValidate, RejectsIndicesOutOfRange) {
    MeshData mesh = oneTriangle();
    mesh.indices[2] = 3;
    expectRejected(mesh, "out of range");
}

TEST(MeshValidate, RejectsNonFinitePositionsAndNormals) {
    const float nan = std::numeric_limits<float>::quiet_NaN();
    const float inf = std::numeric_limits<float>::infinity();
    MeshData nanPosition = oneTriangle();
    nanPosition.vertices[1].position[0] = nan;
    expectRejected(nanPosition, "non-finite position");
    MeshData infPosition = oneTriangle();
    infPosition.vertices[2].position[1] = -inf;
    expectRejected(infPosition, "non-finite position");
    MeshData nanNormal = oneTriangle();
    nanNormal.vertices[0].normal[2] = nan;
    expectRejected(nanNormal, "non-finite normal");
    MeshData infNormal = oneTriangle();
    infNormal.vertices[0].normal[0] = inf;
    expectRejected(infNormal, "non-finite normal");
    MeshData nanUv = oneTriangle();
    nanUv.vertices[0].uv[1] = nan;
    expectRejected(nanUv, "non-finite uv");
}

TEST(MeshValidate, RejectsNonUnitNormals) {
    MeshData longNormal = oneTriangle();
    longNormal.vertices[1].normal[2] = 1.01f;
    expectRejected(longNormal, "not unit");
    MeshData zeroNormal = oneTriangle();
    zeroNormal.vertices[2].normal[2] = 0.0f;
    expectRejected(zeroNormal, "not unit");
}

// --- computeNormals details -------------------------------------------------------------

TEST(MeshNormals, AreAngleWeightedAndSkipDegenerateFaces) {
    // Two faces meeting at vertex 0 at right angles: a big one facing +Z and a small one
    // facing +X. Area weighting would favour +Z four to one.
    MeshData mesh;
    mesh.vertices.resize(5, Vertex{{0, 0, 0}, {0, 0, 0}, {0, 0}, {0, 0, 0, 0}});
    auto set = [&](uint32_t v, float x, float y, float z) {
        mesh.vertices[v].position[0] = x;
        mesh.vertices[v].position[1] = y;
        mesh.vertices[v].position[2] = z;
    };
    set(1, 2, 0, 0);
    set(2, 0, 2, 0);
    set(3, 0, 1, 0);
    set(4, 0, 0, 1);
    mesh.indices = {0, 1, 2, 0, 3, 4};
    hatch::computeNormals(mesh);
    EXPECT_EQ(hatch::validateMesh(mesh), "");
    EXPECT_LT(length(normal(mesh.vertices[0]) - normalize(V3{1.0, 0.0, 1.0})), 1e-6);
    EXPECT_LT(length(normal(mesh.vertices[1]) - V3{0.0, 0.0, 1.0}), 1e-6);

    // A vertex used by no face, and a collapsed face, still get a unit normal.
    MeshData degenerate = oneTriangle();
    degenerate.vertices.push_back(degenerate.vertices[0]);
    degenerate.indices = {0, 0, 0};
    hatch::computeNormals(degenerate);
    EXPECT_EQ(hatch::validateMesh(degenerate), "");
}

} // namespace
