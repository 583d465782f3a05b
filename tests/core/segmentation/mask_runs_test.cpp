#include "core/segmentation/mask_runs.h"

#include <gtest/gtest.h>

#include "support/mask_shapes.h"

namespace {

TEST(MaskRuns, SimdAndPortableBitsAgreeForEveryThreshold)
{
    std::array<uint8_t, 64> bytes{};
    for (size_t i = 0; i < bytes.size(); ++i) bytes[i] = static_cast<uint8_t>(i * 37 + (i >> 3) * 101);
    bytes[0] = 0;
    bytes[1] = 255;
    for (int t = 0; t < 256; ++t) {
        const auto threshold = static_cast<uint8_t>(t);
        const uint64_t bits = fp::runs::atLeastBits64(bytes.data(), threshold);
        EXPECT_EQ(bits, fp::runs::atLeastBits64Portable(bytes.data(), threshold));
        for (size_t i = 0; i < bytes.size(); ++i) EXPECT_EQ((bits >> i) & 1, bytes[i] >= threshold ? 1u : 0u);
    }
}

TEST(MaskRuns, RunsCoverExactlyTheSetVoxelsInRowOrder)
{
    const fp::BinaryMask mask = fp::test::randomMask({131, 7, 19}, 0.6, 9);
    const fp::runs::LabelledRuns labelled =
        fp::runs::labelThreshold(mask.data.data(), mask.dims, 1, fp::Connectivity::Six, fp::Progress{});
    fp::BinaryMask rebuilt(mask.dims);
    fp::runs::writeMask({&labelled.runs}, rebuilt, true);
    EXPECT_TRUE(rebuilt.data == mask.data);
    const fp::runs::MaskRuns& runs = labelled.runs;
    ASSERT_EQ(runs.row_start.size(), static_cast<size_t>(7 * 19 + 1));
    for (size_t r = 0; r + 1 < runs.row_start.size(); ++r)
        for (uint32_t i = runs.row_start[r]; i < runs.row_start[r + 1]; ++i) {
            EXPECT_LT(runs.runs[i].begin, runs.runs[i].end);
            if (i > runs.row_start[r]) {
                EXPECT_LT(runs.runs[i - 1].end, runs.runs[i].begin);  // maximal runs
            }
        }
    EXPECT_EQ(fp::runs::voxelCount(runs), mask.countSet());
}

}  // namespace
