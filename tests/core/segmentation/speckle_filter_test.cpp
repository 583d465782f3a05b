#include "core/segmentation/speckle_filter.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <random>
#include <vector>

namespace {

using Dims = std::array<int64_t, 3>;

fp::Volume randomVolume(const Dims& dims, uint32_t seed, int levels = 256)
{
    std::mt19937 random(seed);
    std::uniform_int_distribution<int> value(0, levels - 1);
    fp::Volume volume;
    volume.dims = dims;
    volume.voxels.resize(static_cast<size_t>(volume.voxelCount()));
    for (auto& v : volume.voxels) v = static_cast<uint8_t>(value(random) * (255 / std::max(1, levels - 1)));
    return volume;
}

int64_t clampIndex(int64_t i, int64_t n) { return std::clamp<int64_t>(i, 0, n - 1); }

// The definition: each voxel's (2r + 1)³ neighbourhood with edge voxels repeated, nth_element for the median.
std::vector<uint8_t> naiveMedian(const fp::Volume& volume, int r)
{
    const auto [nx, ny, nz] = volume.dims;
    std::vector<uint8_t> out(volume.voxels.size());
    std::vector<uint8_t> window;
    for (int64_t z = 0; z < nz; ++z)
        for (int64_t y = 0; y < ny; ++y)
            for (int64_t x = 0; x < nx; ++x) {
                window.clear();
                for (int dz = -r; dz <= r; ++dz)
                    for (int dy = -r; dy <= r; ++dy)
                        for (int dx = -r; dx <= r; ++dx)
                            window.push_back(volume.at(clampIndex(x + dx, nx), clampIndex(y + dy, ny),
                                                       clampIndex(z + dz, nz)));
                const auto middle = window.begin() + static_cast<ptrdiff_t>(window.size() / 2);
                std::nth_element(window.begin(), middle, window.end());
                out[volume.index(x, y, z)] = *middle;
            }
    return out;
}

// The definition in double precision: a full 3-D sum of the product of the three 1-D Gaussians (3σ, clamped).
std::vector<double> naiveGaussian(const fp::Volume& volume, double sigma_mm)
{
    std::array<std::vector<double>, 3> w;
    for (int a = 0; a < 3; ++a) {
        const double s = sigma_mm / volume.spacing[a];
        const auto r = std::min<int64_t>(static_cast<int64_t>(std::ceil(3.0 * s)), volume.dims[a] - 1);
        double sum = 0.0;
        for (int64_t i = -r; i <= r; ++i) {
            w[a].push_back(std::exp(-static_cast<double>(i * i) / (2.0 * s * s)));
            sum += w[a].back();
        }
        for (double& x : w[a]) x /= sum;
    }
    const auto [nx, ny, nz] = volume.dims;
    const auto rx = static_cast<int64_t>(w[0].size() / 2), ry = static_cast<int64_t>(w[1].size() / 2),
               rz = static_cast<int64_t>(w[2].size() / 2);
    std::vector<double> out(volume.voxels.size());
    for (int64_t z = 0; z < nz; ++z)
        for (int64_t y = 0; y < ny; ++y)
            for (int64_t x = 0; x < nx; ++x) {
                double sum = 0.0;
                for (int64_t k = -rz; k <= rz; ++k)
                    for (int64_t j = -ry; j <= ry; ++j)
                        for (int64_t i = -rx; i <= rx; ++i)
                            sum += w[0][i + rx] * w[1][j + ry] * w[2][k + rz] *
                                   volume.at(clampIndex(x + i, nx), clampIndex(y + j, ny), clampIndex(z + k, nz));
                out[volume.index(x, y, z)] = sum;
            }
    return out;
}

// Sizes around the 16-voxel lane width and thinner than the filter, so every border case is hit.
const std::vector<Dims> kShapes = {{1, 1, 1}, {2, 3, 1}, {16, 4, 3}, {17, 5, 4}, {33, 7, 6}, {5, 40, 2}, {31, 2, 9}};

TEST(SpeckleFilter, MedianThreeMatchesTheDefinitionEverywhereIncludingBorders)
{
    uint32_t seed = 1;
    for (const Dims& dims : kShapes)
        for (int levels : {256, 3}) {  // 3 levels: many ties
            SCOPED_TRACE(testing::Message() << dims[0] << "x" << dims[1] << "x" << dims[2] << " levels " << levels);
            const fp::Volume volume = randomVolume(dims, seed++, levels);
            EXPECT_EQ(fp::medianFilter(volume, 1).voxels, naiveMedian(volume, 1));
        }
}

TEST(SpeckleFilter, MedianFiveMatchesTheDefinitionEverywhereIncludingBorders)
{
    uint32_t seed = 100;
    for (const Dims& dims : kShapes)
        for (int levels : {256, 3}) {
            SCOPED_TRACE(testing::Message() << dims[0] << "x" << dims[1] << "x" << dims[2] << " levels " << levels);
            const fp::Volume volume = randomVolume(dims, seed++, levels);
            EXPECT_EQ(fp::medianFilter(volume, 2).voxels, naiveMedian(volume, 2));
        }
}

TEST(SpeckleFilter, MedianRemovesIsolatedSpeckleAndKeepsGeometry)
{
    fp::Volume volume;
    volume.dims = {20, 20, 20};
    volume.spacing = {0.4, 0.5, 0.6};
    volume.origin = {1, 2, 3};
    volume.voxels.assign(8000, 40);
    volume.voxels[volume.index(10, 10, 10)] = 250;
    volume.voxels[volume.index(0, 19, 5)] = 250;
    const fp::Volume out = fp::medianFilter(volume, 1);
    EXPECT_TRUE(std::ranges::all_of(out.voxels, [](uint8_t v) { return v == 40; }));
    EXPECT_EQ(out.dims, volume.dims);
    EXPECT_EQ(out.spacing, volume.spacing);
    EXPECT_EQ(out.origin, volume.origin);
}

TEST(SpeckleFilter, GaussianMatchesTheDefinitionWithAnisotropicSpacing)
{
    uint32_t seed = 7;
    for (const Dims& dims : kShapes)
        for (double sigma : {0.3, 1.0, 2.5}) {
            SCOPED_TRACE(testing::Message() << dims[0] << "x" << dims[1] << "x" << dims[2] << " sigma " << sigma);
            fp::Volume volume = randomVolume(dims, seed++);
            volume.spacing = {0.5, 1.0, 0.8};
            const std::vector<double> expected = naiveGaussian(volume, sigma);
            const fp::Volume out = fp::gaussianFilter(volume, sigma);
            ASSERT_EQ(out.voxels.size(), expected.size());
            for (size_t n = 0; n < expected.size(); ++n) {
                // Float rounding may tip a value sitting on .5 either way; anything else is exact.
                const double rounded = std::floor(expected[n] + 0.5);
                if (std::abs(expected[n] - std::floor(expected[n]) - 0.5) > 1e-3)
                    EXPECT_EQ(out.voxels[n], rounded) << n;
                else
                    EXPECT_NEAR(out.voxels[n], rounded, 1.0) << n;
            }
        }
}

TEST(SpeckleFilter, GaussianSpreadsFurtherAlongFinerAxes)
{
    fp::Volume volume;
    volume.dims = {21, 21, 21};
    volume.spacing = {0.5, 1.0, 2.0};
    volume.voxels.assign(21 * 21 * 21, 0);
    volume.voxels[volume.index(10, 10, 10)] = 255;
    // A wide pulse so the spread survives rounding: the 5³ block around the centre.
    for (int z = 8; z <= 12; ++z)
        for (int y = 8; y <= 12; ++y)
            for (int x = 8; x <= 12; ++x) volume.voxels[volume.index(x, y, z)] = 255;
    const fp::Volume out = fp::gaussianFilter(volume, 1.5);
    auto extent = [&](int axis) {
        int reach = 0;
        for (int d = 0; d <= 10; ++d) {
            std::array<int64_t, 3> p{10, 10, 10};
            p[axis] += d;
            if (out.at(p[0], p[1], p[2]) > 0) reach = d;
        }
        return reach;
    };
    EXPECT_GT(extent(0), extent(1));
    EXPECT_GT(extent(1), extent(2));
}

TEST(SpeckleFilter, ConstantVolumesStayConstant)
{
    fp::Volume volume;
    volume.dims = {19, 6, 5};
    volume.voxels.assign(19 * 6 * 5, 137);
    for (const char* name : {"median3", "median5", "gaussian:2"}) {
        const fp::Volume out = fp::applySpeckleFilter(volume, *fp::parseSpeckleFilter(name));
        EXPECT_TRUE(std::ranges::all_of(out.voxels, [](uint8_t v) { return v == 137; })) << name;
    }
}

TEST(SpeckleFilter, ParsesTheCommandLineNamesAndRefusesOthers)
{
    EXPECT_EQ(fp::parseSpeckleFilter("none")->kind, fp::SpeckleFilterKind::None);
    EXPECT_EQ(fp::parseSpeckleFilter("median3")->kind, fp::SpeckleFilterKind::Median3);
    EXPECT_EQ(fp::parseSpeckleFilter("median5")->kind, fp::SpeckleFilterKind::Median5);
    const auto gaussian = fp::parseSpeckleFilter("gaussian:1.25");
    ASSERT_TRUE(gaussian.has_value());
    EXPECT_EQ(gaussian->kind, fp::SpeckleFilterKind::Gaussian);
    EXPECT_DOUBLE_EQ(gaussian->sigma_mm, 1.25);
    EXPECT_EQ(fp::speckleFilterName(*gaussian), "gaussian:1.25");
    EXPECT_EQ(fp::speckleFilterName(*fp::parseSpeckleFilter("median5")), "median5");
    for (const char* bad : {"", "median", "median7", "gaussian", "gaussian:", "gaussian:0", "gaussian:-1",
                            "gaussian:1mm", "gaussian:nan", "gaussian:11", "Median3"})
        EXPECT_FALSE(fp::parseSpeckleFilter(bad).has_value()) << bad;
}

TEST(SpeckleFilter, NoneReturnsTheVolumeUnchanged)
{
    const fp::Volume volume = randomVolume({9, 8, 7}, 3);
    EXPECT_EQ(fp::applySpeckleFilter(volume, {}).voxels, volume.voxels);
}

TEST(SpeckleFilter, ReportsProgressAndCancels)
{
    const fp::Volume volume = randomVolume({64, 64, 64}, 5);
    for (const char* name : {"median3", "median5", "gaussian:1"}) {
        SCOPED_TRACE(name);
        const fp::SpeckleFilter filter = *fp::parseSpeckleFilter(name);
        std::vector<double> fractions;
        fp::Progress progress{[&](std::string_view stage, double f) {
            EXPECT_EQ(stage, "filter");
            fractions.push_back(f);
        }};
        fp::applySpeckleFilter(volume, filter, progress);
        ASSERT_GE(fractions.size(), 3u);
        EXPECT_TRUE(std::ranges::is_sorted(fractions));
        EXPECT_EQ(fractions.front(), 0.0);
        EXPECT_EQ(fractions.back(), 1.0);

        std::atomic<bool> cancel{false};
        int reports = 0;
        fp::Progress cancelling{[&](std::string_view, double) {
                                    if (++reports == 2) cancel = true;
                                },
                                &cancel};
        EXPECT_THROW(fp::applySpeckleFilter(volume, filter, cancelling), fp::CancelledError);
    }
}

}  // namespace
