// hatch::form::computeDirectionField on surfaces whose principal directions are known: the
// field follows a cylinder's rulings and circles and a torus's two families of circles, and
// stays unit, tangent and finite where curvature says nothing (plane, sphere) and on awkward
// input (seams, boundaries, several components, degenerate triangles, unused vertices).
#include "hatch/form/direction_field.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <numbers>

namespace {

using hatch::MeshData;
using hatch::form::computeDirectionField;
using Dir = std::array<float, 3>;

double dot(const Dir& a, const float b[3]) {
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

/// The angle in degrees between the cross through `d` and the nearest of the two directions
/// `along` and n × along (4-fold symmetric: 0 … 45).
double crossAngleDegrees(const Dir& d, const float along[3]) {
    const double c = std::clamp(std::abs(dot(d, along)), 0.0, 1.0);
    const double angle = std::acos(c) * 180.0 / std::numbers::pi; // 0 … 90
    return std::min(angle, 90.0 - angle);
}

/// An open cylinder around Y (radius r, height h), u seam duplicated; tangents along the
/// circles.
MeshData makeCylinder(uint32_t around, uint32_t along, float r, float h) {
    MeshData m;
    for (uint32_t j = 0; j <= along; ++j)
        for (uint32_t i = 0; i <= around; ++i) {
            const float a = 2.0f * std::numbers::pi_v<float> * float(i) / float(around);
            hatch::Vertex v{};
            v.position[0] = r * std::cos(a);
            v.position[1] = h * (float(j) / float(along) - 0.5f);
            v.position[2] = -r * std::sin(a);
            v.normal[0] = std::cos(a);
            v.normal[2] = -std::sin(a);
            v.uv[0] = float(i) / float(around);
            v.uv[1] = float(j) / float(along);
            v.tangent[0] = -std::sin(a);
            v.tangent[2] = -std::cos(a);
            v.tangent[3] = 1;
            m.vertices.push_back(v);
        }
    const uint32_t row = around + 1;
    for (uint32_t j = 0; j < along; ++j)
        for (uint32_t i = 0; i < around; ++i) {
            const uint32_t a = j * row + i, b = a + 1, c = a + row, d = c + 1;
            m.indices.insert(m.indices.end(), {a, b, d, a, d, c});
        }
    return m;
}

/// A fallback axis that neither surface's principal directions follow, so alignment can only
/// come from curvature.
hatch::form::DirectionFieldOptions tiltedFallback() {
    hatch::form::DirectionFieldOptions options;
    options.fallbackAxis = {0.8f, 0.5f, 0.3f};
    return options;
}

void expectUnitTangentFinite(const MeshData& mesh, const hatch::form::DirectionField& field) {
    ASSERT_EQ(field.directions.size(), mesh.vertices.size());
    for (size_t v = 0; v < mesh.vertices.size(); ++v) {
        const Dir& d = field.directions[v];
        ASSERT_TRUE(std::isfinite(d[0]) && std::isfinite(d[1]) && std::isfinite(d[2])) << v;
        EXPECT_NEAR(std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]), 1.0, 1e-4) << v;
        EXPECT_NEAR(dot(d, mesh.vertices[v].normal), 0.0, 1e-4) << v;
    }
}

TEST(FormDirectionField, FollowsTheCylindersRulingsAndCircles) {
    const MeshData cylinder = makeCylinder(64, 24, 0.3f, 1.5f);
    auto field = computeDirectionField(cylinder, tiltedFallback());
    ASSERT_TRUE(field) << field.error().message;
    expectUnitTangentFinite(cylinder, *field);
    double worst = 0;
    for (size_t v = 0; v < cylinder.vertices.size(); ++v)
        worst =
            std::max(worst, crossAngleDegrees(field->directions[v], cylinder.vertices[v].tangent));
    std::printf("cylinder: worst %.2f degrees\n", worst);
    EXPECT_LT(worst, 3.0) << "the field should run along the circles and rulings";
    const uint32_t row = 65;
    EXPECT_GT(field->anisotropy[row * 12], 1.0);
}

TEST(FormDirectionField, FollowsTheTorussCircles) {
    const MeshData torus = hatch::makeTorus(96, 48);
    auto field = computeDirectionField(torus, tiltedFallback());
    ASSERT_TRUE(field) << field.error().message;
    expectUnitTangentFinite(torus, *field);
    double sum = 0, worst = 0;
    for (size_t v = 0; v < torus.vertices.size(); ++v) {
        const double a = crossAngleDegrees(field->directions[v], torus.vertices[v].tangent);
        sum += a;
        worst = std::max(worst, a);
    }
    std::printf("torus: mean %.2f, worst %.2f degrees\n", sum / double(torus.vertices.size()),
                worst);
    EXPECT_LT(sum / double(torus.vertices.size()), 2.0);
    EXPECT_LT(worst, 6.0);
}

TEST(FormDirectionField, SphereSeamCopiesShareOneCross) {
    // Seam copies share a position, so they must carry the same cross.
    const MeshData sphere = hatch::makeSphere(48, 24);
    auto field = computeDirectionField(sphere);
    ASSERT_TRUE(field) << field.error().message;
    expectUnitTangentFinite(sphere, *field);
    for (size_t a = 0; a < sphere.vertices.size(); ++a)
        for (size_t b = a + 1; b < std::min(sphere.vertices.size(), a + 80); ++b)
            if (std::equal(sphere.vertices[a].position, sphere.vertices[a].position + 3,
                           sphere.vertices[b].position) &&
                std::abs(sphere.vertices[a].position[1]) < 0.99f) {
                const float* other = field->directions[b].data();
                EXPECT_LT(crossAngleDegrees(field->directions[a], other), 0.5) << a << " " << b;
            }
}

TEST(FormDirectionField, FlatPlaneGetsTheFallbackAxisEverywhere) {
    const MeshData plane = hatch::makePlane(16);
    hatch::form::DirectionFieldOptions options;
    options.fallbackAxis = {1, 0, 0};
    auto field = computeDirectionField(plane, options);
    ASSERT_TRUE(field) << field.error().message;
    expectUnitTangentFinite(plane, *field);
    const float x[3] = {1, 0, 0};
    for (const Dir& d : field->directions)
        EXPECT_LT(crossAngleDegrees(d, x), 0.5);
    for (float a : field->anisotropy)
        EXPECT_LT(a, 1e-3f);
}

TEST(FormDirectionField, AwkwardInputStaysFinite) {
    // Two components (a sphere and a shifted plane), a degenerate triangle and a vertex that
    // no triangle uses.
    MeshData mesh = hatch::makeSphere(24, 12);
    MeshData plane = hatch::makePlane(4);
    const uint32_t base = uint32_t(mesh.vertices.size());
    for (hatch::Vertex v : plane.vertices) {
        v.position[0] += 3.0f;
        mesh.vertices.push_back(v);
    }
    for (uint32_t i : plane.indices)
        mesh.indices.push_back(base + i);
    mesh.indices.insert(mesh.indices.end(), {base, base, base + 1}); // degenerate
    mesh.vertices.push_back(plane.vertices[0]);                      // unused
    auto field = computeDirectionField(mesh);
    ASSERT_TRUE(field) << field.error().message;
    expectUnitTangentFinite(mesh, *field);
}

TEST(FormDirectionField, RejectsBadInput) {
    MeshData empty;
    auto a = computeDirectionField(empty);
    ASSERT_FALSE(a);
    EXPECT_EQ(a.error().code, hatch::ErrorCode::InvalidArgument);
    hatch::form::DirectionFieldOptions options;
    options.smoothness = 0;
    EXPECT_FALSE(computeDirectionField(hatch::makePlane(), options));
    options = {};
    options.fallbackAxis = {0, 0, 0};
    EXPECT_FALSE(computeDirectionField(hatch::makePlane(), options));
}

} // namespace
