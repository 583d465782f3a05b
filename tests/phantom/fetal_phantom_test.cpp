#include "phantom/fetal_phantom.h"

#include <gtest/gtest.h>

#include "core/io/metaimage_reader.h"
#include "support/test_support.h"

#include <algorithm>
#include <atomic>
#include <map>
#include <utility>
#include <vector>

namespace {

using fp::PhantomTissue;

// Generated once per (size, seed) for the whole test binary.
const fp::Phantom& phantom(int64_t size, uint64_t seed = 1)
{
    static std::map<std::pair<int64_t, uint64_t>, fp::Phantom> cache;
    auto it = cache.find({size, seed});
    if (it == cache.end()) it = cache.emplace(std::pair{size, seed}, fp::makeFetalPhantom({size, seed})).first;
    return it->second;
}

PhantomTissue tissue(const fp::Phantom& p, size_t i) { return static_cast<PhantomTissue>(p.tissue[i]); }

bool isMaternal(PhantomTissue t) { return t == PhantomTissue::Maternal || t == PhantomTissue::Placenta; }

// Calls f(neighbour index) for each 6-neighbour of voxel i inside the n³ grid.
template <typename F>
void forEachNeighbour(int64_t n, size_t i, F&& f)
{
    const auto index = static_cast<int64_t>(i);
    const int64_t x = index % n, y = (index / n) % n, z = index / (n * n);
    if (x > 0) f(i - 1);
    if (x + 1 < n) f(i + 1);
    if (y > 0) f(i - n);
    if (y + 1 < n) f(i + n);
    if (z > 0) f(i - n * n);
    if (z + 1 < n) f(i + n * n);
}

// 6-connected components of the voxels with mask[i] != 0: label 1..count per voxel, 0 elsewhere.
std::vector<int> components(const std::vector<uint8_t>& mask, int64_t n, int* count)
{
    std::vector<int> label(mask.size(), 0);
    std::vector<size_t> queue;
    *count = 0;
    for (size_t seed = 0; seed < mask.size(); ++seed) {
        if (mask[seed] == 0 || label[seed] != 0) continue;
        label[seed] = ++*count;
        queue.assign(1, seed);
        for (size_t head = 0; head < queue.size(); ++head)
            forEachNeighbour(n, queue[head], [&](size_t j) {
                if (mask[j] != 0 && label[j] == 0) {
                    label[j] = *count;
                    queue.push_back(j);
                }
            });
    }
    return label;
}

bool onBorder(int64_t n, size_t i)
{
    const auto index = static_cast<int64_t>(i);
    const int64_t x = index % n, y = (index / n) % n, z = index / (n * n);
    return x == 0 || y == 0 || z == 0 || x == n - 1 || y == n - 1 || z == n - 1;
}

// The pipeline's segmentation in miniature: voxels >= threshold, largest 6-component, enclosed background filled.
std::vector<uint8_t> segment(const fp::Phantom& p, uint8_t threshold)
{
    const int64_t n = p.volume.dims[0];
    std::vector<uint8_t> mask(p.volume.voxels.size());
    for (size_t i = 0; i < mask.size(); ++i) mask[i] = p.volume.voxels[i] >= threshold;
    int count = 0;
    const std::vector<int> label = components(mask, n, &count);
    std::vector<size_t> sizes(static_cast<size_t>(count) + 1, 0);
    for (int l : label) ++sizes[static_cast<size_t>(l)];
    const auto largest = static_cast<int>(std::max_element(sizes.begin() + 1, sizes.end()) - sizes.begin());
    std::vector<uint8_t> background(mask.size());
    for (size_t i = 0; i < mask.size(); ++i) background[i] = label[i] != largest;
    const std::vector<int> holes = components(background, n, &count);
    std::vector<uint8_t> open_label(static_cast<size_t>(count) + 1, 0);
    for (size_t i = 0; i < mask.size(); ++i)
        if (holes[i] != 0 && onBorder(n, i)) open_label[static_cast<size_t>(holes[i])] = 1;
    std::vector<uint8_t> solid(mask.size());
    for (size_t i = 0; i < mask.size(); ++i) solid[i] = holes[i] == 0 || open_label[static_cast<size_t>(holes[i])] == 0;
    return solid;
}

// Fraction of values in [lo, hi].
double fractionWithin(const std::vector<uint8_t>& values, int lo, int hi)
{
    const auto inside = std::count_if(values.begin(), values.end(), [&](uint8_t v) { return v >= lo && v <= hi; });
    return values.empty() ? 0.0 : static_cast<double>(inside) / static_cast<double>(values.size());
}

double mean(const std::vector<uint8_t>& values)
{
    double sum = 0;
    for (uint8_t v : values) sum += v;
    return values.empty() ? 0.0 : sum / static_cast<double>(values.size());
}

// True when every voxel of the 3×3×3 block around i (all inside the grid) has the given tissue.
bool surroundedBy(const fp::Phantom& p, size_t i, PhantomTissue t)
{
    const int64_t n = p.volume.dims[0];
    const auto index = static_cast<int64_t>(i);
    const int64_t x = index % n, y = (index / n) % n, z = index / (n * n);
    if (x == 0 || y == 0 || z == 0 || x == n - 1 || y == n - 1 || z == n - 1) return false;
    for (int64_t dz = -1; dz <= 1; ++dz)
        for (int64_t dy = -1; dy <= 1; ++dy)
            for (int64_t dx = -1; dx <= 1; ++dx)
                if (tissue(p, p.volume.index(x + dx, y + dy, z + dz)) != t) return false;
    return true;
}

int64_t voxelAt(const fp::Phantom& p, double mm) { return static_cast<int64_t>(mm / p.volume.spacing[0]); }

TEST(FetalPhantom, SameSeedGivesIdenticalBytes)
{
    const fp::Phantom a = fp::makeFetalPhantom({64, 7});
    const fp::Phantom b = fp::makeFetalPhantom({64, 7});
    EXPECT_EQ(a.volume.voxels, b.volume.voxels);
    EXPECT_EQ(a.truth_mask, b.truth_mask);
    EXPECT_EQ(a.tissue, b.tissue);
    EXPECT_EQ(a.truth_volume_mm3, b.truth_volume_mm3);
}

TEST(FetalPhantom, DifferentSeedChangesSpeckleAndDebrisNotAnatomy)
{
    const fp::Phantom& a = phantom(64, 1);
    const fp::Phantom& b = phantom(64, 2);
    size_t differing = 0;
    for (size_t i = 0; i < a.volume.voxels.size(); ++i) differing += a.volume.voxels[i] != b.volume.voxels[i];
    EXPECT_GT(differing, a.volume.voxels.size() / 2);
    EXPECT_EQ(a.truth_mask, b.truth_mask);
    for (size_t i = 0; i < a.tissue.size(); ++i) {
        if (a.tissue[i] == b.tissue[i]) continue;
        const bool debris_moved = (tissue(a, i) == PhantomTissue::Debris && tissue(b, i) == PhantomTissue::Fluid) ||
                                  (tissue(a, i) == PhantomTissue::Fluid && tissue(b, i) == PhantomTissue::Debris);
        ASSERT_TRUE(debris_moved) << "voxel " << i;
    }
}

TEST(FetalPhantom, GridFollowsSizeIncludingOddSizes)
{
    for (const int64_t n : {8, 17, 33, 64, 101}) {
        SCOPED_TRACE(n);
        const fp::Phantom p = fp::makeFetalPhantom({n, 3});
        const double spacing = 150.0 / static_cast<double>(n);
        EXPECT_EQ(p.volume.dims, (std::array<int64_t, 3>{n, n, n}));
        EXPECT_EQ(p.volume.spacing, (std::array<double, 3>{spacing, spacing, spacing}));
        EXPECT_EQ(p.volume.origin, (std::array<double, 3>{spacing / 2, spacing / 2, spacing / 2}));
        EXPECT_EQ(p.volume.direction, (std::array<double, 9>{1, 0, 0, 0, 1, 0, 0, 0, 1}));
        EXPECT_TRUE(p.volume.mapping.identity());
        const auto count = static_cast<size_t>(n * n * n);
        EXPECT_EQ(p.volume.voxels.size(), count);
        EXPECT_EQ(p.truth_mask.size(), count);
        EXPECT_EQ(p.tissue.size(), count);
        EXPECT_TRUE(std::all_of(p.truth_mask.begin(), p.truth_mask.end(), [](uint8_t v) { return v <= 1; }));
        EXPECT_GT(std::count(p.truth_mask.begin(), p.truth_mask.end(), 1), 0);
    }
}

TEST(FetalPhantom, TruthIsOneComponentLeavingThroughTheFootEnd)
{
    for (const int64_t n : {48, 65, 128}) {
        SCOPED_TRACE(n);
        const fp::Phantom& p = phantom(n);
        int count = 0;
        components(p.truth_mask, n, &count);
        EXPECT_EQ(count, 1);
        // Which of the six faces the truth touches: only z = 0, where the trunk leaves the volume.
        bool touches[6] = {};
        for (size_t i = 0; i < p.truth_mask.size(); ++i) {
            if (p.truth_mask[i] == 0) continue;
            const auto index = static_cast<int64_t>(i);
            const int64_t c[3] = {index % n, (index / n) % n, index / (n * n)};
            for (int a = 0; a < 3; ++a) {
                touches[2 * a] |= c[a] == 0;
                touches[2 * a + 1] |= c[a] == n - 1;
            }
        }
        EXPECT_TRUE(touches[4]);
        EXPECT_FALSE(touches[0] || touches[1] || touches[2] || touches[3] || touches[5]);
    }
}

TEST(FetalPhantom, TruthHasItsCavitiesFilled)
{
    const int64_t n = 96;
    const fp::Phantom& p = phantom(n);
    std::vector<uint8_t> cavity_values;
    size_t tissue_voxels = 0;
    for (size_t i = 0; i < p.tissue.size(); ++i) {
        EXPECT_EQ(p.truth_mask[i] != 0, fp::isFetal(tissue(p, i))) << "voxel " << i;
        if (tissue(p, i) == PhantomTissue::Cavity) cavity_values.push_back(p.volume.voxels[i]);
        tissue_voxels += tissue(p, i) == PhantomTissue::Fetus || tissue(p, i) == PhantomTissue::FetalLimb;
    }
    // Stomach and two ventricles: dark, enclosed, and counted in the truth.
    EXPECT_GT(cavity_values.size(), 500u);
    EXPECT_LT(mean(cavity_values), 70.0);
    EXPECT_EQ(static_cast<size_t>(std::count(p.truth_mask.begin(), p.truth_mask.end(), 1)),
              tissue_voxels + cavity_values.size());
    // No background is left enclosed: every non-truth component reaches the border.
    std::vector<uint8_t> background(p.truth_mask.size());
    for (size_t i = 0; i < background.size(); ++i) background[i] = p.truth_mask[i] == 0;
    int count = 0;
    const std::vector<int> label = components(background, n, &count);
    std::vector<uint8_t> reaches_border(static_cast<size_t>(count) + 1, 0);
    for (size_t i = 0; i < label.size(); ++i)
        if (label[i] != 0 && onBorder(n, i)) reaches_border[static_cast<size_t>(label[i])] = 1;
    EXPECT_TRUE(std::all_of(reaches_border.begin() + 1, reaches_border.end(), [](uint8_t r) { return r == 1; }));
}

TEST(FetalPhantom, FluidSeparatesFetusFromMaternalTissue)
{
    for (const int64_t n : {64, 128}) {
        SCOPED_TRACE(n);
        const fp::Phantom& p = phantom(n);
        size_t touching = 0;
        for (size_t i = 0; i < p.truth_mask.size(); ++i) {
            if (p.truth_mask[i] == 0) continue;
            forEachNeighbour(n, i, [&](size_t j) {
                touching += isMaternal(tissue(p, j)) && p.volume.voxels[j] >= p.suggested_threshold;
            });
        }
        EXPECT_EQ(touching, 0u);
    }
}

TEST(FetalPhantom, ThresholdAndLargestComponentIsolateTheFetus)
{
    for (const int64_t n : {64, 128}) {
        SCOPED_TRACE(n);
        const fp::Phantom& p = phantom(n);
        const std::vector<uint8_t> solid = segment(p, p.suggested_threshold);
        size_t both = 0, in_solid = 0, in_truth = 0, maternal = 0;
        for (size_t i = 0; i < solid.size(); ++i) {
            both += solid[i] && p.truth_mask[i];
            in_solid += solid[i];
            in_truth += p.truth_mask[i];
            maternal += solid[i] && isMaternal(tissue(p, i));
        }
        EXPECT_EQ(maternal, 0u);
        const double dice = 2.0 * static_cast<double>(both) / static_cast<double>(in_solid + in_truth);
        EXPECT_GT(dice, 0.98);
    }
}

TEST(FetalPhantom, IntensitiesMatchTheScene)
{
    const fp::Phantom& p = phantom(128);
    std::vector<uint8_t> fetal, fluid, deep_fluid, maternal;
    for (size_t i = 0; i < p.tissue.size(); ++i) {
        const uint8_t v = p.volume.voxels[i];
        switch (tissue(p, i)) {
        case PhantomTissue::Fetus:
        case PhantomTissue::FetalLimb: fetal.push_back(v); break;
        case PhantomTissue::Fluid:
            fluid.push_back(v);
            if (surroundedBy(p, i, PhantomTissue::Fluid)) deep_fluid.push_back(v);
            break;
        case PhantomTissue::Maternal:
        case PhantomTissue::Placenta: maternal.push_back(v); break;
        default: break;
        }
    }
    EXPECT_GT(mean(fetal), 130.0);
    EXPECT_LT(mean(fetal), 170.0);
    EXPECT_GT(fractionWithin(fetal, 100, 210), 0.95);
    EXPECT_GT(mean(fluid), 15.0);
    EXPECT_LT(mean(fluid), 35.0);
    // Away from edges (no blur from tissue) fluid is bounded: 24 ± 15, darker only in the shadow.
    EXPECT_EQ(fractionWithin(deep_fluid, 6, 40), 1.0);
    EXPECT_GT(mean(maternal), 120.0);
    EXPECT_LT(mean(maternal), 170.0);
    EXPECT_GT(fractionWithin(maternal, 100, 210), 0.9);
    EXPECT_GT(p.suggested_threshold, 40);
    EXPECT_LT(p.suggested_threshold, 110);
}

TEST(FetalPhantom, TruthVolumeIsVoxelCountTimesVoxelVolume)
{
    for (const int64_t n : {64, 101}) {
        const fp::Phantom p = fp::makeFetalPhantom({n, 5});
        const double s = p.volume.spacing[0];
        const auto count = static_cast<double>(std::count(p.truth_mask.begin(), p.truth_mask.end(), 1));
        EXPECT_DOUBLE_EQ(p.truth_volume_mm3, count * s * s * s);
        // A fetal head, trunk and arm of about 0.33 litres whatever the resolution.
        EXPECT_NEAR(p.truth_volume_mm3, 328000.0, 10000.0);
    }
}

TEST(FetalPhantom, ShadowDarkensFluidBehindTheArm)
{
    const fp::Phantom& p = phantom(128);
    const int64_t n = 128;
    std::vector<uint8_t> behind, clear;
    for (int64_t z = 0; z < n; ++z)
        for (int64_t x = 0; x < n; ++x) {
            bool limb_above = false;
            for (int64_t y = 0; y < n; ++y) {
                const size_t i = p.volume.index(x, y, z);
                if (tissue(p, i) == PhantomTissue::FetalLimb) limb_above = true;
                if (!surroundedBy(p, i, PhantomTissue::Fluid)) continue;
                (limb_above ? behind : clear).push_back(p.volume.voxels[i]);
            }
        }
    ASSERT_GT(behind.size(), 1000u);
    EXPECT_LT(mean(behind), 0.85 * mean(clear));
}

TEST(FetalPhantom, DebrisFloatsFreeInTheFluid)
{
    const int64_t n = 128;
    const fp::Phantom& p = phantom(n);
    size_t debris = 0, touching = 0;
    for (size_t i = 0; i < p.tissue.size(); ++i) {
        if (tissue(p, i) != PhantomTissue::Debris) continue;
        ++debris;
        forEachNeighbour(n, i, [&](size_t j) { touching += fp::isFetal(tissue(p, j)) || isMaternal(tissue(p, j)); });
    }
    EXPECT_GT(debris, 50u);
    EXPECT_EQ(touching, 0u);
}

TEST(FetalPhantom, FingersAreSeparateWhenVoxelsAreFineEnough)
{
    // A row across the hand 80 mm up and 40 mm deep: four fingers at 128³, one mitten at 64³.
    for (const auto& [n, expected] : {std::pair<int64_t, int>{128, 4}, std::pair<int64_t, int>{64, 1}}) {
        SCOPED_TRACE(n);
        const fp::Phantom& p = phantom(n);
        const int64_t y = voxelAt(p, 40.0), z = voxelAt(p, 80.0);
        int runs = 0;
        bool previous = false;
        for (int64_t x = voxelAt(p, 88.0); x <= voxelAt(p, 125.0); ++x) {
            const bool limb = tissue(p, p.volume.index(x, y, z)) == PhantomTissue::FetalLimb;
            runs += limb && !previous;
            previous = limb;
        }
        EXPECT_EQ(runs, expected);
    }
}

TEST(FetalPhantom, NoseTipIsTheFetalPointNearestTheProbe)
{
    const fp::Phantom& p = phantom(128);
    const int64_t n = 128;
    for (int64_t y = 0; y < n; ++y)
        for (int64_t z = 0; z < n; ++z)
            for (int64_t x = 0; x < n; ++x) {
                if (p.truth_mask[p.volume.index(x, y, z)] == 0) continue;
                const auto centre = p.volume.toPhysical(static_cast<double>(x), static_cast<double>(y),
                                                        static_cast<double>(z));
                EXPECT_NEAR(centre[0], 75.0, 4.0);
                EXPECT_NEAR(centre[1], 32.5, 2.0);
                EXPECT_NEAR(centre[2], 78.0, 4.0);
                return;
            }
    FAIL() << "empty truth";
}

TEST(FetalPhantom, CancelledProgressStopsGeneration)
{
    std::atomic<bool> cancel{true};
    EXPECT_THROW(fp::makeFetalPhantom({32, 1}, fp::Progress{nullptr, &cancel}), fp::CancelledError);
    int reports = 0;
    fp::makeFetalPhantom({32, 1}, fp::Progress{[&](std::string_view, double) { ++reports; }, nullptr});
    EXPECT_GE(reports, 3);
}

TEST(FetalPhantom, BundledSampleIsTheGeneratorOutput)
{
    // data/sample-fetus*.mha come from scripts/make_sample.sh (size 128, seed 4); rerun it after changing the scene.
    const fp::Phantom& p = phantom(128, 4);
    const fp::Volume sample = fp::readMetaImage(fp::test::sourceDir() / "data" / "sample-fetus.mha");
    const fp::Volume truth = fp::readMetaImage(fp::test::sourceDir() / "data" / "sample-fetus-truth.mha");
    EXPECT_EQ(sample.dims, p.volume.dims);
    EXPECT_EQ(sample.spacing, p.volume.spacing);
    EXPECT_EQ(sample.origin, p.volume.origin);
    EXPECT_TRUE(sample.voxels == p.volume.voxels) << "data/sample-fetus.mha is stale: run scripts/make_sample.sh";
    EXPECT_TRUE(truth.voxels == p.truth_mask) << "data/sample-fetus-truth.mha is stale: run scripts/make_sample.sh";
}

}  // namespace
