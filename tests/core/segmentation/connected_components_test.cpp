#include "core/segmentation/connected_components.h"

#include <gtest/gtest.h>

#include "support/mask_shapes.h"

namespace {

fp::BinaryMask box(std::array<int64_t, 3> dims) { return fp::BinaryMask(dims); }

void fill(fp::BinaryMask& mask, std::array<int64_t, 3> lo, std::array<int64_t, 3> hi)
{
    for (int64_t z = lo[2]; z <= hi[2]; ++z)
        for (int64_t y = lo[1]; y <= hi[1]; ++y)
            for (int64_t x = lo[0]; x <= hi[0]; ++x) mask.set(x, y, z, 1);
}

TEST(ConnectedComponents, KeepsTheLargerOfTwoBlobs)
{
    auto mask = box({12, 12, 12});
    fill(mask, {1, 1, 1}, {3, 3, 3});   // 27 voxels
    fill(mask, {6, 6, 6}, {10, 10, 9}); // 100 voxels
    const auto report = fp::keepLargestComponent(mask, fp::Connectivity::Six);
    EXPECT_EQ(report.component_count, 2);
    EXPECT_EQ(report.kept_voxels, 100);
    EXPECT_EQ(report.discarded_voxels, 27);
    EXPECT_EQ(report.largest_sizes, (std::vector<int64_t>{100, 27}));
    EXPECT_EQ(mask.countSet(), 100);
    EXPECT_EQ(mask.at(2, 2, 2), 0);
    EXPECT_EQ(mask.at(8, 8, 8), 1);
}

TEST(ConnectedComponents, DiagonalContactSplitsUnderSixJoinsUnderTwentySix)
{
    auto mask = box({6, 6, 6});
    fill(mask, {0, 0, 0}, {1, 1, 1});
    fill(mask, {2, 2, 2}, {3, 3, 3});  // touches the first block at one corner only
    auto six = mask;
    EXPECT_EQ(fp::keepLargestComponent(six, fp::Connectivity::Six).component_count, 2);
    auto eighteen = mask;
    EXPECT_EQ(fp::keepLargestComponent(eighteen, fp::Connectivity::Eighteen).component_count, 2);
    auto twenty_six = mask;
    const auto report = fp::keepLargestComponent(twenty_six, fp::Connectivity::TwentySix);
    EXPECT_EQ(report.component_count, 1);
    EXPECT_EQ(report.kept_voxels, 16);
}

TEST(ConnectedComponents, EdgeContactJoinsUnderEighteen)
{
    auto mask = box({4, 4, 1});
    mask.set(0, 0, 0, 1);
    mask.set(1, 1, 0, 1);
    auto six = mask;
    EXPECT_EQ(fp::keepLargestComponent(six, fp::Connectivity::Six).component_count, 2);
    EXPECT_EQ(fp::keepLargestComponent(mask, fp::Connectivity::Eighteen).component_count, 1);
}

TEST(ConnectedComponents, TetrahedralConnectivityFollowsTheCubeSplitDiagonal)
{
    auto along = box({3, 3, 3});
    along.set(0, 0, 0, 1);
    along.set(1, 1, 1, 1);  // on the split's main diagonal: joined
    EXPECT_EQ(fp::keepLargestComponent(along, fp::Connectivity::Tetrahedral14).component_count, 1);
    auto across = box({3, 3, 3});
    across.set(1, 0, 0, 1);
    across.set(0, 1, 1, 1);  // the other body diagonal: not an edge of the split
    EXPECT_EQ(fp::keepLargestComponent(across, fp::Connectivity::Tetrahedral14).component_count, 2);
}

TEST(ConnectedComponents, EmptyMaskHasNoComponents)
{
    auto mask = box({5, 4, 3});
    const auto report = fp::keepLargestComponent(mask, fp::Connectivity::Six);
    EXPECT_EQ(report.component_count, 0);
    EXPECT_EQ(report.kept_voxels, 0);
    EXPECT_EQ(mask.countSet(), 0);
}

TEST(ConnectedComponents, CountsEveryIsolatedVoxel)
{
    auto mask = box({40, 40, 40});
    int64_t expected = 0;
    for (int64_t z = 0; z < 40; z += 2)
        for (int64_t y = 0; y < 40; y += 2)
            for (int64_t x = 0; x < 40; x += 2) {
                mask.set(x, y, z, 1);
                ++expected;
            }
    const auto report = fp::keepLargestComponent(mask, fp::Connectivity::Six);
    EXPECT_EQ(report.component_count, expected);
    EXPECT_EQ(report.kept_voxels, 1);
    EXPECT_EQ(mask.countSet(), 1);
    EXPECT_EQ(mask.at(0, 0, 0), 1);  // ties keep the first in x-fastest order
}

TEST(ConnectedComponents, FillsAnEnclosedCavity)
{
    auto mask = box({9, 9, 9});
    fill(mask, {1, 1, 1}, {7, 7, 7});
    for (int64_t z = 3; z <= 5; ++z)
        for (int64_t y = 3; y <= 5; ++y)
            for (int64_t x = 3; x <= 5; ++x) mask.set(x, y, z, 0);
    EXPECT_EQ(fp::fillCavities(mask), 27);
    EXPECT_EQ(mask.countSet(), 7 * 7 * 7);
}

TEST(ConnectedComponents, LeavesOpenPocketsAlone)
{
    auto mask = box({9, 9, 9});
    fill(mask, {1, 1, 1}, {7, 7, 7});
    for (int64_t z = 3; z <= 8; ++z) mask.set(4, 4, z, 0);  // a channel to the border at z = 8
    EXPECT_EQ(fp::fillCavities(mask), 0);
    EXPECT_EQ(mask.at(4, 4, 4), 0);
}

TEST(ConnectedComponents, CavityFillingWorksForObjectsAtTheBorderAndOffCentre)
{
    // A hollow block in the corner (touching three borders) and a small cup in the middle of the volume whose
    // opening faces its bounding box: only the block's hollow is a cavity.
    auto mask = box({20, 20, 20});
    fill(mask, {0, 0, 0}, {6, 6, 6});
    mask.set(3, 3, 3, 0);
    fill(mask, {12, 12, 12}, {16, 16, 16});
    for (int64_t z = 13; z <= 16; ++z) mask.set(14, 14, z, 0);  // a well open at the top face of the cup
    EXPECT_EQ(fp::fillCavities(mask), 1);
    EXPECT_EQ(mask.at(3, 3, 3), 1);
    EXPECT_EQ(mask.at(14, 14, 14), 0);
}

TEST(ConnectedComponents, CavityTouchingOnlyDiagonallyIsStillFilled)
{
    // Background 6-connectivity: a void reaching the outside only through a corner is a cavity.
    auto mask = box({5, 5, 5});
    fill(mask, {0, 0, 0}, {4, 4, 4});
    mask.set(2, 2, 2, 0);
    EXPECT_EQ(fp::fillCavities(mask), 1);
}

TEST(ConnectedComponents, CancellationStopsLabelling)
{
    auto mask = fp::test::randomMask({30, 30, 30}, 0.5, 3);
    std::atomic<bool> cancel{true};
    EXPECT_THROW(fp::keepLargestComponent(mask, fp::Connectivity::Six, fp::Progress{{}, &cancel}), fp::CancelledError);
}

}  // namespace
