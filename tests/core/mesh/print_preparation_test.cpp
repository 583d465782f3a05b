#include "core/mesh/print_preparation.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"
#include "core/mesh/mesh_check.h"
#include "support/mesh_shapes.h"

namespace {

// A 10 mm ball and, 15 mm above its centre, a ring of 1.2 mm wire (a separate shell: thin parts do not need one).
fp::TriangleMesh ballAndRing()
{
    fp::TriangleMesh mesh = fp::test::uvSphere(10.0, {30, 40, 50}, 48, 96);
    fp::test::appendMesh(mesh, fp::test::uvTorus(3.0, 0.6, {30, 40, 65}, 96, 16));
    return mesh;
}

TEST(PrintPreparation, WithoutCutOrSizeOnlySummarises)
{
    fp::TriangleMesh mesh = fp::test::uvSphere(10.0, {30, 40, 50}, 16, 32);
    const fp::TriangleMesh original = mesh;
    const fp::PrintReport report = fp::preparePrint(mesh, {});
    EXPECT_FALSE(report.base.has_value());
    EXPECT_FALSE(report.frame.printer_frame);
    EXPECT_FALSE(report.thin_parts_checked);
    EXPECT_EQ(mesh.vertices, original.vertices);
    EXPECT_NEAR(report.summary.volume_cm3, fp::checkMesh(mesh).volume_mm3 / 1000.0, 1e-9);
}

TEST(PrintPreparation, CutThenFrameReportsBaseSupportThinPartsAndSummary)
{
    // The ball alone, cut 5 mm below its centre, printed 40 mm across: no support, no thin parts.
    fp::TriangleMesh ball = fp::test::uvSphere(10.0, {30, 40, 50}, 48, 96);
    fp::PrintOptions options;
    options.cut_plane = fp::CutPlane{{30, 40, 45}, {0, 0, 1}};
    options.size_mm = 40.0;
    const fp::PrintReport report = fp::preparePrint(ball, options);
    ASSERT_TRUE(report.base.has_value());
    EXPECT_NEAR(report.base->area_mm2, 3.14159265 * 75.0, 0.01 * 3.14159265 * 75.0);
    EXPECT_TRUE(report.frame.printer_frame);
    EXPECT_NEAR(report.frame.scale, 2.0, 1e-3);  // 20 mm across -> 40 mm
    EXPECT_TRUE(fp::checkMesh(ball).printable());
    EXPECT_EQ(fp::checkMesh(ball).min[2], 0.0f);
    EXPECT_EQ(report.overhang.triangles, 0);
    EXPECT_TRUE(report.thin_parts_checked);
    EXPECT_TRUE(report.thin_parts.empty());
    EXPECT_NEAR(report.summary.size_mm[0], 40.0, 1e-3);
    EXPECT_EQ(report.summary.triangles, static_cast<int64_t>(ball.triangles.size()));
}

TEST(PrintPreparation, ThinPartsAreLocatedInTheScanToo)
{
    // A 1.2 mm wire ring printed at half size is 0.6 mm thick: a warning, placed back at the ring in the scan.
    fp::TriangleMesh mesh = ballAndRing();
    fp::PrintOptions options;
    options.scale_percent = 50.0;
    const fp::PrintReport report = fp::preparePrint(mesh, options);
    ASSERT_TRUE(report.thin_parts_checked);
    ASSERT_EQ(report.thin_parts.size(), 1u);
    const fp::ThinPartWarning& warning = report.thin_parts[0];
    EXPECT_NEAR(warning.part.min_thickness_mm, 0.6, 0.02);
    EXPECT_NEAR(warning.scan_centroid_mm[0], 30.0, 0.05);
    EXPECT_NEAR(warning.scan_centroid_mm[1], 40.0, 0.05);
    EXPECT_NEAR(warning.scan_centroid_mm[2], 65.0, 0.05);
    // Live previews skip the ray casts.
    fp::TriangleMesh again = ballAndRing();
    options.find_thin_parts = false;
    EXPECT_FALSE(fp::preparePrint(again, options).thin_parts_checked);
}

TEST(PrintPreparation, CutBaseLeavesTheMeshAloneWithoutAPlane)
{
    fp::TriangleMesh mesh = fp::test::uvSphere(10.0, {0, 0, 0}, 8, 16);
    const size_t triangles = mesh.triangles.size();
    EXPECT_FALSE(fp::cutBase(mesh, {}).has_value());
    EXPECT_EQ(mesh.triangles.size(), triangles);
    fp::PrintOptions options;
    options.cut_plane = fp::CutPlane{{0, 0, 20}, {0, 0, 1}};
    EXPECT_THROW(fp::cutBase(mesh, options), fp::Error);
    EXPECT_EQ(mesh.triangles.size(), triangles);  // untouched on failure
}

TEST(PrintPreparation, HonoursCancellation)
{
    fp::TriangleMesh mesh = ballAndRing();
    fp::PrintOptions options;
    options.size_mm = 40.0;
    std::atomic<bool> cancel{true};
    EXPECT_THROW(fp::preparePrint(mesh, options, fp::Progress{nullptr, &cancel}), fp::CancelledError);
}

}  // namespace
