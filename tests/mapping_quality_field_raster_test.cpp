// The mapping-quality CPU rasteriser: coverage, the projected arms of the field, depth order and
// back faces, on planes whose screen image is known.
#include "hatch/mapping_quality/screen_field.hpp"

#include "hatch/offscreen.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace hatch::mapping_quality {
namespace {

constexpr uint32_t kSize = 128;

/// Straight down from +Y onto the XZ plane, screen up = -Z, so +X is screen right.
Camera topCamera() {
    Camera camera;
    const Mat4 view = lookAt({0, 3, 0}, {0, 0, 0}, {0, 0, -1});
    const Mat4 projection = perspective(0.8f, 1.0f, 0.5f, 10.0f);
    std::copy(view.begin(), view.end(), camera.view);
    std::copy(projection.begin(), projection.end(), camera.projection);
    camera.position[1] = 3;
    return camera;
}

size_t coveredPixels(const ScreenField& field) {
    return size_t(std::count(field.mask.covered.begin(), field.mask.covered.end(), 1));
}

double degrees(float radians) {
    return double(radians) * 180.0 / std::numbers::pi;
}

TEST(MappingQualityFieldRaster, PlaneSeenFromAbove) {
    const MeshData plane = makePlane(4, 2.0f);
    // The field along +X rotated 30° towards -Z (screen up): 30° above screen right, which is
    // -30° in image axes (y down), i.e. 150°.
    const float a = 30.0f * std::numbers::pi_v<float> / 180.0f;
    const std::vector<std::array<float, 3>> directions(plane.vertices.size(),
                                                       {std::cos(a), 0, -std::sin(a)});
    const FieldMesh mesh{&plane, directions, {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}};
    const ScreenField field = rasteriseField(std::span(&mesh, 1), topCamera(), kSize, kSize);

    // The plane's side 2 at distance 3 with a 0.8 rad field of view: 2 / (2·3·tan 0.4) of the
    // image's width.
    const double side = 2.0 / (2 * 3 * std::tan(0.4)) * kSize;
    EXPECT_NEAR(double(coveredPixels(field)), side * side, 0.03 * side * side);
    const size_t centre = size_t(kSize / 2) * kSize + kSize / 2;
    ASSERT_EQ(field.mask.covered[centre], 1);
    ASSERT_TRUE(field.hasField(kSize / 2, kSize / 2));
    EXPECT_NEAR(degrees(field.angleA[centre]), 150.0, 0.5);
    EXPECT_NEAR(degrees(field.angleB[centre]), 60.0, 0.5); // n × d: the other arm of the cross
    EXPECT_FALSE(field.hasField(0, 0));                    // the corner is off the plane
}

TEST(MappingQualityFieldRaster, BackFacesAreCulledUnlessDoubleSided) {
    MeshData plane = makePlane(2, 2.0f);
    for (size_t t = 0; t + 2 < plane.indices.size(); t += 3)
        std::swap(plane.indices[t + 1], plane.indices[t + 2]); // now facing -Y, away from us
    FieldMesh mesh{&plane, {}, {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}};
    EXPECT_EQ(coveredPixels(rasteriseField(std::span(&mesh, 1), topCamera(), kSize, kSize)), 0u);
    mesh.doubleSided = true;
    const ScreenField both = rasteriseField(std::span(&mesh, 1), topCamera(), kSize, kSize);
    EXPECT_GT(coveredPixels(both), size_t(kSize) * kSize / 4);
    EXPECT_FALSE(both.hasField(kSize / 2, kSize / 2)); // no directions given: coverage only
}

TEST(MappingQualityFieldRaster, NearerSurfaceWins) {
    const MeshData plane = makePlane(2, 2.0f);
    const std::vector<std::array<float, 3>> alongX(plane.vertices.size(), {1, 0, 0});
    const std::vector<std::array<float, 3>> alongZ(plane.vertices.size(), {0, 0, 1});
    // A small plane raised towards the camera over a large one; drawn first, it must still win.
    const FieldMesh raised{
        &plane, alongZ, {0.25f, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0.25f, 0, 0, 1, 0, 1}};
    const FieldMesh ground{&plane, alongX, {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}};
    const FieldMesh meshes[] = {raised, ground};
    const ScreenField field = rasteriseField(meshes, topCamera(), kSize, kSize);
    const size_t centre = size_t(kSize / 2) * kSize + kSize / 2;
    EXPECT_NEAR(degrees(field.angleA[centre]), 90.0, 0.5);                 // +Z is screen down
    const size_t edge = size_t(kSize / 2) * kSize + kSize / 2 + kSize / 4; // off the small one
    EXPECT_NEAR(std::fmod(degrees(field.angleA[edge]) + 90.0, 180.0) - 90.0, 0.0, 0.5);
}

} // namespace
} // namespace hatch::mapping_quality
