// hatch::form::buildStrokeMapping: the lapped-patch parameterisation's invariants on meshes
// with known geometry: it covers every vertex, its dominant patch has uniform scale (stretch
// near 1 everywhere) and its x axis runs along the cross field; skins and attributes are
// carried through the vertex splits; bad options are refused.
#include "hatch/form/stroke_mapping.hpp"
#include "hatch/form/stroke_mapping_cache.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <numbers>
#include <vector>

namespace {

using hatch::MeshData;

struct V2 {
    double x, y;
};
struct V3 {
    double x, y, z;
    V3 operator-(const V3& o) const { return {x - o.x, y - o.y, z - o.z}; }
    V3 operator*(double s) const { return {x * s, y * s, z * s}; }
    V3 operator+(const V3& o) const { return {x + o.x, y + o.y, z + o.z}; }
    double dot(const V3& o) const { return x * o.x + y * o.y + z * o.z; }
    V3 cross(const V3& o) const {
        return {y * o.z - z * o.y, z * o.x - x * o.z, x * o.y - y * o.x};
    }
    double norm() const { return std::sqrt(dot(*this)); }
};
V3 pos(const hatch::Vertex& v) {
    return {v.position[0], v.position[1], v.position[2]};
}

struct TriangleMeasure {
    double stretchMin, stretchMax; ///< singular values of the dominant slot's Jacobian
    double angleDegrees;           ///< its x axis against the field's cross, 0 … 45
};

double median(std::vector<double> v) {
    std::nth_element(v.begin(), v.begin() + long(v.size() / 2), v.end());
    return v[v.size() / 2];
}
double quantile(std::vector<double> v, double q) {
    std::sort(v.begin(), v.end());
    return v[size_t(q * double(v.size() - 1))];
}

std::vector<TriangleMeasure> measure(const hatch::form::StrokeMapping& mapping) {
    const MeshData& m = mapping.mesh;
    std::vector<TriangleMeasure> out;
    for (size_t t = 0; t + 2 < m.indices.size(); t += 3) {
        const uint32_t i[3] = {m.indices[t], m.indices[t + 1], m.indices[t + 2]};
        const V3 p0 = pos(m.vertices[i[0]]), e1 = pos(m.vertices[i[1]]) - p0,
                 e2 = pos(m.vertices[i[2]]) - p0;
        const V3 n = e1.cross(e2);
        if (n.norm() < 1e-12)
            continue;
        const V3 a = e1 * (1.0 / e1.norm()), b = (n * (1.0 / n.norm())).cross(a);
        double w[2] = {0, 0};
        for (uint32_t k : i)
            for (int s = 0; s < 2; ++s)
                w[s] += m.patchCoords[k].weights[s];
        const int s = w[1] > w[0] ? 1 : 0;
        auto c = [&](int k) {
            const auto& pc = m.patchCoords[i[k]].coords;
            return V2{pc[2 * s], pc[2 * s + 1]};
        };
        // J = C P^-1 with P the edges in the triangle's frame, C the edges in patch coordinates.
        const double P[2][2] = {{e1.dot(a), e2.dot(a)}, {e1.dot(b), e2.dot(b)}};
        const double C[2][2] = {{c(1).x - c(0).x, c(2).x - c(0).x},
                                {c(1).y - c(0).y, c(2).y - c(0).y}};
        const double det = P[0][0] * P[1][1] - P[0][1] * P[1][0];
        const double Pi[2][2] = {{P[1][1] / det, -P[0][1] / det}, {-P[1][0] / det, P[0][0] / det}};
        double J[2][2];
        for (int r = 0; r < 2; ++r)
            for (int q = 0; q < 2; ++q)
                J[r][q] = C[r][0] * Pi[0][q] + C[r][1] * Pi[1][q];
        // Singular values of a 2x2 matrix.
        const double e = (J[0][0] + J[1][1]) / 2, f = (J[0][0] - J[1][1]) / 2,
                     g = (J[1][0] + J[0][1]) / 2, h = (J[1][0] - J[0][1]) / 2;
        const double qq = std::hypot(e, h), rr = std::hypot(f, g);
        TriangleMeasure tm{std::abs(qq - rr), qq + rr, 0};
        // The surface direction along which patch x grows and y stays: J^-1 (1, 0).
        const double dj = J[0][0] * J[1][1] - J[0][1] * J[1][0];
        const V3 along = a * (J[1][1] / dj) + b * (-J[1][0] / dj);
        double angle = 0;
        for (uint32_t k : i) {
            const auto& d = mapping.field.directions[mapping.sourceVertex[k]];
            const double cosine =
                std::clamp(std::abs(along.dot({d[0], d[1], d[2]})) / along.norm(), 0.0, 1.0);
            const double deg = std::acos(cosine) * 180.0 / std::numbers::pi;
            angle += std::min(deg, 90.0 - deg) / 3.0;
        }
        tm.angleDegrees = angle;
        out.push_back(tm);
    }
    return out;
}

void expectInvariants(const MeshData& input, const char* name) {
    auto mapping = hatch::form::buildStrokeMapping(input);
    ASSERT_TRUE(mapping) << mapping.error().message;
    const MeshData& m = mapping->mesh;
    EXPECT_EQ(hatch::validateMesh(m), "");
    ASSERT_EQ(m.patchCoords.size(), m.vertices.size());
    EXPECT_EQ(m.indices.size(), input.indices.size());
    EXPECT_LT(m.vertices.size(), 4 * input.vertices.size()) << "splitting should stay local";
    EXPECT_GT(mapping->patchCount, 10u);
    for (size_t v = 0; v < m.vertices.size(); ++v)
        EXPECT_EQ(std::memcmp(&m.vertices[v], &input.vertices[mapping->sourceVertex[v]],
                              sizeof(hatch::Vertex)),
                  0);
    const auto measures = measure(*mapping);
    std::vector<double> lo, hi, angle;
    for (const TriangleMeasure& t : measures) {
        lo.push_back(t.stretchMin);
        hi.push_back(t.stretchMax);
        angle.push_back(t.angleDegrees);
    }
    std::printf("%s: %u patches, %zu -> %zu vertices; stretch median %.3f .. %.3f, 5%% %.3f, "
                "95%% %.3f; field angle median %.2f, 90%% %.2f degrees\n",
                name, mapping->patchCount, input.vertices.size(), m.vertices.size(), median(lo),
                median(hi), quantile(lo, 0.05), quantile(hi, 0.95), median(angle),
                quantile(angle, 0.9));
    EXPECT_NEAR(median(lo), 1.0, 0.1);
    EXPECT_NEAR(median(hi), 1.0, 0.1);
    EXPECT_GT(quantile(lo, 0.05), 0.6);
    EXPECT_LT(quantile(hi, 0.95), 1.5);
    EXPECT_LT(median(angle), 5.0);
    EXPECT_LT(quantile(angle, 0.9), 15.0);
}

TEST(FormStrokeMapping, KnotHasUniformScaleAlongTheField) {
    expectInvariants(hatch::makeTrefoilKnot(256, 24), "knot");
}

TEST(FormStrokeMapping, TorusHasUniformScaleAlongTheField) {
    expectInvariants(hatch::makeTorus(96, 48), "torus");
}

TEST(FormStrokeMapping, SphereHasUniformScaleAlongTheField) {
    expectInvariants(hatch::makeSphere(64, 32), "sphere");
}

/// Where both slots of a vertex have weight (the overlaps where one patch gives way to the
/// next), the median distance between their coordinates, in units of the mesh's size.
double medianSlotMismatch(const hatch::form::StrokeMapping& mapping, double size) {
    std::vector<double> mismatch;
    for (const hatch::VertexPatchCoords& c : mapping.mesh.patchCoords)
        if (c.weights[0] > 0.05f && c.weights[1] > 0.05f)
            mismatch.push_back(
                std::hypot(double(c.coords[0] - c.coords[2]), double(c.coords[1] - c.coords[3])) /
                size);
    EXPECT_GT(mismatch.size(), 100u);
    return median(mismatch);
}

TEST(FormStrokeMapping, PhaseMatchedPatchesContinueTheirNeighbours) {
    // The knot's bounding size is about 3 units; patches are 0.1 of it apart. With phase
    // matching, two patches that overlap agree there to within a fraction of the spacing (the
    // field turns and the flattening bends between their centres); with random offsets they
    // are as far apart as the offsets (up to 8 sizes).
    const MeshData knot = hatch::makeTrefoilKnot(256, 24);
    float lo[3] = {1e9f, 1e9f, 1e9f}, hi[3] = {-1e9f, -1e9f, -1e9f};
    for (const hatch::Vertex& v : knot.vertices)
        for (int k = 0; k < 3; ++k) {
            lo[k] = std::min(lo[k], v.position[k]);
            hi[k] = std::max(hi[k], v.position[k]);
        }
    const double size = std::max({hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]});
    hatch::form::StrokeMappingOptions matched, random;
    random.phaseMatchedPatches = false;
    const auto a = hatch::form::buildStrokeMapping(knot, matched);
    const auto b = hatch::form::buildStrokeMapping(knot, random);
    ASSERT_TRUE(a && b);
    const double matchedMismatch = medianSlotMismatch(*a, size);
    const double randomMismatch = medianSlotMismatch(*b, size);
    std::printf("slot mismatch (median, in sizes): matched %.4f, random %.4f\n", matchedMismatch,
                randomMismatch);
    EXPECT_LT(matchedMismatch, 0.25 * matched.patchSpacing);
    EXPECT_GT(randomMismatch, 1.0);
}

TEST(FormStrokeMapping, TheSeedOnlyShiftsAPhaseMatchedPartsCoordinates) {
    // With phase matching, each patch starts at the coordinates of an earlier one, so the seed
    // (the random offset of a connected part's first patch) moves every coordinate of the part
    // by one constant vector and changes nothing else: the same joins, the TAM's phase
    // elsewhere (docs/form_mapping.md: why the stroke measures are compared over seeds).
    const MeshData torus = hatch::makeTorus(48, 24);
    hatch::form::StrokeMappingOptions one, two;
    two.seed = 2;
    const auto a = hatch::form::buildStrokeMapping(torus, one);
    const auto b = hatch::form::buildStrokeMapping(torus, two);
    ASSERT_TRUE(a && b);
    ASSERT_EQ(a->mesh.indices, b->mesh.indices);
    ASSERT_EQ(a->mesh.patchCoords.size(), b->mesh.patchCoords.size());
    const hatch::VertexPatchCoords &a0 = a->mesh.patchCoords[0], &b0 = b->mesh.patchCoords[0];
    const double shiftX = double(b0.coords[0]) - a0.coords[0];
    const double shiftY = double(b0.coords[1]) - a0.coords[1];
    EXPECT_GT(std::hypot(shiftX, shiftY), 0.01); // the seeds' offsets differ
    double worst = 0;
    for (size_t v = 0; v < a->mesh.patchCoords.size(); ++v) {
        const hatch::VertexPatchCoords &p = a->mesh.patchCoords[v], &q = b->mesh.patchCoords[v];
        EXPECT_EQ(p.weights[0], q.weights[0]);
        EXPECT_EQ(p.weights[1], q.weights[1]);
        for (int slot = 0; slot < 2; ++slot) {
            worst =
                std::max(worst, std::abs(double(q.coords[2 * slot]) - p.coords[2 * slot] - shiftX));
            worst = std::max(
                worst, std::abs(double(q.coords[2 * slot + 1]) - p.coords[2 * slot + 1] - shiftY));
        }
    }
    std::printf("torus: seed 2 - seed 1 shift (%.3f, %.3f), worst deviation %.2e\n", shiftX, shiftY,
                worst);
    EXPECT_LT(worst, 1e-5 * std::max(1.0, std::hypot(shiftX, shiftY))); // float rounding
}

TEST(FormStrokeMapping, SkinIsCarriedThroughSplits) {
    MeshData mesh = hatch::makeSphere(24, 12);
    mesh.jointCount = 2;
    mesh.skin.resize(mesh.vertices.size());
    for (size_t v = 0; v < mesh.vertices.size(); ++v) {
        const float w = mesh.vertices[v].position[1] * 0.5f + 0.5f;
        mesh.skin[v].joints[1] = 1;
        mesh.skin[v].weights[0] = 1 - w;
        mesh.skin[v].weights[1] = w;
    }
    auto mapping = hatch::form::buildStrokeMapping(mesh);
    ASSERT_TRUE(mapping) << mapping.error().message;
    ASSERT_EQ(mapping->mesh.skin.size(), mapping->mesh.vertices.size());
    EXPECT_EQ(mapping->mesh.jointCount, 2u);
    for (size_t v = 0; v < mapping->mesh.vertices.size(); ++v)
        EXPECT_EQ(mapping->mesh.skin[v].weights[1], mesh.skin[mapping->sourceVertex[v]].weights[1]);
}

TEST(FormStrokeMapping, IsDeterministic) {
    const MeshData mesh = hatch::makeTorus(32, 16);
    auto a = hatch::form::buildStrokeMapping(mesh), b = hatch::form::buildStrokeMapping(mesh);
    ASSERT_TRUE(a && b);
    ASSERT_EQ(a->mesh.patchCoords.size(), b->mesh.patchCoords.size());
    EXPECT_EQ(std::memcmp(a->mesh.patchCoords.data(), b->mesh.patchCoords.data(),
                          a->mesh.patchCoords.size() * sizeof(hatch::VertexPatchCoords)),
              0);
}

/// The fragment shader's blend share of weight `other` against `kept` (weights^16, normalised).
double blendShare(double kept, double other) {
    const double a = std::pow(kept, 16.0), b = std::pow(other, 16.0);
    return a + b > 0 ? b / (a + b) : 0.0;
}

bool sameCoords(const hatch::VertexPatchCoords& a, int slotA, const hatch::VertexPatchCoords& b,
                int slotB) {
    return a.coords[2 * slotA] == b.coords[2 * slotB] &&
           a.coords[2 * slotA + 1] == b.coords[2 * slotB + 1];
}

/// Single-slot triangles (second weight exactly 0 at every corner) against the same mapping
/// with two slots everywhere (singleSlotShare 0): they keep one of its slots unchanged and the
/// slot they drop has a blend share below the bound at every corner (so, the weights being
/// linear, everywhere on the triangle); two-slot triangles are unchanged; the flag is the same
/// at all corners of a triangle, so the renderer may read it from any of them.
void expectNegligibleDroppedShare(const MeshData& input, const char* name, double minDropped) {
    hatch::form::StrokeMappingOptions both;
    both.singleSlotShare = 0;
    hatch::form::StrokeMappingOptions one;
    one.singleSlotShare = hatch::form::kSingleSlotShareInvisible;
    auto reference = hatch::form::buildStrokeMapping(input, both);
    auto mapping = hatch::form::buildStrokeMapping(input, one);
    ASSERT_TRUE(reference && mapping);
    const MeshData &r = reference->mesh, &m = mapping->mesh;
    ASSERT_EQ(r.indices.size(), m.indices.size());
    size_t single = 0, dropped = 0, twoSlotReference = 0;
    double worstShare = 0;
    for (size_t t = 0; t + 2 < m.indices.size(); t += 3) {
        int zeros = 0, referenceZeros = 0;
        for (int k = 0; k < 3; ++k) {
            zeros += m.patchCoords[m.indices[t + k]].weights[1] == 0 ? 1 : 0;
            referenceZeros += r.patchCoords[r.indices[t + k]].weights[1] == 0 ? 1 : 0;
        }
        ASSERT_TRUE(zeros == 0 || zeros == 3) << name << " triangle " << t / 3;
        ASSERT_TRUE(referenceZeros == 0 || referenceZeros == 3) << name << " triangle " << t / 3;
        twoSlotReference += referenceZeros == 0 ? 1 : 0;
        if (zeros == 0 || referenceZeros == 3) { // unchanged
            for (int k = 0; k < 3; ++k)
                EXPECT_EQ(std::memcmp(&m.patchCoords[m.indices[t + k]],
                                      &r.patchCoords[r.indices[t + k]],
                                      sizeof(hatch::VertexPatchCoords)),
                          0)
                    << name << " triangle " << t / 3;
            single += zeros == 3 ? 1 : 0;
            continue;
        }
        ++single;
        ++dropped;
        // Which reference slot was kept: the one whose coordinates slot 0 now has.
        int kept = -1;
        for (int s = 0; s < 2 && kept < 0; ++s) {
            bool all = true;
            for (int k = 0; k < 3; ++k)
                all = all && sameCoords(m.patchCoords[m.indices[t + k]], 0,
                                        r.patchCoords[r.indices[t + k]], s);
            kept = all ? s : -1;
        }
        ASSERT_GE(kept, 0) << name << " triangle " << t / 3 << " keeps neither slot";
        for (int k = 0; k < 3; ++k) {
            const hatch::VertexPatchCoords &now = m.patchCoords[m.indices[t + k]],
                                           &before = r.patchCoords[r.indices[t + k]];
            EXPECT_EQ(now.weights[0], before.weights[kept]);
            EXPECT_GT(now.weights[0], 0.0f);
            const double share = blendShare(before.weights[kept], before.weights[1 - kept]);
            worstShare = std::max(worstShare, share);
            EXPECT_LT(share, double(one.singleSlotShare)) << name << " triangle " << t / 3;
        }
    }
    const size_t triangles = m.indices.size() / 3;
    EXPECT_EQ(mapping->singleSlotTriangles, single);
    std::printf("%s: %zu triangles, two-slot in the reference %zu; single-slot %zu (%.1f%%), "
                "of which %zu dropped a slot, worst dropped share %.2e; vertices %zu -> %zu\n",
                name, triangles, twoSlotReference, single,
                100.0 * double(single) / double(triangles), dropped, worstShare, r.vertices.size(),
                m.vertices.size());
    // Measured: knot 21.9 %, torus 14.3 %, sphere 7.3 % of the reference's two-slot triangles.
    EXPECT_GT(double(dropped), minDropped * double(twoSlotReference)) << name;
}

TEST(FormStrokeMapping, SingleSlotTrianglesDropOnlyANegligibleShare) {
    expectNegligibleDroppedShare(hatch::makeTrefoilKnot(256, 24), "knot", 0.15);
    expectNegligibleDroppedShare(hatch::makeTorus(96, 48), "torus", 0.10);
    expectNegligibleDroppedShare(hatch::makeSphere(64, 32), "sphere", 0.05);
}

TEST(FormStrokeMapping, RejectsBadOptions) {
    hatch::form::StrokeMappingOptions options;
    options.patchSpacing = 0;
    EXPECT_FALSE(hatch::form::buildStrokeMapping(hatch::makePlane(4), options));
    options = {};
    options.maxNormalAngleDegrees = 90;
    EXPECT_FALSE(hatch::form::buildStrokeMapping(hatch::makePlane(4), options));
    options = {};
    options.singleSlotShare = 0.5f;
    EXPECT_FALSE(hatch::form::buildStrokeMapping(hatch::makePlane(4), options));
    options.singleSlotShare = -0.01f;
    EXPECT_FALSE(hatch::form::buildStrokeMapping(hatch::makePlane(4), options));
    MeshData bad = hatch::makePlane(2);
    bad.patchCoords.resize(1);
    EXPECT_NE(hatch::validateMesh(bad), "");
}

} // namespace

namespace {

TEST(FormStrokeMappingCache, RoundTripsAndRefusesDamagedOrStaleBytes) {
    MeshData mesh = hatch::makeTorus(32, 16);
    const hatch::form::StrokeMappingOptions options;
    auto mapping = hatch::form::buildStrokeMapping(mesh, options);
    ASSERT_TRUE(mapping) << mapping.error().message;
    const uint64_t key = hatch::form::strokeMappingKey(mesh, options);
    const std::vector<uint8_t> bytes = hatch::form::encodeStrokeMapping(*mapping, key);
    auto decoded = hatch::form::decodeStrokeMapping(bytes, key, mesh);
    ASSERT_TRUE(decoded) << decoded.error().message;
    EXPECT_EQ(decoded->sourceVertex, mapping->sourceVertex);
    EXPECT_EQ(decoded->mesh.indices, mapping->mesh.indices);
    ASSERT_EQ(decoded->mesh.patchCoords.size(), mapping->mesh.patchCoords.size());
    EXPECT_EQ(std::memcmp(decoded->mesh.patchCoords.data(), mapping->mesh.patchCoords.data(),
                          mapping->mesh.patchCoords.size() * sizeof(hatch::VertexPatchCoords)),
              0);
    EXPECT_EQ(std::memcmp(decoded->mesh.vertices.data(), mapping->mesh.vertices.data(),
                          mapping->mesh.vertices.size() * sizeof(hatch::Vertex)),
              0);
    // Damaged: any flipped byte fails the checksum (or the header checks).
    for (size_t at : {size_t(0), size_t(9), bytes.size() / 2, bytes.size() - 1}) {
        std::vector<uint8_t> damaged = bytes;
        damaged[at] ^= 0x40;
        EXPECT_FALSE(hatch::form::decodeStrokeMapping(damaged, key, mesh)) << "byte " << at;
    }
    std::vector<uint8_t> truncated(bytes.begin(), bytes.end() - 12);
    EXPECT_FALSE(hatch::form::decodeStrokeMapping(truncated, key, mesh));
    // Stale: another mesh or other options give another key.
    MeshData moved = mesh;
    moved.vertices[3].position[0] += 0.01f;
    EXPECT_NE(hatch::form::strokeMappingKey(moved, options), key);
    hatch::form::StrokeMappingOptions other;
    other.patchSpacing = 0.2f;
    EXPECT_NE(hatch::form::strokeMappingKey(mesh, other), key);
    other = {};
    other.singleSlotShare = hatch::form::kSingleSlotShareInvisible;
    EXPECT_NE(hatch::form::strokeMappingKey(mesh, other), key);
    EXPECT_FALSE(hatch::form::decodeStrokeMapping(bytes, key + 1, mesh));
}

} // namespace
