// measureUvQuality: the library's procedural meshes (good UVs) pass; stretched, atlased at
// mixed scales, degenerate and flipped layouts are detected, and the first three make
// TextureMapping::Auto fall back to triplanar (UvQuality::fitForAuto).
#include "hatch/mesh.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace hatch;

namespace {

TEST(UvQuality, ProceduralMeshesHaveGoodUvs) {
    for (const auto& [name, mesh] :
         {std::pair{"plane", makePlane(8)}, std::pair{"sphere", makeSphere()},
          std::pair{"torus", makeTorus()}, std::pair{"knot", makeTrefoilKnot()}}) {
        const UvQuality q = measureUvQuality(mesh);
        SCOPED_TRACE(name);
        EXPECT_EQ(q.triangles, triangleCount(mesh));
        EXPECT_EQ(q.measured, q.triangles);
        EXPECT_EQ(q.degenerate, 0u);
        EXPECT_EQ(q.flipped, 0u);
        EXPECT_NEAR(q.medianStretch, 1.0f, 0.15f);
        EXPECT_LT(q.p90Stretch, 1.5f);
        EXPECT_LE(q.anisotropicArea, 0.15f);
        EXPECT_TRUE(q.fitForAuto);
    }
    const UvQuality plane = measureUvQuality(makePlane(4, 2.0f));
    EXPECT_NEAR(plane.medianScale, 2.0f, 1e-5f) << "2 surface units per UV unit";
    EXPECT_NEAR(plane.medianAnisotropy, 1.0f, 1e-5f);
}

TEST(UvQuality, StretchedUvsAreUnfitForAuto) {
    MeshData mesh = makePlane(8);
    for (Vertex& v : mesh.vertices)
        v.uv[0] *= 5; // strokes five times narrower along u than along v
    const UvQuality q = measureUvQuality(mesh);
    EXPECT_NEAR(q.medianAnisotropy, 5.0f, 1e-3f);
    EXPECT_NEAR(q.anisotropicArea, 1.0f, 1e-6f);
    EXPECT_FALSE(q.fitForAuto);
}

TEST(UvQuality, AtlasOfMixedScalesIsUnfitForAuto) {
    // Half the plane (x > 0) packed into an island 8 times smaller: an atlas of mixed scales,
    // every triangle with its own vertices.
    MeshData atlas = makePlane(8);
    atlas.indices.clear();
    atlas.vertices.clear();
    const MeshData plain = makePlane(8);
    for (size_t t = 0; t < plain.indices.size(); t += 3) {
        float cx = 0;
        for (size_t k = 0; k < 3; ++k)
            cx += plain.vertices[plain.indices[t + k]].position[0];
        for (size_t k = 0; k < 3; ++k) {
            Vertex v = plain.vertices[plain.indices[t + k]];
            if (cx > 0) {
                v.uv[0] /= 8;
                v.uv[1] /= 8;
            }
            atlas.indices.push_back(uint32_t(atlas.vertices.size()));
            atlas.vertices.push_back(v);
        }
    }
    const UvQuality q = measureUvQuality(atlas);
    EXPECT_NEAR(q.offScaleArea, 0.5f, 1e-6f);
    EXPECT_GT(q.p90Stretch, 4.0f);
    EXPECT_FALSE(q.fitForAuto);
    EXPECT_EQ(q.flipped, 0u);
}

TEST(UvQuality, DegenerateAndFlippedTrianglesAreCounted) {
    MeshData mesh = makePlane(4); // 32 triangles
    // Triangle 0 collapses in UV; triangles 1..4 are mirrored (u -> 1 - u) each on its own.
    std::vector<Vertex> split;
    std::vector<uint32_t> indices;
    for (size_t t = 0; t < mesh.indices.size(); t += 3)
        for (size_t k = 0; k < 3; ++k) {
            Vertex v = mesh.vertices[mesh.indices[t + k]];
            if (t / 3 == 0)
                v.uv[0] = v.uv[1] = 0.25f;
            else if (t / 3 <= 4)
                v.uv[0] = 1 - v.uv[0];
            indices.push_back(uint32_t(split.size()));
            split.push_back(v);
        }
    mesh.vertices = split;
    mesh.indices = indices;
    const UvQuality q = measureUvQuality(mesh);
    EXPECT_EQ(q.degenerate, 1u);
    EXPECT_NEAR(q.degenerateArea, 1.0f / 32, 1e-6f);
    EXPECT_EQ(q.flipped, 4u);
    EXPECT_NEAR(q.flippedArea, 4.0f / 32, 1e-6f);
    EXPECT_TRUE(q.fitForAuto) << "mirrored triangles alone keep the UVs";

    MeshData none = makePlane(2);
    none.hasUvs = false;
    const UvQuality without = measureUvQuality(none);
    EXPECT_EQ(without.triangles, 8u);
    EXPECT_FALSE(without.fitForAuto);
}

} // namespace
