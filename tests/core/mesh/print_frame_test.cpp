#include "core/mesh/print_frame.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"
#include "core/mesh/mesh_check.h"
#include "core/mesh/plane_cut.h"
#include "support/mesh_shapes.h"

namespace {

constexpr double kPi = 3.14159265358979323846;

fp::PrintFrameOptions frameOptions(std::optional<fp::CutPlane> base, std::optional<double> size_mm = {},
                                   std::optional<double> scale_percent = {})
{
    fp::PrintFrameOptions options;
    options.base = base;
    options.size_mm = size_mm;
    options.scale_percent = scale_percent;
    return options;
}

void expectRotation(const std::array<double, 9>& r)
{
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
            double d = 0.0;
            for (int k = 0; k < 3; ++k) d += r[i * 3 + k] * r[j * 3 + k];
            EXPECT_NEAR(d, i == j ? 1.0 : 0.0, 1e-12);
        }
    const double det = r[0] * (r[4] * r[8] - r[5] * r[7]) - r[1] * (r[3] * r[8] - r[5] * r[6]) +
                       r[2] * (r[3] * r[7] - r[4] * r[6]);
    EXPECT_NEAR(det, 1.0, 1e-12);
}

TEST(PrintFrame, TurnsTheBaseNormalUp)
{
    const fp::TriangleMesh sphere = fp::test::uvSphere(10.0, {0, 0, 0}, 8, 16);
    for (const std::array<double, 3> n : {std::array<double, 3>{0, 0, 1}, {0, 0, -1}, {1, 0, 0}, {0.3, -2, 0.7},
                                          {1e-9, 0, -1}}) {
        const fp::PrintFrame frame = fp::computePrintFrame(sphere, frameOptions(fp::CutPlane{{0, 0, 0}, n}));
        expectRotation(frame.rotation);
        const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
        const auto z = frame.apply({n[0] / len, n[1] / len, n[2] / len});
        EXPECT_NEAR(z[2] - frame.apply({0, 0, 0})[2], 1.0, 1e-12);
    }
}

TEST(PrintFrame, WithoutSizeOrCutStaysInTheScanFrame)
{
    fp::TriangleMesh mesh = fp::test::uvSphere(10.0, {50, 60, 70}, 8, 16);
    const fp::TriangleMesh original = mesh;
    const fp::PrintFrame frame = fp::computePrintFrame(mesh, {});
    EXPECT_FALSE(frame.printer_frame);
    fp::applyPrintFrame(mesh, frame);
    EXPECT_EQ(mesh.vertices, original.vertices);
}

TEST(PrintFrame, SizeOnlyScalesAndStandsOnTheBed)
{
    fp::TriangleMesh mesh = fp::test::box({10, 20, 30}, {20, 60, 50});
    const fp::PrintFrame frame = fp::computePrintFrame(mesh, frameOptions({}, 80.0));
    EXPECT_DOUBLE_EQ(frame.scale, 2.0);
    EXPECT_NEAR(frame.size_mm[1], 80.0, 1e-9);
    fp::applyPrintFrame(mesh, frame);
    const fp::MeshCheck check = fp::checkMesh(mesh);
    EXPECT_FLOAT_EQ(check.min[0], -10.0f);
    EXPECT_FLOAT_EQ(check.max[1], 40.0f);
    EXPECT_FLOAT_EQ(check.min[2], 0.0f);
    EXPECT_FLOAT_EQ(check.max[2], 40.0f);
    EXPECT_NEAR(fp::computePrintFrame(mesh, frameOptions({}, {}, 50.0)).size_mm[1], 40.0, 1e-6);
}

TEST(PrintFrame, BadSizesAreErrors)
{
    const fp::TriangleMesh mesh = fp::test::box({0, 0, 0}, {1, 1, 1});
    EXPECT_THROW(fp::computePrintFrame(mesh, frameOptions({}, 0.0)), fp::Error);
    EXPECT_THROW(fp::computePrintFrame(mesh, frameOptions({}, NAN)), fp::Error);
    EXPECT_THROW(fp::computePrintFrame(mesh, frameOptions({}, {}, -5.0)), fp::Error);
    EXPECT_THROW(fp::computePrintFrame(mesh, frameOptions({}, 10.0, 50.0)), fp::Error);
}

TEST(PrintFrame, CutSphereStandsOnItsBase)
{
    const fp::TriangleMesh sphere = fp::test::uvSphere(20.0, {7, 8, 9}, 64, 128);
    const std::array<double, 3> n{0.4, -0.2, 0.9};
    const fp::PlaneCutResult cut = fp::cutByPlane(sphere, {{7 - 0.4 * 5, 8 + 0.2 * 5, 9 - 0.9 * 5}, n});
    fp::TriangleMesh mesh = cut.mesh;
    const fp::PrintFrame frame = fp::computePrintFrame(mesh, frameOptions(cut.plane, 80.0));
    fp::applyPrintFrame(mesh, frame);
    const fp::MeshCheck check = fp::checkMesh(mesh);
    EXPECT_TRUE(check.printable()) << check.problems();
    EXPECT_EQ(check.min[2], 0.0f);
    EXPECT_NEAR(std::max({check.max[0] - check.min[0], check.max[1] - check.min[1], check.max[2] - check.min[2]}), 80.0,
                1e-3);
    EXPECT_NEAR(check.min[0] + check.max[0], 0.0, 1e-3);
    EXPECT_NEAR(check.min[1] + check.max[1], 0.0, 1e-3);
    for (const uint32_t f : cut.base_triangles)
        for (const uint32_t v : mesh.triangles[f]) EXPECT_NEAR(mesh.vertices[v][2], 0.0, 1e-4);
    // The kept part is more than a hemisphere, but its lowest ring is above the 45° zone: no support needed.
    EXPECT_EQ(fp::measureOverhang(mesh).triangles, 0);
}

TEST(PrintFrame, OverhangOfADeepCutBall)
{
    // Cut 17 mm below the centre of a 20 mm ball: the zone from 17 to 14.14 mm below faces down by over 45°.
    const double radius = 20.0;
    const fp::TriangleMesh sphere = fp::test::uvSphere(radius, {0, 0, 0}, 128, 256);
    const fp::PlaneCutResult cut = fp::cutByPlane(sphere, {{0, 0, -17}, {0, 0, 1}});
    fp::TriangleMesh mesh = cut.mesh;
    fp::applyPrintFrame(mesh, fp::computePrintFrame(mesh, frameOptions(cut.plane)));
    const fp::OverhangReport overhang = fp::measureOverhang(mesh);
    const double zone = 2 * kPi * radius * (17.0 - radius * std::sqrt(0.5));
    EXPECT_NEAR(overhang.area_mm2, zone, 0.03 * zone);
    EXPECT_NEAR(overhang.centroid_mm[0], 0.0, 0.05);
    EXPECT_GT(overhang.centroid_mm[2], 0.0);
    EXPECT_LT(overhang.centroid_mm[2], 3.0);
    // The base itself never counts.
    EXPECT_GT(cut.base_area_mm2, 100.0);
}

}  // namespace
