#include "core/mesh/smoothing.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/mesh/marching_tetrahedra.h"
#include "core/mesh/mesh_check.h"
#include "support/mask_shapes.h"

namespace {

double meanRadius(const fp::TriangleMesh& mesh, double centre)
{
    double sum = 0.0;
    for (const auto& v : mesh.vertices)
        sum += std::sqrt((v[0] - centre) * (v[0] - centre) + (v[1] - centre) * (v[1] - centre) +
                         (v[2] - centre) * (v[2] - centre));
    return sum / static_cast<double>(mesh.vertices.size());
}

const fp::TriangleMesh& sphereMesh()
{
    static const fp::TriangleMesh mesh = fp::extractMarchingTetrahedra(fp::test::sphereMask(24, 9.0));
    return mesh;
}

TEST(Smoothing, LaplacianShrinksASphereMonotonically)
{
    const double centre = 11.5;
    double previous = meanRadius(sphereMesh(), centre);
    for (int iterations : {5, 10, 20, 40, 80}) {
        fp::TriangleMesh mesh = sphereMesh();
        fp::smoothMesh(mesh, {fp::SmoothingMethod::Laplacian, iterations, 0.5, -0.53});
        const double radius = meanRadius(mesh, centre);
        EXPECT_LT(radius, previous) << iterations << " iterations";
        previous = radius;
    }
}

TEST(Smoothing, TaubinShrinksMuchLessThanLaplacian)
{
    const double centre = 11.5;
    const double before = meanRadius(sphereMesh(), centre);
    fp::TriangleMesh laplacian = sphereMesh();
    fp::smoothMesh(laplacian, fp::defaultSmoothing(fp::SmoothingMethod::Laplacian));
    fp::TriangleMesh taubin = sphereMesh();
    fp::smoothMesh(taubin, fp::defaultSmoothing(fp::SmoothingMethod::Taubin));
    const double laplacian_loss = before - meanRadius(laplacian, centre);
    const double taubin_loss = std::abs(before - meanRadius(taubin, centre));
    EXPECT_GT(laplacian_loss, 0.0);
    EXPECT_LT(taubin_loss, 0.25 * laplacian_loss);
}

TEST(Smoothing, SmoothingReducesTheStaircase)
{
    // Radius spread around the mean measures the voxel staircase; smoothing must reduce it.
    auto spread = [](const fp::TriangleMesh& mesh) {
        const double centre = 11.5;
        const double mean = meanRadius(mesh, centre);
        double sum = 0.0;
        for (const auto& v : mesh.vertices) {
            const double r = std::sqrt((v[0] - centre) * (v[0] - centre) + (v[1] - centre) * (v[1] - centre) +
                                       (v[2] - centre) * (v[2] - centre));
            sum += (r - mean) * (r - mean);
        }
        return std::sqrt(sum / static_cast<double>(mesh.vertices.size()));
    };
    fp::TriangleMesh mesh = sphereMesh();
    fp::smoothMesh(mesh, fp::defaultSmoothing(fp::SmoothingMethod::Taubin));
    EXPECT_LT(spread(mesh), 0.5 * spread(sphereMesh()));
}

TEST(Smoothing, NoneLeavesTheMeshUntouched)
{
    fp::TriangleMesh mesh = sphereMesh();
    fp::smoothMesh(mesh, fp::defaultSmoothing(fp::SmoothingMethod::None));
    EXPECT_EQ(mesh.vertices, sphereMesh().vertices);
}

TEST(Smoothing, ThinPartsStayPrintableAfterHeavySmoothing)
{
    // A one-voxel rod and a one-voxel plate collapse under long Laplacian smoothing; the safety pass must
    // keep the float32 mesh free of degenerate triangles and coincident vertices.
    fp::BinaryMask mask({24, 12, 12});
    for (int64_t x = 2; x < 22; ++x) mask.set(x, 6, 6, 1);
    for (int64_t y = 2; y < 10; ++y)
        for (int64_t z = 2; z < 10; ++z) mask.set(3, y, z, 1);
    fp::TriangleMesh mesh = fp::extractMarchingTetrahedra(mask);
    const fp::SmoothingReport report = fp::smoothMesh(mesh, {fp::SmoothingMethod::Laplacian, 200, 1.0, -0.53});
    const fp::MeshCheck check = fp::checkMesh(fp::weldByPosition(mesh));
    EXPECT_TRUE(check.printable()) << check.problems();
    EXPECT_EQ(check.vertex_count, static_cast<int64_t>(mesh.vertices.size()));
    EXPECT_GT(report.vertices_restored, 0);
}

TEST(Smoothing, SafetyPassEndsWhenTheInputItselfIsDegenerate)
{
    // Found by fuzz_nifti: with a spacing too fine for float32 every x coordinate is the same, so zero-area
    // triangles and coincident vertices stay marked however far smoothing is pulled back. The pass must give
    // up with the unsmoothed positions (for the mesh check to refuse), not loop forever.
    fp::BinaryMask voxel({1, 1, 1});
    voxel.data[0] = 1;
    fp::TriangleMesh mesh = fp::extractMarchingTetrahedra(voxel);
    for (auto& v : mesh.vertices) v[0] = 10.0f;
    const fp::TriangleMesh input = mesh;
    const fp::SmoothingReport report = fp::smoothMesh(mesh, fp::defaultSmoothing(fp::SmoothingMethod::Laplacian));
    EXPECT_GT(report.safety_rounds, 64);
    EXPECT_EQ(mesh.vertices, input.vertices);
}

TEST(Smoothing, ParsesMethodNames)
{
    fp::SmoothingMethod method{};
    EXPECT_TRUE(fp::parseSmoothingMethod("taubin", method));
    EXPECT_EQ(method, fp::SmoothingMethod::Taubin);
    EXPECT_FALSE(fp::parseSmoothingMethod("gaussian", method));
    EXPECT_STREQ(fp::smoothingMethodName(fp::SmoothingMethod::Laplacian), "laplacian");
    EXPECT_EQ(fp::defaultSmoothing(fp::SmoothingMethod::Taubin).iterations, 50);
    EXPECT_EQ(fp::defaultSmoothing(fp::SmoothingMethod::Laplacian).iterations, 40);
}

}  // namespace
