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
    const fp::ConversionMemory one = fp::estimateConversionMemory({100, 100, 100}, 1, 1'000'000, 0);
    const fp::ConversionMemory two = fp::estimateConversionMemory({100, 100, 100}, 1, 2'000'000, 0);
    EXPECT_EQ(one.expected_triangles, 1'000'000);
    EXPECT_EQ(two.mesh_bytes, 2 * one.mesh_bytes);
    EXPECT_EQ(two.mesh_stage_bytes, 2 * one.mesh_stage_bytes);
    EXPECT_GT(two.peakBytes(), one.peakBytes());
    // The volume and the mask are freed before the mesh stages.
    EXPECT_EQ(two.peakBytes(), two.process_bytes + two.mesh_bytes + two.mesh_stage_bytes);
    EXPECT_STREQ(two.peakStage(), "smoothing");
}

TEST(ConversionMemory, DecimationCountsTheTrianglesItRemoves)
{
    const fp::ConversionMemory within = fp::estimateConversionMemory({100, 100, 100}, 1, 1'000'000, 1'000'000);
    EXPECT_EQ(within.decimated_to, 0);  // at the target: not decimated
    const fp::ConversionMemory some = fp::estimateConversionMemory({100, 100, 100}, 1, 1'200'000, 1'000'000);
    const fp::ConversionMemory more = fp::estimateConversionMemory({100, 100, 100}, 1, 1'200'000, 200'000);
    EXPECT_EQ(some.decimated_to, 1'000'000);
    EXPECT_EQ(more.decimated_to, 200'000);
    EXPECT_GT(some.mesh_stage_bytes, within.mesh_stage_bytes * 12 / 10);  // the collapser needs more than smoothing
    EXPECT_GT(more.mesh_stage_bytes, some.mesh_stage_bytes);
    EXPECT_STREQ(some.peakStage(), "decimation");
    // The default target is the 50 MB STL's.
    EXPECT_EQ(fp::estimateConversionMemory({100, 100, 100}, 1, 1'200'000).decimated_to, 999'998);
}

TEST(ConversionMemory, ThePeakIsTheLargestStage)
{
    // A tiny mesh in a large volume: segmentation (volume, mask and runs) is the peak; reading a float32 file holds
    // the samples and the converted volume.
    const fp::ConversionMemory segmentation = fp::estimateConversionMemory({512, 512, 512}, 1, 1000);
    EXPECT_STREQ(segmentation.peakStage(), "segmentation");
    EXPECT_EQ(segmentation.peakBytes(), segmentation.process_bytes + segmentation.volume_bytes +
                                            segmentation.mask_bytes + segmentation.segmentation_bytes);
    const fp::ConversionMemory wide = fp::estimateConversionMemory({512, 512, 512}, 8, 1000);
    EXPECT_STREQ(wide.peakStage(), "reading");
    EXPECT_EQ(wide.peakBytes(), wide.process_bytes + wide.read_bytes);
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
              memory.process_bytes + std::max({memory.read_bytes, 2000 + memory.segmentation_bytes,
                                               1000 + memory.surface_bytes, memory.mesh_stage_bytes}));
}

}  // namespace
