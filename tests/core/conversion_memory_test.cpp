#include "core/conversion_memory.h"

#include <gtest/gtest.h>

#include <algorithm>

namespace {

TEST(ConversionMemory, CountsTheVolumeAndMaskAtOneBytePerVoxel)
{
    const fp::ConversionMemory memory = fp::estimateConversionMemory({300, 200, 100});
    EXPECT_EQ(memory.volume_bytes, 300 * 200 * 100);
    EXPECT_EQ(memory.mask_bytes, 300 * 200 * 100);
    EXPECT_EQ(memory.read_bytes, memory.volume_bytes);  // uint8 samples become the volume without a copy
}

TEST(ConversionMemory, SegmentationStaysWithinFourBytesPerVoxel)
{
    for (const int64_t n : {300, 512}) {
        const fp::ConversionMemory memory = fp::estimateConversionMemory({n, n, n});
        EXPECT_LE(memory.volume_bytes + memory.mask_bytes + memory.segmentation_bytes, 4 * n * n * n) << n;
    }
    const fp::ConversionMemory freehand = fp::estimateConversionMemory({330, 267, 543});
    EXPECT_LE(freehand.volume_bytes + freehand.mask_bytes + freehand.segmentation_bytes, 4 * int64_t{330 * 267 * 543});
}

TEST(ConversionMemory, MeshTermsScaleWithTheTriangleCount)
{
    const fp::ConversionMemory one = fp::estimateConversionMemory({100, 100, 100}, 1, 1'000'000);
    const fp::ConversionMemory two = fp::estimateConversionMemory({100, 100, 100}, 1, 2'000'000);
    EXPECT_EQ(one.expected_triangles, 1'000'000);
    EXPECT_EQ(two.mesh_bytes, 2 * one.mesh_bytes);
    EXPECT_GT(two.peakBytes(), one.peakBytes());
    EXPECT_EQ(two.peakBytes(), two.volume_bytes + two.mask_bytes + two.mesh_bytes + two.mesh_stage_bytes);
}

TEST(ConversionMemory, GuessesAFetusSizedMeshFromTheDims)
{
    const fp::ConversionMemory memory = fp::estimateConversionMemory({300, 300, 300});
    EXPECT_GT(memory.expected_triangles, 1'000'000);  // the 300³ phantom's surface has 1.23 M
    EXPECT_LT(memory.expected_triangles, 1'500'000);
    EXPECT_GT(fp::estimateConversionMemory({600, 600, 600}).expected_triangles, 3 * memory.expected_triangles);
}

TEST(ConversionMemory, WideSamplesAreReadBeforeTheyAreConverted)
{
    const fp::ConversionMemory memory = fp::estimateConversionMemory({10, 10, 10}, 4, 0);
    EXPECT_EQ(memory.read_bytes, 4000 + 1000);
    EXPECT_EQ(memory.mesh_bytes, 0);
    EXPECT_EQ(memory.peakBytes(),
              std::max({memory.read_bytes, 2000 + memory.segmentation_bytes, 2000 + memory.mesh_stage_bytes}));
}

}  // namespace
