#include "core/mesh/thin_parts.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/mesh/vec3.h"
#include "support/mesh_shapes.h"

namespace {

fp::ThinPartOptions thinOptions(double min_thickness_mm, double min_region_area_mm2)
{
    fp::ThinPartOptions options;
    options.min_thickness_mm = min_thickness_mm;
    options.min_region_area_mm2 = min_region_area_mm2;
    return options;
}

TEST(ThinParts, ABallIsNotThin)
{
    EXPECT_TRUE(fp::findThinParts(fp::test::uvSphere(5.0, {0, 0, 0}, 32, 64)).empty());
}

TEST(ThinParts, ASmallBallIsOneThinPartAsThickAsItsDiameter)
{
    const auto parts = fp::findThinParts(fp::test::uvSphere(0.3, {1, 2, 3}, 32, 64), thinOptions(0.8, 0.1));
    ASSERT_EQ(parts.size(), 1u);
    EXPECT_NEAR(parts[0].min_thickness_mm, 0.6, 0.01);
    EXPECT_NEAR(parts[0].centroid_mm[0], 1.0, 0.01);
    EXPECT_NEAR(parts[0].centroid_mm[2], 3.0, 0.01);
    EXPECT_NEAR(parts[0].size_mm[1], 0.6, 0.01);
}

TEST(ThinParts, AThinRingBesideABallIsFoundWhereItIs)
{
    // A ring of 0.5 mm wire (a finger-thin part) next to a 10 mm ball: only the ring is reported.
    fp::TriangleMesh mesh = fp::test::uvSphere(10.0, {0, 0, 0}, 48, 96);
    fp::test::appendMesh(mesh, fp::test::uvTorus(4.0, 0.25, {20, 0, 0}, 96, 16));
    const auto parts = fp::findThinParts(mesh);
    ASSERT_EQ(parts.size(), 1u);
    EXPECT_NEAR(parts[0].centroid_mm[0], 20.0, 0.05);
    EXPECT_NEAR(parts[0].size_mm[0], 8.5, 0.1);
    EXPECT_NEAR(parts[0].size_mm[2], 0.5, 0.05);
    EXPECT_NEAR(parts[0].min_thickness_mm, 0.5, 0.02);
    EXPECT_NEAR(parts[0].median_thickness_mm, 0.5, 0.01);
    // At twice the limit's reach nothing changes for the ball; at a 0.4 mm limit the ring is thick enough.
    EXPECT_TRUE(fp::findThinParts(mesh, thinOptions(0.4, 0.5)).empty());
}

// The reference: each triangle's ray against every other triangle (Möller–Trumbore), no tree.
std::vector<double> thicknessByEveryTriangle(const fp::TriangleMesh& mesh, const fp::ThinPartOptions& options)
{
    using fp::Vec3;
    const auto point = [&](uint32_t v) {
        return Vec3{mesh.vertices[v][0], mesh.vertices[v][1], mesh.vertices[v][2]};
    };
    const auto onBase = [&](size_t f) {
        float top = 0.0f;
        for (const uint32_t v : mesh.triangles[f]) top = std::max(top, mesh.vertices[v][2]);
        return options.ignore_base && top <= 0.05f;
    };
    const double start = 1e-4, reach = options.min_thickness_mm;
    std::vector<double> out(mesh.triangles.size(), INFINITY);
    for (size_t f = 0; f < mesh.triangles.size(); ++f) {
        if (onBase(f)) continue;
        const auto& t = mesh.triangles[f];
        const Vec3 n = fp::cross(fp::sub(point(t[1]), point(t[0])), fp::sub(point(t[2]), point(t[0])));
        const double length = std::sqrt(fp::dot(n, n));
        const Vec3 dir{-n[0] / length, -n[1] / length, -n[2] / length};
        Vec3 o{};
        for (int k = 0; k < 3; ++k) o[k] = (point(t[0])[k] + point(t[1])[k] + point(t[2])[k]) / 3.0 + start * dir[k];
        double best = reach;
        for (size_t g = 0; g < mesh.triangles.size(); ++g) {
            if (g == f || onBase(g)) continue;
            const auto& u = mesh.triangles[g];
            const Vec3 a = point(u[0]), e1 = fp::sub(point(u[1]), a), e2 = fp::sub(point(u[2]), a);
            const Vec3 p = fp::cross(dir, e2);
            const double det = fp::dot(e1, p);
            if (std::abs(det) < 1e-18) continue;
            const Vec3 s = fp::sub(o, a);
            const double bu = fp::dot(s, p) / det;
            const Vec3 q = fp::cross(s, e1);
            const double bv = fp::dot(dir, q) / det;
            const double hit = fp::dot(e2, q) / det;
            if (bu >= 0.0 && bu <= 1.0 && bv >= 0.0 && bu + bv <= 1.0 && hit > 0.0 && hit < best) best = hit;
        }
        if (best < reach) out[f] = best + start;
    }
    return out;
}

TEST(ThinParts, EachRayFindsTheNearestOfAllTriangles)
{
    // A ball resting on z = 0, a wire ring and a bead inside its reach: hits on the same and on other shells,
    // rays that meet nothing, and (with ignore_base) triangles on the bed.
    fp::TriangleMesh mesh = fp::test::uvSphere(3.0, {0, 0, 3.0}, 24, 48);
    fp::test::appendMesh(mesh, fp::test::uvTorus(2.0, 0.3, {0, 0, 7.0}, 64, 12));
    fp::test::appendMesh(mesh, fp::test::uvSphere(0.35, {2.0, 0, 7.9}, 12, 24));
    for (const bool ignore_base : {false, true}) {
        fp::ThinPartOptions options;
        options.ignore_base = ignore_base;
        const std::vector<double> expected = thicknessByEveryTriangle(mesh, options);
        const std::vector<double> found = fp::inwardThickness(mesh, options);
        ASSERT_EQ(found.size(), expected.size());
        size_t thin = 0, differ = 0;
        for (size_t f = 0; f < found.size(); ++f) {
            thin += std::isfinite(expected[f]) ? 1 : 0;
            const bool same = std::isfinite(found[f]) == std::isfinite(expected[f]) &&
                              (!std::isfinite(found[f]) || std::abs(found[f] - expected[f]) < 1e-9);
            differ += same ? 0 : 1;
        }
        EXPECT_EQ(differ, 0u) << "ignore_base " << ignore_base;
        EXPECT_GT(thin, 1000u);                        // the ring and the bead
        EXPECT_LT(thin, found.size() - 2000);          // not the ball
    }
}

TEST(ThinParts, IsDeterministic)
{
    fp::TriangleMesh mesh = fp::test::uvTorus(4.0, 0.3, {0, 0, 0}, 400, 64);
    const auto a = fp::findThinParts(mesh);
    const auto b = fp::findThinParts(mesh);
    ASSERT_EQ(a.size(), b.size());
    for (size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a[i].area_mm2, b[i].area_mm2);
}

}  // namespace
