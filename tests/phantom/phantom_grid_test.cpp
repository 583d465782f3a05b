#include "phantom/phantom_grid.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "phantom/phantom_shapes.h"

namespace {

using fp::phantom::Dims;

size_t at(const Dims& d, int64_t x, int64_t y, int64_t z) { return static_cast<size_t>((z * d[1] + y) * d[0] + x); }

TEST(PhantomGrid, RngSequenceDependsOnlyOnTheSeed)
{
    fp::phantom::Rng a(42), b(42), c(43);
    for (int i = 0; i < 100; ++i) {
        const uint64_t value = a.next();
        EXPECT_EQ(value, b.next());
        EXPECT_NE(value, c.next());
    }
    // splitmix64's published first output for seed 0.
    EXPECT_EQ(fp::phantom::Rng(0).next(), 0xe220a8397b1dcdafULL);
    fp::phantom::Rng r(7);
    for (int i = 0; i < 1000; ++i) {
        const double u = r.uniform(2.0, 3.0);
        EXPECT_GE(u, 2.0);
        EXPECT_LT(u, 3.0);
    }
}

TEST(PhantomGrid, BlurSpreadsAnImpulseOneToTwoToOne)
{
    const Dims d{5, 4, 3};
    for (int axis = 0; axis < 3; ++axis) {
        SCOPED_TRACE(axis);
        std::vector<float> v(fp::phantom::cellCount(d), 0.0f);
        v[at(d, 2, 1, 1)] = 4.0f;
        fp::phantom::blurAxis(v, d, axis);
        const int64_t step[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
        const auto* s = step[axis];
        EXPECT_FLOAT_EQ(v[at(d, 2, 1, 1)], 2.0f);
        EXPECT_FLOAT_EQ(v[at(d, 2 - s[0], 1 - s[1], 1 - s[2])], 1.0f);
        EXPECT_FLOAT_EQ(v[at(d, 2 + s[0], 1 + s[1], 1 + s[2])], 1.0f);
        float sum = 0;
        for (float f : v) sum += f;
        EXPECT_FLOAT_EQ(sum, 4.0f);
    }
}

TEST(PhantomGrid, BlurKeepsConstantsIncludingAtEdges)
{
    const Dims d{3, 7, 2};
    std::vector<float> v(fp::phantom::cellCount(d), 5.0f);
    for (int axis = 0; axis < 3; ++axis) fp::phantom::blurAxis(v, d, axis);
    EXPECT_TRUE(std::all_of(v.begin(), v.end(), [](float f) { return f == 5.0f; }));
}

TEST(PhantomGrid, CorrelatedNoiseHasZeroMeanUnitVarianceAndDependsOnSeed)
{
    const Dims d{64, 64, 64};
    const std::vector<float> a = fp::phantom::correlatedNoise(d, 1);
    double sum = 0, squares = 0, lag = 0;
    for (size_t i = 0; i + 1 < a.size(); ++i) {
        sum += a[i];
        squares += double(a[i]) * a[i];
        lag += double(a[i]) * a[i + 1];
    }
    const double n = static_cast<double>(a.size());
    EXPECT_NEAR(sum / n, 0.0, 0.05);
    EXPECT_NEAR(squares / n, 1.0, 0.15);
    EXPECT_GT(lag / squares, 0.5);  // neighbours along x are strongly correlated
    EXPECT_EQ(a, fp::phantom::correlatedNoise(d, 1));
    EXPECT_NE(a, fp::phantom::correlatedNoise(d, 2));
}

TEST(PhantomGrid, FloodFromBorderSkipsAnEnclosedPocket)
{
    // A closed 5×5×5 box wall around a 3×3×3 pocket, inside a 9³ grid of open voxels.
    const Dims d{9, 9, 9};
    std::vector<uint8_t> open(fp::phantom::cellCount(d), 1);
    for (int64_t z = 2; z <= 6; ++z)
        for (int64_t y = 2; y <= 6; ++y)
            for (int64_t x = 2; x <= 6; ++x)
                if (x == 2 || x == 6 || y == 2 || y == 6 || z == 2 || z == 6) open[at(d, x, y, z)] = 0;
    const std::vector<uint8_t> reached = fp::phantom::floodFromBorder(open, d);
    EXPECT_EQ(reached[at(d, 4, 4, 4)], 0);
    EXPECT_EQ(reached[at(d, 2, 4, 4)], 0);  // the wall itself is not open
    EXPECT_EQ(reached[at(d, 0, 0, 0)], 1);
    EXPECT_EQ(reached[at(d, 1, 4, 4)], 1);
    EXPECT_EQ(std::count(reached.begin(), reached.end(), 1), 9 * 9 * 9 - 5 * 5 * 5);
    // Opening one wall voxel lets the flood in.
    open[at(d, 2, 4, 4)] = 1;
    EXPECT_EQ(fp::phantom::floodFromBorder(open, d)[at(d, 4, 4, 4)], 1);
}

TEST(PhantomGrid, LargestComponentIsSixConnected)
{
    const Dims d{6, 5, 4};
    std::vector<uint8_t> member(fp::phantom::cellCount(d), 0);
    for (int64_t x = 0; x < 4; ++x) member[at(d, x, 0, 0)] = 1;  // a row of 4
    member[at(d, 4, 1, 0)] = 1;                                   // diagonal to the row's end: separate
    member[at(d, 2, 3, 2)] = member[at(d, 2, 3, 3)] = 1;          // a pair
    const std::vector<uint8_t> largest = fp::phantom::largestComponent(member, d);
    EXPECT_EQ(std::count(largest.begin(), largest.end(), 1), 4);
    EXPECT_EQ(largest[at(d, 3, 0, 0)], 1);
    EXPECT_EQ(largest[at(d, 4, 1, 0)], 0);
    EXPECT_EQ(fp::phantom::largestComponent(largest, d), largest);
    EXPECT_EQ(fp::phantom::largestComponent(std::vector<uint8_t>(member.size(), 0), d),
              std::vector<uint8_t>(member.size(), 0));
}

TEST(PhantomShapes, DistancesHaveTheRightSignAndSize)
{
    const auto e = fp::phantom::ellipsoid({0, 0, 0}, 4, 2, 1);
    EXPECT_LT(e.distance({0, 0, 0}), 0.0);
    EXPECT_NEAR(e.distance({4, 0, 0}), 0.0, 1e-12);
    EXPECT_NEAR(e.distance({6, 0, 0}), 2.0, 1e-9);  // exact along an axis
    EXPECT_NEAR(e.distance({0, 3, 0}), 1.0, 1e-9);
    EXPECT_TRUE(e.contains({0, 1.9, 0}));
    EXPECT_FALSE(e.contains({0, 0, 1.1}));
    const fp::phantom::RoundCone c{{0, 0, 0}, {10, 0, 0}, 1, 3};
    EXPECT_NEAR(c.distance({5, 4, 0}), 2.0, 1e-12);  // radius 2 at the middle
    EXPECT_NEAR(c.distance({-2, 0, 0}), 1.0, 1e-12);
    EXPECT_TRUE(c.contains({10, 0, 2.9}));
    const fp::phantom::Box box = c.bounds();
    EXPECT_EQ(box.lo.x, -3);
    EXPECT_EQ(box.hi.x, 13);
}

TEST(PhantomShapes, SmoothUnionFilletsOnlyWhereSolidsMeet)
{
    EXPECT_EQ(fp::phantom::smoothUnion(1.0, 5.0, 2.0), 1.0);         // far apart: plain min
    EXPECT_DOUBLE_EQ(fp::phantom::smoothUnion(1.0, 1.0, 2.0), 0.5);  // equidistant: pulled in by k / 4
    EXPECT_EQ(fp::phantom::smoothUnion(1.0, 1.0, 0.0), 1.0);
    EXPECT_DOUBLE_EQ(fp::phantom::smoothSubtract(-3.0, 5.0, 0.0), -3.0);  // outside the carved solid: kept
    EXPECT_DOUBLE_EQ(fp::phantom::smoothSubtract(-3.0, -1.0, 0.0), 1.0);  // inside it: removed
}

}  // namespace
