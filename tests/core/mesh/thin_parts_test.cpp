#include "core/mesh/thin_parts.h"

#include <gtest/gtest.h>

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

TEST(ThinParts, IsDeterministic)
{
    fp::TriangleMesh mesh = fp::test::uvTorus(4.0, 0.3, {0, 0, 0}, 400, 64);
    const auto a = fp::findThinParts(mesh);
    const auto b = fp::findThinParts(mesh);
    ASSERT_EQ(a.size(), b.size());
    for (size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a[i].area_mm2, b[i].area_mm2);
}

}  // namespace
