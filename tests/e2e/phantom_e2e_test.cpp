// End to end on the synthetic phantom: the pipeline finds the fetus (and only the fetus) and prints it as one
// closed shell whose volume matches the ground truth.
#include <gtest/gtest.h>

#include "core/mesh/mesh_check.h"
#include "core/pipeline.h"
#include "core/io/stl.h"
#include "phantom/fetal_phantom.h"
#include "support/test_support.h"

namespace {

const fp::Phantom& phantom()
{
    static const fp::Phantom p = fp::makeFetalPhantom({160, 7});
    return p;
}

double dice(const fp::LargeVector<uint8_t>& a, const std::vector<uint8_t>& b)
{
    int64_t both = 0, na = 0, nb = 0;
    for (size_t i = 0; i < a.size(); ++i) {
        both += a[i] & b[i];
        na += a[i];
        nb += b[i];
    }
    return 2.0 * static_cast<double>(both) / static_cast<double>(na + nb);
}

TEST(PhantomEndToEnd, SegmentationMatchesTheTruthMask)
{
    fp::PipelineOptions options;  // threshold: Otsu suggestion, as a user gets by default
    const fp::SegmentationResult result = fp::segmentPrintMask(phantom().volume, options);
    EXPECT_GT(result.components.component_count, 2);  // maternal wall, placenta, debris were there
    EXPECT_GT(dice(result.mask.data, phantom().truth_mask), 0.93) << "threshold " << int(result.threshold);
}

// Stated tolerance: the unsmoothed surface encloses the voxel volume within 3%; Laplacian-40 shrinks it by at
// most 8%; Taubin-50 keeps it within 4%.
TEST(PhantomEndToEnd, PrintedVolumeMatchesTheTruthForEverySmoothing)
{
    const double truth = phantom().truth_volume_mm3;
    for (const auto& [method, tolerance] : std::vector<std::pair<fp::SmoothingMethod, double>>{
             {fp::SmoothingMethod::None, 0.03}, {fp::SmoothingMethod::Laplacian, 0.08}, {fp::SmoothingMethod::Taubin, 0.04}}) {
        fp::PipelineOptions options;
        options.threshold = phantom().suggested_threshold;
        options.smoothing = fp::defaultSmoothing(method);
        const fp::PrintMesh result = fp::buildPrintMesh(phantom().volume, options);
        SCOPED_TRACE(fp::smoothingMethodName(method));
        EXPECT_TRUE(result.check.printable()) << result.check.problems();
        EXPECT_EQ(result.check.shell_count, 1);
        EXPECT_NEAR(result.check.volume_mm3, truth, tolerance * truth);
        fp::test::TempDir dir;
        const fp::MeshCheck file = fp::exportPrintableStl(dir / "fetus.stl", result.mesh, "e2e").check;
        EXPECT_TRUE(file.printable()) << file.problems();
        EXPECT_EQ(file.vertex_count, result.check.vertex_count);  // no two vertices merged by float32 welding
    }
}

}  // namespace
