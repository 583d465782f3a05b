#include "core/io/slice_stack.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"
#include "support/test_support.h"

namespace {

using Vec3 = std::array<double, 3>;

std::vector<fp::SlicePlane> planes(const std::vector<Vec3>& positions, std::array<double, 6> orientation = {1, 0, 0, 0, 1, 0})
{
    std::vector<fp::SlicePlane> out;
    for (size_t i = 0; i < positions.size(); ++i) {
        std::string name(1, 's');  // not "s" + to_string(): GCC 12 at -O3 warns falsely there (-Wrestrict)
        name += std::to_string(i);
        out.push_back({positions[i], orientation, name});
    }
    return out;
}

std::string reason(const std::vector<fp::SlicePlane>& p)
{
    try {
        fp::stackSlices(p, "f");
    } catch (const fp::InputError& error) {
        return error.reason();
    }
    return "<no error>";
}

TEST(SliceStack, OrdersAlongTheNormalWithSpacingFromPositions)
{
    // Coronal: row (1,0,0), column (0,0,-1), normal = row x column = (0,1,0).
    const auto stack = fp::stackSlices(planes({{0, 4, 0}, {0, -2, 0}, {0, 1, 0}}, {1, 0, 0, 0, 0, -1}), "f");
    EXPECT_EQ(stack.order, (std::vector<size_t>{1, 2, 0}));
    EXPECT_DOUBLE_EQ(stack.slice_spacing, 3.0);
    EXPECT_EQ(stack.origin, (Vec3{0, -2, 0}));
    EXPECT_EQ(stack.direction, (std::array<double, 9>{1, 0, 0, 0, 0, 1, 0, -1, 0}));
}

TEST(SliceStack, ToleratesRoundedPositionsButNotAGap)
{
    EXPECT_EQ(reason(planes({{0, 0, 0}, {0, 0, 2.001}, {0, 0, 3.999}, {0, 0, 6}})), "<no error>");
    EXPECT_NE(reason(planes({{0, 0, 0}, {0, 0, 2}, {0, 0, 4}, {0, 0, 6.3}})).find("uneven slice spacing"), std::string::npos);
}

TEST(SliceStack, RefusesShearDuplicatesOneSliceAndMixedOrientations)
{
    EXPECT_NE(reason(planes({{0, 0, 0}, {0, 1, 5}, {0, 2, 10}})).find("sheared by 11.3 degrees"), std::string::npos);
    EXPECT_NE(reason(planes({{0, 0, 0}, {0, 0, 0}})).find("s0 and s1 lie at the same position"), std::string::npos);
    EXPECT_NE(reason(planes({{0, 0, 0}})).find("a single 2D slice"), std::string::npos);
    auto mixed = planes({{0, 0, 0}, {0, 0, 1}, {0, 0, 2}});
    mixed[2].orientation = {0, 1, 0, 0, 0, -1};
    EXPECT_NE(reason(mixed).find("s2 is oriented differently from s0"), std::string::npos);
    EXPECT_NE(reason(planes({{0, 0, 0}, {0, 0, 1}}, {1, 0, 0, 1, 0, 0})).find("not two orthogonal unit vectors"),
              std::string::npos);
    EXPECT_NE(reason(planes({{0, 0, NAN}, {0, 0, 1}})).find("not a finite number"), std::string::npos);
}

}  // namespace
