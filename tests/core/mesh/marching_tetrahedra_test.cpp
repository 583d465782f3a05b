#include "core/mesh/marching_tetrahedra.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/mesh/mesh_check.h"
#include "support/mask_shapes.h"

namespace {

void expectClosedManifold(const fp::MeshCheck& check)
{
    EXPECT_EQ(check.boundary_edges, 0);
    EXPECT_EQ(check.nonmanifold_edges, 0);
    EXPECT_EQ(check.nonmanifold_vertices, 0);
    EXPECT_EQ(check.misoriented_edges, 0);
    EXPECT_EQ(check.degenerate_triangles, 0);
    EXPECT_GT(check.volume_mm3, 0.0);
}

TEST(MarchingTetrahedra, SingleVoxelIsAClosedOctahedronLikeShell)
{
    fp::BinaryMask mask({1, 1, 1});
    mask.data[0] = 1;
    const fp::TriangleMesh mesh = fp::extractMarchingTetrahedra(mask);
    const fp::MeshCheck check = fp::checkMesh(mesh);
    expectClosedManifold(check);
    EXPECT_EQ(mesh.vertices.size(), 14u);  // the 14 edges of the cube split at the voxel
    EXPECT_EQ(mesh.triangles.size(), 24u); // one per incident tetrahedron
    EXPECT_EQ(check.euler_characteristic, 2);
    EXPECT_DOUBLE_EQ(check.volume_mm3, 0.5);  // 24 corner tetrahedra of 1/48 voxel each
}

TEST(MarchingTetrahedra, EmptyMaskGivesEmptyMesh)
{
    const fp::BinaryMask mask({4, 3, 2});
    EXPECT_TRUE(fp::extractMarchingTetrahedra(mask).empty());
}

TEST(MarchingTetrahedra, SphereVolumeIsCloseToAnalytic)
{
    const double radius = 12.0;
    const fp::TriangleMesh mesh = fp::extractMarchingTetrahedra(fp::test::sphereMask(32, radius));
    const fp::MeshCheck check = fp::checkMesh(mesh);
    expectClosedManifold(check);
    EXPECT_EQ(check.shell_count, 1);
    EXPECT_EQ(check.euler_characteristic, 2);
    const double analytic = 4.0 / 3.0 * std::numbers::pi * radius * radius * radius;
    EXPECT_NEAR(check.volume_mm3, analytic, 0.05 * analytic);
}

TEST(MarchingTetrahedra, TorusHasEulerCharacteristicZero)
{
    const fp::MeshCheck check = fp::checkMesh(fp::extractMarchingTetrahedra(fp::test::torusMask(40, 11.0, 5.0)));
    expectClosedManifold(check);
    EXPECT_EQ(check.shell_count, 1);
    EXPECT_EQ(check.euler_characteristic, 0);
}

TEST(MarchingTetrahedra, MaskTouchingAllBordersIsClosed)
{
    fp::BinaryMask mask({5, 6, 7});
    std::fill(mask.data.begin(), mask.data.end(), 1);
    const fp::MeshCheck check = fp::checkMesh(fp::extractMarchingTetrahedra(mask));
    expectClosedManifold(check);
    EXPECT_EQ(check.euler_characteristic, 2);
    EXPECT_FLOAT_EQ(check.min[0], -0.5f);
    EXPECT_FLOAT_EQ(check.max[2], 6.5f);
}

TEST(MarchingTetrahedra, RandomMasksAreAlwaysClosedManifoldAndOutward)
{
    for (uint64_t seed = 0; seed < 300; ++seed) {
        const std::array<int64_t, 3> dims{1 + int64_t(seed % 7), 1 + int64_t(seed / 7 % 5), 1 + int64_t(seed % 4) * 2};
        const fp::BinaryMask mask = fp::test::randomMask(dims, 0.2 + 0.6 * double(seed % 5) / 4.0, seed);
        const fp::TriangleMesh mesh = fp::extractMarchingTetrahedra(mask);
        if (mask.countSet() == 0) {
            EXPECT_TRUE(mesh.empty());
            continue;
        }
        SCOPED_TRACE("seed " + std::to_string(seed));
        const fp::MeshCheck check = fp::checkMesh(mesh);
        expectClosedManifold(check);
        EXPECT_EQ(check.vertex_count, static_cast<int64_t>(mesh.vertices.size()));  // welded: no unused vertex
    }
}

TEST(MarchingTetrahedra, VerticesComeInCellOrder)
{
    const fp::TriangleMesh mesh = fp::extractMarchingTetrahedra(fp::test::randomMask({6, 5, 4}, 0.5, 11));
    // Owner cell of a vertex = floor of its padded coordinates; its linear index must never decrease.
    int64_t previous = -1;
    for (const auto& v : mesh.vertices) {
        const int64_t x = static_cast<int64_t>(std::floor(v[0] + 1));
        const int64_t y = static_cast<int64_t>(std::floor(v[1] + 1));
        const int64_t z = static_cast<int64_t>(std::floor(v[2] + 1));
        const int64_t cell = (z * 6 + y) * 7 + x;
        EXPECT_GE(cell, previous);
        previous = cell;
    }
}

TEST(MarchingTetrahedra, PhysicalTransformKeepsNormalsOutwardWhenMirrored)
{
    fp::Volume geometry;
    geometry.dims = {16, 16, 16};
    geometry.spacing = {0.5, 0.5, 2.0};
    geometry.origin = {10, -4, 3};
    geometry.direction = {-1, 0, 0, 0, 1, 0, 0, 0, 1};  // x mirrored
    fp::TriangleMesh mesh = fp::extractMarchingTetrahedra(fp::test::sphereMask(16, 6.0));
    const double index_volume = fp::checkMesh(mesh).volume_mm3;
    fp::transformToPhysical(mesh, geometry);
    const fp::MeshCheck check = fp::checkMesh(mesh);
    expectClosedManifold(check);
    EXPECT_NEAR(check.volume_mm3, index_volume * 0.5 * 0.5 * 2.0, 1e-6 * index_volume);
    EXPECT_LT(check.max[0], 10.5f);  // x runs toward negative from the origin
}

}  // namespace
