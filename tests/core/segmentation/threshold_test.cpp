#include "core/segmentation/threshold.h"

#include <gtest/gtest.h>

#include <vector>

#include "core/parallel_for.h"

namespace {

fp::Volume volumeOf(std::vector<uint8_t> values)
{
    fp::Volume volume;
    volume.dims = {static_cast<int64_t>(values.size()), 1, 1};
    volume.voxels.assign(values.begin(), values.end());
    return volume;
}

TEST(Threshold, KeepsVoxelsAtOrAboveThreshold)
{
    const fp::BinaryMask mask = fp::thresholdVolume(volumeOf({0, 99, 100, 101, 255}), 100);
    EXPECT_EQ(mask.data, (fp::LargeVector<uint8_t>{0, 0, 1, 1, 1}));
}

TEST(Threshold, SuggestionSplitsTwoModes)
{
    std::vector<uint8_t> values;
    for (int i = 0; i < 1000; ++i) values.push_back(static_cast<uint8_t>(20 + i % 11));   // fluid 20..30
    for (int i = 0; i < 600; ++i) values.push_back(static_cast<uint8_t>(150 + i % 21));  // tissue 150..170
    const uint8_t t = fp::suggestThreshold(fp::computeHistogram(volumeOf(values)));
    EXPECT_GT(t, 30);
    EXPECT_LE(t, 150);
}

TEST(Threshold, SuggestionIgnoresZeroOutsideTheScan)
{
    std::vector<uint8_t> values(100000, 0);
    for (int i = 0; i < 1000; ++i) values.push_back(static_cast<uint8_t>(40 + i % 5));
    for (int i = 0; i < 1000; ++i) values.push_back(static_cast<uint8_t>(200 + i % 5));
    const uint8_t t = fp::suggestThreshold(fp::computeHistogram(volumeOf(values)));
    EXPECT_GT(t, 44);
    EXPECT_LE(t, 200);
}

TEST(Threshold, SuggestionWithoutContrastIsMidGrey)
{
    EXPECT_EQ(fp::suggestThreshold(fp::computeHistogram(volumeOf({0, 0, 0}))), 128);
}

TEST(Threshold, PercentilesFollowTheCumulativeCount)
{
    std::vector<uint8_t> values;
    for (int i = 0; i < 100; ++i) values.push_back(static_cast<uint8_t>(i));
    const auto histogram = fp::computeHistogram(volumeOf(values));
    EXPECT_EQ(fp::histogramPercentile(histogram, 0.5), 49);
    EXPECT_EQ(fp::histogramPercentile(histogram, 0.0), 0);
    EXPECT_EQ(fp::histogramPercentile(histogram, 1.0), 99);
}

// The histogram counts every voxel once, for any thread count: long runs of one value, every value, and a length
// that is no multiple of the 8-byte loads.
TEST(Threshold, TheHistogramCountsEveryVoxelOnceForAnyThreadCount)
{
    std::vector<uint8_t> values(5'000'003);
    uint32_t state = 12345;
    for (size_t i = 0; i < values.size(); ++i) {
        state = state * 1664525u + 1013904223u;
        values[i] = i < 2'000'000 ? uint8_t{0} : static_cast<uint8_t>(state >> 24);  // a run, then noise
    }
    values.back() = 255;
    fp::Histogram expected{};
    for (const uint8_t v : values) ++expected[v];
    const fp::Volume volume = volumeOf(values);
    for (const int threads : {1, 2, 3}) {
        fp::setThreadLimit(threads);
        EXPECT_EQ(fp::computeHistogram(volume), expected) << threads << " threads";
    }
    fp::setThreadLimit(0);
}

// The histogram's ends, as the pipeline read them before intensityRange().
std::pair<int, int> histogramEnds(const std::vector<uint8_t>& values)
{
    fp::Histogram histogram{};
    for (const uint8_t v : values) ++histogram[v];
    int darkest = 0, brightest = 255;
    while (darkest < 255 && histogram[static_cast<size_t>(darkest)] == 0) ++darkest;
    while (brightest > 0 && histogram[static_cast<size_t>(brightest)] == 0) --brightest;
    return {darkest, brightest};
}

TEST(Threshold, TheIntensityRangeIsTheHistogramsEndsForAnyThreadCount)
{
    // Noise without 0 or 255 (the pass reads every voxel), the extremes only in the last voxels, both at the start
    // (the pass stops early), 0 first and 255 last, one voxel and none.
    std::vector<uint8_t> noise(5'000'003);
    uint32_t state = 777;
    for (uint8_t& v : noise) {
        state = state * 1664525u + 1013904223u;
        v = static_cast<uint8_t>(20 + (state >> 24) % 200);  // 20 .. 219
    }
    std::vector<uint8_t> late = noise;
    late[late.size() - 2] = 3;
    late.back() = 250;
    std::vector<uint8_t> early = noise;
    early[0] = 0;
    early[1] = 255;
    early[4'000'000] = 1;
    std::vector<uint8_t> apart = noise;  // a 0 first does not end the pass: the 255 is last
    apart[0] = 0;
    apart.back() = 255;
    for (const auto* values : {&noise, &late, &early, &apart}) {
        const fp::Volume volume = volumeOf(*values);
        for (const int threads : {1, 2, 3}) {
            fp::setThreadLimit(threads);
            EXPECT_EQ(fp::intensityRange(volume), histogramEnds(*values)) << threads << " threads";
        }
    }
    fp::setThreadLimit(0);
    EXPECT_EQ(fp::intensityRange(volumeOf({42})), (std::pair<int, int>{42, 42}));
    EXPECT_EQ(fp::intensityRange(fp::Volume{}), (std::pair<int, int>{255, 0}));
}

}  // namespace
