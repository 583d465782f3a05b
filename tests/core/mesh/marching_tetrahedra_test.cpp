#include "core/mesh/marching_tetrahedra.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <numbers>

#include "core/mesh/mesh_check.h"
#include "core/mesh/tetrahedra_table.h"
#include "core/segmentation/connected_components.h"
#include "phantom/fetal_phantom.h"
#include "support/mask_shapes.h"

namespace {

// The former single-threaded extractor over the whole padded grid, kept as the reference whose output the
// bounding-box, two-pass, multi-threaded one must reproduce exactly (the GPU and the STL bytes depend on it).
fp::TriangleMesh referenceExtract(const fp::BinaryMask& mask)
{
    const std::array<int64_t, 3> pd{mask.dims[0] + 2, mask.dims[1] + 2, mask.dims[2] + 2};
    std::vector<uint8_t> padded(static_cast<size_t>(pd[0] * pd[1] * pd[2]), 0);
    for (int64_t z = 0; z < mask.dims[2]; ++z)
        for (int64_t y = 0; y < mask.dims[1]; ++y)
            for (int64_t x = 0; x < mask.dims[0]; ++x)
                padded[static_cast<size_t>(((z + 1) * pd[1] + y + 1) * pd[0] + x + 1)] = mask.at(x, y, z);
    auto point = [&](int64_t x, int64_t y, int64_t z) { return padded[static_cast<size_t>((z * pd[1] + y) * pd[0] + x)]; };
    const int64_t cx = pd[0] - 1;
    const int64_t cy = pd[1] - 1;
    const int64_t cz = pd[2] - 1;
    auto code = [&](int64_t x, int64_t y, int64_t z) {
        int c = 0;
        for (int corner = 0; corner < 8; ++corner)
            c |= point(x + (corner & 1), y + ((corner >> 1) & 1), z + ((corner >> 2) & 1)) << corner;
        return c;
    };
    std::vector<uint32_t> ids(static_cast<size_t>(cx * cy * cz * 8), 0);
    fp::TriangleMesh mesh;
    for (int64_t z = 0; z < cz; ++z)
        for (int64_t y = 0; y < cy; ++y)
            for (int64_t x = 0; x < cx; ++x) {
                const int c = code(x, y, z);
                for (int t = 1; t <= fp::tet::kEdgeTypeCount; ++t) {
                    if (((c >> t) & 1) == (c & 1)) continue;
                    ids[static_cast<size_t>(((z * cy + y) * cx + x) * 8 + t)] = static_cast<uint32_t>(mesh.vertices.size());
                    mesh.vertices.push_back({static_cast<float>(x - 1) + 0.5f * static_cast<float>(t & 1),
                                             static_cast<float>(y - 1) + 0.5f * static_cast<float>((t >> 1) & 1),
                                             static_cast<float>(z - 1) + 0.5f * static_cast<float>((t >> 2) & 1)});
                }
            }
    for (int64_t z = 0; z < cz; ++z)
        for (int64_t y = 0; y < cy; ++y)
            for (int64_t x = 0; x < cx; ++x) {
                const int c = code(x, y, z);
                for (int t = 0; t < fp::tet::kTetrahedronCount; ++t) {
                    int m = 0;
                    for (int i = 0; i < 4; ++i) m |= ((c >> fp::tet::kTetCorners[t][i]) & 1) << i;
                    const fp::tet::TetCase& tet_case = fp::tet::kCases[t][m];
                    for (int k = 0; k < tet_case.triangle_count; ++k) {
                        std::array<uint32_t, 3> triangle{};
                        for (int v = 0; v < 3; ++v) {
                            const uint8_t edge = tet_case.triangles[k][v];
                            const int p = fp::tet::edgeCorner(edge);
                            const int64_t owner = ((z + ((p >> 2) & 1)) * cy + y + ((p >> 1) & 1)) * cx + x + (p & 1);
                            triangle[v] = ids[static_cast<size_t>(owner * 8 + fp::tet::edgeType(edge))];
                        }
                        mesh.triangles.push_back(triangle);
                    }
                }
            }
    return mesh;
}

void expectSameBytes(const fp::TriangleMesh& a, const fp::TriangleMesh& b)
{
    ASSERT_EQ(a.vertices.size(), b.vertices.size());
    ASSERT_EQ(a.triangles.size(), b.triangles.size());
    if (a.vertices.empty()) return;  // memcmp must not see the null data() of an empty vector
    EXPECT_EQ(std::memcmp(a.vertices.data(), b.vertices.data(), a.vertices.size() * sizeof(a.vertices[0])), 0);
    EXPECT_TRUE(a.triangles == b.triangles);
}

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

TEST(MarchingTetrahedra, OutputEqualsTheFullGridReferenceByteForByte)
{
    // Random masks (touching every border; depths that split over cores), an off-centre blob, a sphere.
    uint64_t seed = 0;
    for (const auto& dims : std::vector<std::array<int64_t, 3>>{{1, 1, 1}, {2, 3, 1}, {7, 5, 9}, {33, 17, 40}, {5, 40, 3}})
        for (const double fill : {0.05, 0.5, 0.9}) {
            SCOPED_TRACE(std::to_string(dims[0]) + "x" + std::to_string(dims[1]) + "x" + std::to_string(dims[2]));
            const fp::BinaryMask mask = fp::test::randomMask(dims, fill, ++seed);
            expectSameBytes(fp::extractMarchingTetrahedra(mask), referenceExtract(mask));
        }
    fp::BinaryMask blob({30, 24, 36});
    for (int64_t z = 20; z < 31; ++z)
        for (int64_t y = 3; y < 9; ++y)
            for (int64_t x = 11; x < 17; ++x) blob.set(x, y, z, (x * y + z) % 5 != 0);
    expectSameBytes(fp::extractMarchingTetrahedra(blob), referenceExtract(blob));
    const fp::BinaryMask sphere = fp::test::sphereMask(40, 15.5);
    expectSameBytes(fp::extractMarchingTetrahedra(sphere), referenceExtract(sphere));
    const fp::Phantom phantom = fp::makeFetalPhantom({64, 2});
    const fp::BinaryMask print_mask =
        fp::segmentLargestComponent(phantom.volume, phantom.suggested_threshold, fp::Connectivity::Six, true).mask;
    expectSameBytes(fp::extractMarchingTetrahedra(print_mask), referenceExtract(print_mask));
}

TEST(MarchingTetrahedra, CancellationStopsExtraction)
{
    std::atomic<bool> cancel{true};
    EXPECT_THROW(fp::extractMarchingTetrahedra(fp::test::sphereMask(24, 9.0), fp::Progress{{}, &cancel}),
                 fp::CancelledError);
}

}  // namespace
