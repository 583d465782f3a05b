#include "core/mesh/polygon_triangulation.h"

#include <gtest/gtest.h>

#include <cmath>

namespace {

constexpr double kPi = 3.14159265358979323846;

std::vector<fp::Point2> circle(double cx, double cy, double r, int n, bool clockwise)
{
    std::vector<fp::Point2> ring;
    for (int i = 0; i < n; ++i) {
        const double a = 2 * kPi * (clockwise ? -i : i) / n;
        ring.push_back({cx + r * std::cos(a), cy + r * std::sin(a)});
    }
    return ring;
}

double totalArea2(const std::vector<std::vector<fp::Point2>>& rings, const std::vector<std::array<uint32_t, 3>>& tris)
{
    std::vector<fp::Point2> points;
    for (const auto& r : rings) points.insert(points.end(), r.begin(), r.end());
    double sum = 0.0;
    for (const auto& t : tris) {
        const auto& a = points[t[0]];
        const auto& b = points[t[1]];
        const auto& c = points[t[2]];
        const double area2 = (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
        EXPECT_GT(area2, 0.0);
        sum += area2;
    }
    return sum;
}

TEST(PolygonTriangulation, ConvexAndConcaveRings)
{
    const std::vector<std::vector<fp::Point2>> square{{{0, 0}, {2, 0}, {2, 2}, {0, 2}}};
    EXPECT_EQ(fp::triangulatePolygon(square).size(), 2u);
    // A comb: deep notches, many reflex vertices, collinear points along the spine.
    std::vector<fp::Point2> comb{{0, 0}};
    for (int i = 0; i < 10; ++i) {
        comb.push_back({i * 2.0 + 1.0, 0});
        comb.push_back({i * 2.0 + 2.0, 0});
    }
    for (int i = 9; i >= 0; --i) {
        comb.push_back({i * 2.0 + 2.0, 5});
        comb.push_back({i * 2.0 + 1.0, 5});
        comb.push_back({i * 2.0 + 1.0, 1});
        comb.push_back({i * 2.0 + 0.0, 1});
    }
    const std::vector<std::vector<fp::Point2>> rings{comb};
    const auto tris = fp::triangulatePolygon(rings);
    ASSERT_EQ(tris.size(), comb.size() - 2);
    EXPECT_NEAR(totalArea2(rings, tris), fp::ringArea2(comb), 1e-9);
}

TEST(PolygonTriangulation, RingsWithHoles)
{
    std::vector<std::vector<fp::Point2>> rings{circle(0, 0, 10, 64, false), circle(-4, 0, 2, 16, true),
                                               circle(4, 1, 2.5, 20, true), circle(0, 6, 1, 8, true)};
    // Holes at the same rightmost x as one another's vertices, and a hole whose bridge passes another hole.
    rings.push_back(circle(0, -6, 1, 8, true));
    const auto tris = fp::triangulatePolygon(rings);
    size_t vertices = 0;
    for (const auto& r : rings) vertices += r.size();
    ASSERT_EQ(tris.size(), vertices + 2 * (rings.size() - 1) - 2);  // n + 2h - 2 for h holes
    double expected = 0.0;
    for (const auto& r : rings) expected += fp::ringArea2(r);
    EXPECT_NEAR(totalArea2(rings, tris), expected, 1e-9 * std::abs(expected));
}

TEST(PolygonTriangulation, RefusesBadRings)
{
    // Wrong orientation, a hole outside the ring, a bow tie.
    EXPECT_TRUE(fp::triangulatePolygon({circle(0, 0, 1, 8, true)}).empty());
    EXPECT_TRUE(fp::triangulatePolygon({circle(0, 0, 1, 8, false), circle(5, 0, 1, 8, true)}).empty());
    EXPECT_TRUE(fp::triangulatePolygon({{{0, 0}, {2, 2}, {2, 0}, {0, 2}}}).empty());
}

}  // namespace
