#include "core/mesh/print_summary.h"

#include <gtest/gtest.h>

#include "core/mesh/marching_tetrahedra.h"
#include "core/mesh/mesh_check.h"
#include "core/parallel_for.h"
#include "support/mask_shapes.h"
#include "support/mesh_shapes.h"

namespace {

TEST(PrintSummary, BoxFromItsFaces)
{
    const fp::TriangleMesh box = fp::test::box({-5, 0, 0}, {5, 20, 30});
    ASSERT_TRUE(fp::checkMesh(box).printable());
    const fp::FilamentModel model;
    const fp::PrintSummary s = fp::summarizePrint(box, model);
    EXPECT_DOUBLE_EQ(s.size_mm[0], 10.0);
    EXPECT_DOUBLE_EQ(s.size_mm[1], 20.0);
    EXPECT_DOUBLE_EQ(s.size_mm[2], 30.0);
    EXPECT_NEAR(s.volume_cm3, 6.0, 1e-9);
    EXPECT_NEAR(s.surface_area_cm2, 22.0, 1e-9);
    // Side faces (1800 mm²) carry the perimeters, top and bottom (400 mm²) the solid layers.
    const double wall = model.perimeters * model.line_width_mm;
    const double cap = model.top_bottom_layers * model.layer_height_mm;
    const double shell_mm3 = 1800.0 * wall + 400.0 * cap;
    EXPECT_NEAR(s.shell_volume_cm3, shell_mm3 / 1000.0, 1e-9);
    EXPECT_NEAR(s.filament_solid_g, 6.0 * 1.24, 1e-9);
    EXPECT_NEAR(s.filament_infill_g, (shell_mm3 + (6000.0 - shell_mm3) * 0.15) * 1.24 / 1000.0, 1e-9);
    EXPECT_GT(s.filament_length_m, 0.0);
    EXPECT_EQ(s.triangles, 12);
    EXPECT_EQ(s.stl_bytes, 84 + 12 * 50);
}

TEST(PrintSummary, SmallPartsAreSolid)
{
    // A 1 mm cube is all skin: the infill estimate equals the solid one.
    const fp::PrintSummary s = fp::summarizePrint(fp::test::box({0, 0, 0}, {1, 1, 1}));
    EXPECT_NEAR(s.filament_infill_g, s.filament_solid_g, 1e-12);
}

TEST(PrintSummary, EmptyMeshGivesZeros)
{
    const fp::PrintSummary s = fp::summarizePrint({});
    EXPECT_EQ(s.triangles, 0);
    EXPECT_EQ(s.volume_cm3, 0.0);
    EXPECT_EQ(s.stl_bytes, 84);
}

TEST(PrintSummary, SameNumbersForAnyThreadCountAndAgreesWithTheCheck)
{
    // Summed in fixed blocks on all cores: a mesh of several blocks gives the same bits on 1 and 2 threads.
    const fp::TriangleMesh sphere = fp::extractMarchingTetrahedra(fp::test::sphereMask(90, 40.0));
    ASSERT_GT(sphere.triangles.size(), 4u << 15);
    fp::setThreadLimit(1);
    const fp::PrintSummary one = fp::summarizePrint(sphere);
    fp::setThreadLimit(2);
    const fp::PrintSummary two = fp::summarizePrint(sphere);
    fp::setThreadLimit(0);
    EXPECT_EQ(one.size_mm, two.size_mm);
    EXPECT_EQ(one.volume_cm3, two.volume_cm3);
    EXPECT_EQ(one.surface_area_cm2, two.surface_area_cm2);
    EXPECT_EQ(one.shell_volume_cm3, two.shell_volume_cm3);
    const fp::MeshCheck check = fp::checkMesh(sphere);
    EXPECT_NEAR(one.volume_cm3 * 1000.0, check.volume_mm3, 1e-9 * check.volume_mm3);
    EXPECT_NEAR(one.surface_area_cm2 * 100.0, check.area_mm2, 1e-9 * check.area_mm2);
    for (int k = 0; k < 3; ++k) EXPECT_DOUBLE_EQ(one.size_mm[k], double(check.max[k]) - double(check.min[k]));
}

}  // namespace
