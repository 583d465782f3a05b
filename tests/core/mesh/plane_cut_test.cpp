#include "core/mesh/plane_cut.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/error.h"
#include "core/mesh/marching_tetrahedra.h"
#include "core/mesh/mesh_check.h"
#include "core/pipeline.h"
#include "phantom/fetal_phantom.h"
#include "support/mask_shapes.h"
#include "support/mesh_shapes.h"

namespace {

constexpr double kPi = 3.14159265358979323846;

// Every cut must give this: strict check, one shell, no two vertices at one float position, cap on the plane.
void expectCleanCut(const fp::PlaneCutResult& cut)
{
    const fp::MeshCheck check = fp::checkMesh(cut.mesh);
    EXPECT_TRUE(check.printable()) << check.problems();
    EXPECT_EQ(check.shell_count, 1);
    EXPECT_EQ(fp::weldByPosition(cut.mesh).vertices.size(), cut.mesh.vertices.size());
    ASSERT_FALSE(cut.base_triangles.empty());
    const auto& n = cut.plane.normal;
    const auto& o = cut.plane.point;
    double lowest = INFINITY;
    for (const auto& v : cut.mesh.vertices)
        lowest = std::min(lowest, (v[0] - o[0]) * n[0] + (v[1] - o[1]) * n[1] + (v[2] - o[2]) * n[2]);
    EXPECT_GT(lowest, -1e-3) << "a vertex lies on the removed side";
    for (const uint32_t f : cut.base_triangles)
        for (const uint32_t v : cut.mesh.triangles[f]) {
            const auto& p = cut.mesh.vertices[v];
            EXPECT_NEAR((p[0] - o[0]) * n[0] + (p[1] - o[1]) * n[1] + (p[2] - o[2]) * n[2], 0.0, 1e-4);
        }
}

TEST(PlaneCut, SphereCapAreaMatchesTheCircle)
{
    const double radius = 20.0;
    const fp::TriangleMesh sphere = fp::test::uvSphere(radius, {5, -3, 7}, 96, 192);
    for (const double h : {-15.3, -7.1, 0.37, 9.9, 17.2}) {
        const fp::PlaneCutResult cut = fp::cutByPlane(sphere, {{5, -3, 7 + h}, {0, 0, 1}});
        expectCleanCut(cut);
        const double circle = kPi * (radius * radius - h * h);
        EXPECT_NEAR(cut.base_area_mm2, circle, 0.01 * circle) << "h " << h;
        EXPECT_EQ(cut.base_loops, 1);
        EXPECT_EQ(cut.base_holes, 0);
        EXPECT_EQ(cut.dropped_pieces, 0);
        EXPECT_EQ(cut.attempts, 1);
        // Volume of the kept cap of a ball: pi (R - h)^2 (2R + h) / 3.
        const double kept = kPi * (radius - h) * (radius - h) * (2 * radius + h) / 3.0;
        EXPECT_NEAR(fp::checkMesh(cut.mesh).volume_mm3, kept, 0.01 * kept + 1.0);
    }
}

TEST(PlaneCut, TiltedPlaneKeepsTheSideTheNormalPointsTo)
{
    const fp::TriangleMesh sphere = fp::test::uvSphere(10.0, {0, 0, 0}, 48, 96);
    const std::array<double, 3> normal{1, 2, -0.5};
    const double length = std::sqrt(1 + 4 + 0.25);
    const double h = 4.0;  // the plane is h from the centre, towards the normal
    const fp::PlaneCutResult cut =
        fp::cutByPlane(sphere, {{h * normal[0] / length, h * normal[1] / length, h * normal[2] / length}, normal});
    expectCleanCut(cut);
    EXPECT_NEAR(cut.base_area_mm2, kPi * (100 - h * h), 0.01 * kPi * (100 - h * h));
    EXPECT_NEAR(cut.plane.normal[1], 2 / length, 1e-12);
}

TEST(PlaneCut, TorusAcrossBothRingsGivesTwoDisks)
{
    const double major = 20.0, minor = 6.0;
    const fp::TriangleMesh torus = fp::test::uvTorus(major, minor, {0, 0, 0}, 160, 64);
    const fp::PlaneCutResult cut = fp::cutByPlane(torus, {{0, 1.3, 0}, {0, 1, 0}});
    expectCleanCut(cut);
    EXPECT_EQ(cut.base_loops, 2);
    EXPECT_EQ(cut.base_holes, 0);
    EXPECT_EQ(cut.dropped_pieces, 0);
    // Two sections of the tube, each an ellipse-like disk close to pi r^2 (the plane is 1.3 off the axis).
    const double disks = 2 * kPi * minor * minor;
    EXPECT_NEAR(cut.base_area_mm2, disks, 0.02 * disks);
}

TEST(PlaneCut, TorusThroughItsOwnPlaneGivesARing)
{
    const double major = 20.0, minor = 6.0;
    const fp::TriangleMesh torus = fp::test::uvTorus(major, minor, {1, 2, 3}, 160, 64);
    // z = 3 holds two whole rings of vertices exactly: the plane is moved by a hair, never through them.
    for (const double h : {0.0, 2.5, -4.0}) {
        const fp::PlaneCutResult cut = fp::cutByPlane(torus, {{1, 2, 3 + h}, {0, 0, 1}});
        expectCleanCut(cut);
        EXPECT_EQ(cut.base_loops, 2) << h;
        EXPECT_EQ(cut.base_holes, 1) << h;
        const double ring = 4 * kPi * major * std::sqrt(minor * minor - h * h);
        EXPECT_NEAR(cut.base_area_mm2, ring, 0.01 * ring) << h;
        EXPECT_LT(cut.plane_shift_mm, 1e-3);
    }
}

TEST(PlaneCut, NestedRingsOfConcentricToriEachBecomeARing)
{
    // Two concentric tori, one inside the other's hole: the section is two rings, one inside the other's hole.
    fp::TriangleMesh tori = fp::test::uvTorus(30.0, 5.0, {0, 0, 0}, 160, 48);
    fp::test::appendMesh(tori, fp::test::uvTorus(12.0, 4.0, {0, 0, 0}, 120, 48));
    fp::test::appendMesh(tori, fp::test::uvSphere(1.0, {100, 0, 0}, 8, 16));  // a separate speck, dropped
    const fp::PlaneCutResult cut = fp::cutByPlane(tori, {{0, 0, 0.5}, {0, 0, -1}});
    const fp::MeshCheck check = fp::checkMesh(cut.mesh);
    EXPECT_TRUE(check.printable()) << check.problems();
    EXPECT_EQ(cut.dropped_pieces, 2);  // the smaller half torus and the speck
    EXPECT_EQ(cut.base_loops, 2);
    EXPECT_EQ(cut.base_holes, 1);
    const double ring = 4 * kPi * 30.0 * std::sqrt(25.0 - 0.25);
    EXPECT_NEAR(cut.base_area_mm2, ring, 0.01 * ring);
}

TEST(PlaneCut, SeveralPiecesKeepTheLargest)
{
    // A dumbbell's two balls, cut so that both stay: each has its own base; the larger is kept.
    fp::TriangleMesh two = fp::test::uvSphere(10.0, {0, 0, 0}, 32, 64);
    fp::test::appendMesh(two, fp::test::uvSphere(6.0, {30, 0, 0}, 32, 64));
    const fp::PlaneCutResult cut = fp::cutByPlane(two, {{0, 0, -2}, {0, 0, 1}});
    expectCleanCut(cut);
    EXPECT_EQ(cut.dropped_pieces, 1);
    EXPECT_GT(cut.dropped_volume_mm3, 0.0);
    EXPECT_NEAR(cut.base_area_mm2, kPi * (100 - 4), 0.02 * kPi * 96);
}

TEST(PlaneCut, PlanesThatMissTheMeshAreErrors)
{
    const fp::TriangleMesh sphere = fp::test::uvSphere(10.0, {0, 0, 0}, 16, 32);
    EXPECT_THROW(fp::cutByPlane(sphere, {{0, 0, 11}, {0, 0, 1}}), fp::Error);   // keeps nothing
    EXPECT_THROW(fp::cutByPlane(sphere, {{0, 0, -11}, {0, 0, 1}}), fp::Error);  // cuts nothing
    EXPECT_THROW(fp::cutByPlane(sphere, {{0, 0, 0}, {0, 0, 0}}), fp::Error);
    EXPECT_THROW(fp::cutByPlane(sphere, {{0, NAN, 0}, {0, 0, 1}}), fp::Error);
    try {
        fp::cutByPlane(sphere, {{0, 0, 11}, {0, 0, 1}});
    } catch (const fp::Error& error) {
        EXPECT_EQ(error.field(), "cut plane");
        EXPECT_NE(error.reason().find("keeps nothing"), std::string::npos) << error.reason();
    }
}

TEST(PlaneCut, TangentPlanes)
{
    const fp::TriangleMesh sphere = fp::test::uvSphere(10.0, {0, 0, 0}, 16, 32);
    // Touching the top pole, keeping the ball: the pole is shaved off by a hair and capped.
    const fp::PlaneCutResult shaved = fp::cutByPlane(sphere, {{0, 0, 10}, {0, 0, -1}});
    expectCleanCut(shaved);
    EXPECT_LT(shaved.base_area_mm2, 1e-3);
    // Touching the pole, keeping the outside: nothing is left, an error.
    EXPECT_THROW(fp::cutByPlane(sphere, {{0, 0, 10}, {0, 0, 1}}), fp::Error);

    // A voxel surface has flat faces: a plane lying on the top face removes a sliver and stays clean.
    fp::TriangleMesh blocky = fp::extractMarchingTetrahedra(fp::test::sphereMask(24, 9.0));
    float top = -INFINITY;
    for (const auto& v : blocky.vertices) top = std::max(top, v[2]);
    const fp::PlaneCutResult sliver = fp::cutByPlane(blocky, {{0, 0, top}, {0, 0, -1}});
    expectCleanCut(sliver);
}

TEST(PlaneCut, VoxelSurfaceCutThroughGridVertices)
{
    // Marching-tetrahedra vertices sit on a half-voxel grid: planes through whole rows of them.
    const fp::TriangleMesh blocky = fp::extractMarchingTetrahedra(fp::test::torusMask(48, 14.0, 6.0));
    const double mid = 23.5;  // the mask's centre in voxel coordinates
    for (const double z : {mid, mid + 0.5, mid + 2.0, mid - 3.5}) {
        const fp::PlaneCutResult cut = fp::cutByPlane(blocky, {{0, 0, z}, {0, 0, 1}});
        expectCleanCut(cut);
        EXPECT_EQ(cut.base_holes, 1) << z;
    }
    for (const double x : {mid, mid + 14.0, mid - 14.5}) {
        const fp::PlaneCutResult cut = fp::cutByPlane(blocky, {{x, 0, 0}, {1, 0, 0}});
        expectCleanCut(cut);
    }
}

TEST(PlaneCut, IsDeterministic)
{
    const fp::TriangleMesh torus = fp::test::uvTorus(20.0, 6.0, {0, 0, 0}, 80, 32);
    const fp::PlaneCutResult a = fp::cutByPlane(torus, {{0, 0, 1}, {0.2, 0.1, 1}});
    const fp::PlaneCutResult b = fp::cutByPlane(torus, {{0, 0, 1}, {0.2, 0.1, 1}});
    EXPECT_EQ(a.mesh.vertices, b.mesh.vertices);
    EXPECT_EQ(a.mesh.triangles, b.mesh.triangles);
}

TEST(PlaneCut, HonoursCancellation)
{
    const fp::TriangleMesh sphere = fp::test::uvSphere(10.0, {0, 0, 0}, 16, 32);
    std::atomic<bool> cancel{true};
    EXPECT_THROW(fp::cutByPlane(sphere, {{0, 0, 0}, {0, 0, 1}}, fp::Progress{nullptr, &cancel}), fp::CancelledError);
}

// The phantom's print mesh, 128³ (1.17 mm voxels), as the pipeline makes it.
const fp::PrintMesh& phantomPrint()
{
    static const fp::PrintMesh print = [] {
        const fp::Phantom phantom = fp::makeFetalPhantom({128, 1});
        fp::PipelineOptions options;
        options.threshold = phantom.suggested_threshold;
        return fp::buildPrintMesh(phantom.volume, options);
    }();
    return print;
}

// Area of the print mask's section by the plane z = z_mm (voxel centres at (k + 0.5) * spacing): the nearest slice.
double maskSectionArea(const fp::BinaryMask& mask, double spacing, double z_mm)
{
    const auto k = static_cast<int64_t>(std::floor(z_mm / spacing));
    int64_t count = 0;
    for (int64_t y = 0; y < mask.dims[1]; ++y)
        for (int64_t x = 0; x < mask.dims[0]; ++x) count += mask.at(x, y, k) ? 1 : 0;
    return static_cast<double>(count) * spacing * spacing;
}

TEST(PlaneCut, PhantomThroughTheHead)
{
    const fp::PrintMesh& print = phantomPrint();
    ASSERT_TRUE(print.check.printable()) << print.check.problems();
    const double spacing = 150.0 / 128.0;
    // Across the head above the face (keep the crown), and below it (keep the body, hand, face): several loops.
    for (const double z : {105.3, 88.0, 70.2}) {
        for (const double sign : {1.0, -1.0}) {
            const fp::PlaneCutResult cut = fp::cutByPlane(print.mesh, {{0, 0, z}, {0, 0, sign}});
            expectCleanCut(cut);
            if (cut.dropped_pieces > 0) continue;  // the base then covers only the kept piece's part of the section
            const double mask_area = maskSectionArea(print.segmentation.mask, spacing, z);
            EXPECT_NEAR(cut.base_area_mm2, mask_area, 0.08 * mask_area) << "z " << z << " sign " << sign;
        }
    }
}

TEST(PlaneCut, PhantomThroughTheFingersAndAFacePlane)
{
    const fp::PrintMesh& print = phantomPrint();
    // Through the hand beside the face, at an angle: fingers, thumb and face each leave a loop.
    // Through the fingers beside the face: keeping the body, each finger and the face leave a loop of one base;
    // keeping the crown, the severed fingertips are dropped pieces.
    for (const double z : {74.0, 80.0}) {
        const fp::PlaneCutResult body = fp::cutByPlane(print.mesh, {{105, 41, z}, {0.1, -0.3, -1}});
        expectCleanCut(body);
        EXPECT_GE(body.base_loops, 4) << z;
        EXPECT_EQ(body.dropped_pieces, 0) << z;
        const fp::PlaneCutResult crown = fp::cutByPlane(print.mesh, {{105, 41, z}, {0.1, -0.3, 1}});
        expectCleanCut(crown);
        EXPECT_GE(crown.dropped_pieces, 3) << z;
        EXPECT_EQ(crown.base_loops, 1) << z;
    }
    // A keepsake cut: a plane behind the face, keeping the face and the front of the body.
    const fp::PlaneCutResult face = fp::cutByPlane(print.mesh, {{75, 70, 75}, {0, -1, 0.15}});
    expectCleanCut(face);
    EXPECT_GT(face.base_area_mm2, 1000.0);
}

TEST(PlaneCut, PhantomUnderManyRandomPlanes)
{
    // Any plane through the model gives a clean one-piece result; the fixed seed makes the planes the same each run.
    const fp::PrintMesh& print = phantomPrint();
    std::mt19937_64 random(20261216);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    int cuts = 0, retried = 0;
    for (int i = 0; i < 30; ++i) {
        std::array<double, 3> point{}, normal{};
        for (int k = 0; k < 3; ++k) {
            const double lo = print.check.min[k], hi = print.check.max[k];
            point[k] = 0.5 * (lo + hi) + 0.4 * (hi - lo) * unit(random);
            normal[k] = unit(random);
        }
        if (i % 5 == 0) normal = {0, 0, i % 2 ? 1.0 : -1.0};  // grid-aligned planes too
        const fp::PlaneCutResult cut = fp::cutByPlane(print.mesh, {point, normal});
        SCOPED_TRACE("plane " + std::to_string(i));
        expectCleanCut(cut);
        ++cuts;
        retried += cut.attempts > 1;
    }
    EXPECT_EQ(cuts, 30);
    EXPECT_LE(retried, 3);  // the fallback is for rare degenerate sections, not the rule
}

}  // namespace
