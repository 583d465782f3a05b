#include "core/mesh/tetrahedra_table.h"

#include <gtest/gtest.h>

#include <set>

namespace {

using fp::tet::kCases;
using fp::tet::kTetCorners;

TEST(TetrahedraTable, SixTetrahedraShareTheMainDiagonalAndFillTheCube)
{
    std::set<std::array<uint8_t, 4>> seen;
    for (const auto& corners : kTetCorners) {
        EXPECT_EQ(corners[0], 0);
        EXPECT_EQ(corners[3], 7);
        // Monotone path: each step adds exactly one axis bit.
        for (int i = 0; i < 3; ++i) {
            EXPECT_EQ(corners[i] & corners[i + 1], corners[i]);
            EXPECT_EQ(__builtin_popcount(corners[i] ^ corners[i + 1]), 1);
        }
        seen.insert(corners);
    }
    EXPECT_EQ(seen.size(), 6u);  // all 3! axis orders: together they tile the cube
}

TEST(TetrahedraTable, EmptyAndFullCasesHaveNoTriangles)
{
    for (int t = 0; t < 6; ++t) {
        EXPECT_EQ(kCases[t][0].triangle_count, 0);
        EXPECT_EQ(kCases[t][15].triangle_count, 0);
    }
}

TEST(TetrahedraTable, TriangleCountsFollowTheInsideCornerCount)
{
    for (int t = 0; t < 6; ++t)
        for (int m = 1; m < 15; ++m) EXPECT_EQ(kCases[t][m].triangle_count, __builtin_popcount(m) == 2 ? 2 : 1);
}

TEST(TetrahedraTable, EveryVertexLiesOnACrossedEdgeOfItsTetrahedron)
{
    for (int t = 0; t < 6; ++t)
        for (int m = 1; m < 15; ++m)
            for (int k = 0; k < kCases[t][m].triangle_count; ++k)
                for (uint8_t edge : kCases[t][m].triangles[k]) {
                    const int a = fp::tet::edgeCorner(edge);
                    const int b = a | fp::tet::edgeType(edge);
                    int ia = -1, ib = -1;
                    for (int i = 0; i < 4; ++i) {
                        if (kTetCorners[t][i] == a) ia = i;
                        if (kTetCorners[t][i] == b) ib = i;
                    }
                    ASSERT_GE(ia, 0);
                    ASSERT_GE(ib, 0);
                    EXPECT_NE((m >> ia) & 1, (m >> ib) & 1) << "tet " << t << " case " << m;
                }
}

TEST(TetrahedraTable, ComplementCasesAreReversed)
{
    // Swapping inside and outside keeps the cut but must flip every normal.
    for (int t = 0; t < 6; ++t)
        for (int m = 1; m < 15; ++m) {
            if (__builtin_popcount(m) == 2) continue;  // quads may split on either diagonal
            const auto& a = kCases[t][m].triangles[0];
            const auto& b = kCases[t][15 - m].triangles[0];
            const std::set<uint8_t> sa(a.begin(), a.end()), sb(b.begin(), b.end());
            EXPECT_EQ(sa, sb);
            const bool same_cycle = (a[0] == b[0] && a[1] == b[1]) || (a[0] == b[1] && a[1] == b[2]) ||
                                    (a[0] == b[2] && a[1] == b[0]);
            EXPECT_FALSE(same_cycle) << "tet " << t << " case " << m;
        }
}

}  // namespace
