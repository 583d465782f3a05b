#include "core/segmentation/connected_components.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <deque>

#include "core/segmentation/threshold.h"
#include "phantom/fetal_phantom.h"
#include "support/mask_shapes.h"

namespace {

// The former per-voxel breadth-first algorithm, kept here as the reference the run-based one must equal.
bool referenceNeighbour(fp::Connectivity connectivity, int dx, int dy, int dz)
{
    const int nonzero = (dx != 0) + (dy != 0) + (dz != 0);
    if (nonzero == 0) return false;
    switch (connectivity) {
    case fp::Connectivity::Six: return nonzero == 1;
    case fp::Connectivity::Eighteen: return nonzero <= 2;
    case fp::Connectivity::TwentySix: return true;
    case fp::Connectivity::Tetrahedral14: return (dx >= 0 && dy >= 0 && dz >= 0) || (dx <= 0 && dy <= 0 && dz <= 0);
    }
    return false;
}

// Labels 1..n of the set voxels, numbered in x-fastest order of each component's first voxel.
std::vector<int64_t> referenceLabels(const fp::BinaryMask& mask, fp::Connectivity connectivity, std::vector<int64_t>& sizes)
{
    std::vector<int64_t> label(mask.data.size(), 0);
    sizes.clear();
    std::deque<std::array<int64_t, 3>> queue;
    for (int64_t z = 0; z < mask.dims[2]; ++z)
        for (int64_t y = 0; y < mask.dims[1]; ++y)
            for (int64_t x = 0; x < mask.dims[0]; ++x) {
                if (!mask.at(x, y, z) || label[mask.index(x, y, z)] != 0) continue;
                sizes.push_back(0);
                const auto id = static_cast<int64_t>(sizes.size());
                label[mask.index(x, y, z)] = id;
                queue.push_back({x, y, z});
                while (!queue.empty()) {
                    const auto p = queue.front();
                    queue.pop_front();
                    ++sizes.back();
                    for (int dz = -1; dz <= 1; ++dz)
                        for (int dy = -1; dy <= 1; ++dy)
                            for (int dx = -1; dx <= 1; ++dx) {
                                const std::array<int64_t, 3> q{p[0] + dx, p[1] + dy, p[2] + dz};
                                if (!referenceNeighbour(connectivity, dx, dy, dz)) continue;
                                bool inside = true;
                                for (int a = 0; a < 3; ++a) inside = inside && q[a] >= 0 && q[a] < mask.dims[a];
                                if (!inside || !mask.at(q[0], q[1], q[2]) || label[mask.index(q[0], q[1], q[2])]) continue;
                                label[mask.index(q[0], q[1], q[2])] = id;
                                queue.push_back(q);
                            }
                }
            }
    return label;
}

fp::ComponentReport referenceKeepLargest(fp::BinaryMask& mask, fp::Connectivity connectivity)
{
    std::vector<int64_t> sizes;
    const std::vector<int64_t> label = referenceLabels(mask, connectivity, sizes);
    fp::ComponentReport report;
    report.component_count = static_cast<int64_t>(sizes.size());
    int64_t best = 0;
    int64_t total = 0;
    for (size_t i = 0; i < sizes.size(); ++i) {
        total += sizes[i];
        if (sizes[i] > sizes[static_cast<size_t>(best)]) best = static_cast<int64_t>(i);
    }
    for (size_t i = 0; i < mask.data.size(); ++i) mask.data[i] = !sizes.empty() && label[i] == best + 1;
    report.kept_voxels = sizes.empty() ? 0 : sizes[static_cast<size_t>(best)];
    report.discarded_voxels = total - report.kept_voxels;
    std::sort(sizes.begin(), sizes.end(), std::greater<>());
    sizes.resize(std::min<size_t>(10, sizes.size()));
    report.largest_sizes = sizes;
    return report;
}

int64_t referenceFillCavities(fp::BinaryMask& mask)
{
    fp::BinaryMask background(mask.dims);
    for (size_t i = 0; i < mask.data.size(); ++i) background.data[i] = !mask.data[i];
    std::vector<int64_t> sizes;
    const std::vector<int64_t> label = referenceLabels(background, fp::Connectivity::Six, sizes);
    std::vector<bool> open(sizes.size() + 1, false);
    for (int64_t z = 0; z < mask.dims[2]; ++z)
        for (int64_t y = 0; y < mask.dims[1]; ++y)
            for (int64_t x = 0; x < mask.dims[0]; ++x)
                if (x == 0 || y == 0 || z == 0 || x == mask.dims[0] - 1 || y == mask.dims[1] - 1 || z == mask.dims[2] - 1)
                    open[static_cast<size_t>(label[mask.index(x, y, z)])] = true;
    int64_t filled = 0;
    for (size_t i = 0; i < mask.data.size(); ++i)
        if (!mask.data[i] && !open[static_cast<size_t>(label[i])]) {
            mask.data[i] = 1;
            ++filled;
        }
    return filled;
}

void expectSameReport(const fp::ComponentReport& a, const fp::ComponentReport& b)
{
    EXPECT_EQ(a.component_count, b.component_count);
    EXPECT_EQ(a.largest_sizes, b.largest_sizes);
    EXPECT_EQ(a.kept_voxels, b.kept_voxels);
    EXPECT_EQ(a.discarded_voxels, b.discarded_voxels);
}

constexpr fp::Connectivity kConnectivities[] = {fp::Connectivity::Six, fp::Connectivity::Tetrahedral14,
                                                fp::Connectivity::Eighteen, fp::Connectivity::TwentySix};

// Sizes that straddle the 64-voxel words of a row, and depths that split into slabs on two or more cores.
const std::array<int64_t, 3> kRandomDims[] = {{1, 1, 1}, {7, 5, 3}, {64, 3, 20}, {65, 9, 33}, {130, 6, 40}, {3, 40, 50}};

// The reference sequence the fused segmentLargestComponent() must equal.
fp::BinaryMask referenceSegment(const fp::Volume& volume, uint8_t threshold, fp::Connectivity connectivity,
                                bool fill, fp::ComponentReport& report, int64_t& split, int64_t& filled)
{
    fp::BinaryMask mask = fp::thresholdVolume(volume, threshold);
    report = referenceKeepLargest(mask, connectivity);
    split = 0;
    if (connectivity == fp::Connectivity::Eighteen || connectivity == fp::Connectivity::TwentySix) {
        const fp::ComponentReport pieces = referenceKeepLargest(mask, fp::Connectivity::Tetrahedral14);
        split = pieces.discarded_voxels;
        report.kept_voxels = pieces.kept_voxels;
    }
    filled = fill ? referenceFillCavities(mask) : 0;
    return mask;
}

void expectFusedEqualsReference(const fp::Volume& volume, uint8_t threshold)
{
    for (const fp::Connectivity connectivity : kConnectivities)
        for (const bool fill : {false, true}) {
            SCOPED_TRACE(static_cast<int>(connectivity) * 10 + fill);
            fp::ComponentReport report;
            int64_t split = 0;
            int64_t filled = 0;
            const fp::BinaryMask expected = referenceSegment(volume, threshold, connectivity, fill, report, split, filled);
            const fp::LargestComponentMask fused = fp::segmentLargestComponent(volume, threshold, connectivity, fill);
            EXPECT_TRUE(fused.mask.data == expected.data);
            EXPECT_EQ(fused.mask.dims, expected.dims);
            expectSameReport(fused.components, report);
            EXPECT_EQ(fused.surface_split_voxels, split);
            EXPECT_EQ(fused.cavity_voxels_filled, filled);
        }
}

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

TEST(ConnectedComponents, EqualsTheBreadthFirstReferenceOnRandomMasks)
{
    uint64_t seed = 1;
    for (const auto& dims : kRandomDims)
        for (const double fill : {0.1, 0.3, 0.5, 0.7, 0.95})
            for (const fp::Connectivity connectivity : kConnectivities) {
                SCOPED_TRACE(std::to_string(dims[0]) + "x" + std::to_string(dims[1]) + "x" + std::to_string(dims[2]) +
                             " fill " + std::to_string(fill) + " connectivity " + std::to_string(static_cast<int>(connectivity)));
                fp::BinaryMask mask = fp::test::randomMask(dims, fill, ++seed);
                fp::BinaryMask expected = mask;
                const fp::ComponentReport expected_report = referenceKeepLargest(expected, connectivity);
                expectSameReport(fp::keepLargestComponent(mask, connectivity), expected_report);
                EXPECT_TRUE(mask.data == expected.data);
            }
}

TEST(ConnectedComponents, CavityFillingEqualsTheReferenceOnRandomMasks)
{
    uint64_t seed = 100;
    for (const auto& dims : kRandomDims)
        for (const double fill : {0.3, 0.6, 0.75, 0.9}) {
            SCOPED_TRACE(std::to_string(dims[0]) + "x" + std::to_string(dims[1]) + "x" + std::to_string(dims[2]) +
                         " fill " + std::to_string(fill));
            fp::BinaryMask mask = fp::test::randomMask(dims, fill, ++seed);
            fp::BinaryMask expected = mask;
            const int64_t expected_filled = referenceFillCavities(expected);
            EXPECT_EQ(fp::fillCavities(mask), expected_filled);
            EXPECT_TRUE(mask.data == expected.data);
        }
}

TEST(ConnectedComponents, FusedSegmentationEqualsTheReferenceOnRandomVolumes)
{
    uint64_t seed = 200;
    for (const auto& dims : kRandomDims) {
        const fp::BinaryMask noise = fp::test::randomMask(dims, 0.5, ++seed);
        fp::Volume volume;
        volume.dims = dims;
        volume.voxels.resize(noise.data.size());
        // A smooth gradient plus noise: thresholds cut it into many pieces with cavities.
        for (int64_t z = 0; z < dims[2]; ++z)
            for (int64_t y = 0; y < dims[1]; ++y)
                for (int64_t x = 0; x < dims[0]; ++x)
                    volume.voxels[volume.index(x, y, z)] =
                        static_cast<uint8_t>((x * 7 + y * 5 + z * 3) % 200 + 50 * noise.at(x, y, z));
        for (const uint8_t threshold : {0, 1, 100, 180, 255}) {
            SCOPED_TRACE(std::to_string(dims[0]) + "x" + std::to_string(dims[1]) + "x" + std::to_string(dims[2]) +
                         " threshold " + std::to_string(threshold));
            expectFusedEqualsReference(volume, threshold);
        }
    }
}

TEST(ConnectedComponents, FusedSegmentationEqualsTheReferenceOnThePhantom)
{
    const fp::Phantom phantom = fp::makeFetalPhantom({64, 3});
    for (const int offset : {0, -20}) {
        const auto threshold = static_cast<uint8_t>(phantom.suggested_threshold + offset);
        SCOPED_TRACE(threshold);
        expectFusedEqualsReference(phantom.volume, threshold);
    }
}

// The volume's voxels, once read into runs, are freed for the mask: with a LargeBlockReuse alive the mask is made
// in their memory (no fresh block), and it is the same mask.
TEST(ConnectedComponents, FusedSegmentationReleasingTheVoxelsMakesTheSameMaskInTheirMemory)
{
    const fp::Phantom phantom = fp::makeFetalPhantom({160, 3});  // 4 MB of voxels: a large block
    const auto threshold = static_cast<uint8_t>(phantom.suggested_threshold);
    const fp::LargestComponentMask kept = fp::segmentLargestComponent(phantom.volume, threshold, fp::Connectivity::Six, true);
    fp::Volume volume = phantom.volume;
    const uint8_t* voxel_memory = volume.voxels.data();
    const fp::LargeBlockReuse reuse;
    const fp::LargestComponentMask released = fp::segmentLargestComponent(volume, threshold, fp::Connectivity::Six, true,
                                                                           {}, &volume.voxels);
    EXPECT_TRUE(volume.voxels.empty());
    EXPECT_EQ(released.mask.data.data(), voxel_memory);
    EXPECT_TRUE(released.mask.data == kept.mask.data);
    EXPECT_EQ(released.components.kept_voxels, kept.components.kept_voxels);
    EXPECT_EQ(released.cavity_voxels_filled, kept.cavity_voxels_filled);
}

TEST(ConnectedComponents, FusedSegmentationOfABlankVolumeIsEmpty)
{
    fp::Volume volume;
    volume.dims = {5, 4, 3};
    volume.voxels.assign(60, 10);
    const fp::LargestComponentMask result = fp::segmentLargestComponent(volume, 11, fp::Connectivity::Six, true);
    EXPECT_EQ(result.components.component_count, 0);
    EXPECT_EQ(result.mask.countSet(), 0);
    EXPECT_EQ(result.mask.dims, volume.dims);
}

TEST(ConnectedComponents, CancellationStopsTheFusedSegmentationAndCavityFilling)
{
    std::atomic<bool> cancel{true};
    const fp::Phantom phantom = fp::makeFetalPhantom({32, 1});
    EXPECT_THROW(fp::segmentLargestComponent(phantom.volume, phantom.suggested_threshold, fp::Connectivity::Six, true,
                                             fp::Progress{{}, &cancel}),
                 fp::CancelledError);
    auto mask = fp::test::randomMask({30, 30, 30}, 0.7, 3);
    EXPECT_THROW(fp::fillCavities(mask, fp::Progress{{}, &cancel}), fp::CancelledError);
}

TEST(ConnectedComponents, CancellationStopsLabelling)
{
    auto mask = fp::test::randomMask({30, 30, 30}, 0.5, 3);
    std::atomic<bool> cancel{true};
    EXPECT_THROW(fp::keepLargestComponent(mask, fp::Connectivity::Six, fp::Progress{{}, &cancel}), fp::CancelledError);
}

}  // namespace
