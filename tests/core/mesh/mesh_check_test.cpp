#include "core/mesh/mesh_check.h"

#include <gtest/gtest.h>

namespace {

fp::TriangleMesh tetrahedron(float offset = 0.0f)
{
    fp::TriangleMesh mesh;
    mesh.vertices = {{offset, 0, 0}, {offset + 1, 0, 0}, {offset, 1, 0}, {offset, 0, 1}};
    mesh.triangles = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
    return mesh;
}

TEST(MeshCheck, ClosedTetrahedronIsPrintable)
{
    const fp::MeshCheck check = fp::checkMesh(tetrahedron());
    EXPECT_TRUE(check.printable()) << check.problems();
    EXPECT_EQ(check.euler_characteristic, 2);
    EXPECT_EQ(check.shell_count, 1);
    EXPECT_NEAR(check.volume_mm3, 1.0 / 6.0, 1e-12);
    EXPECT_EQ(check.edge_count, 6);
}

TEST(MeshCheck, MissingTriangleIsAHole)
{
    auto mesh = tetrahedron();
    mesh.triangles.pop_back();
    const fp::MeshCheck check = fp::checkMesh(mesh);
    EXPECT_EQ(check.boundary_edges, 3);
    EXPECT_FALSE(check.watertight());
    EXPECT_NE(check.problems().find("boundary"), std::string::npos);
}

TEST(MeshCheck, FlippedTriangleIsMisoriented)
{
    auto mesh = tetrahedron();
    std::swap(mesh.triangles[0][1], mesh.triangles[0][2]);
    EXPECT_EQ(fp::checkMesh(mesh).misoriented_edges, 3);
}

TEST(MeshCheck, InsideOutMeshHasNegativeVolume)
{
    auto mesh = tetrahedron();
    for (auto& t : mesh.triangles) std::swap(t[1], t[2]);
    const fp::MeshCheck check = fp::checkMesh(mesh);
    EXPECT_EQ(check.misoriented_edges, 0);
    EXPECT_LT(check.volume_mm3, 0.0);
    EXPECT_FALSE(check.oriented());
    EXPECT_FALSE(check.printable());
}

TEST(MeshCheck, TwoTetrahedraSharingAVertexAreNonManifold)
{
    auto mesh = tetrahedron();
    const auto other = tetrahedron(-1.0f);  // its vertex 1 sits at the origin, on our vertex 0
    const auto base = static_cast<uint32_t>(mesh.vertices.size());
    mesh.vertices.insert(mesh.vertices.end(), other.vertices.begin(), other.vertices.end());
    for (auto t : other.triangles) {
        for (auto& v : t) v = v == 1 ? 0 : v + base;
        mesh.triangles.push_back(t);
    }
    const fp::MeshCheck check = fp::checkMesh(mesh);
    EXPECT_EQ(check.nonmanifold_vertices, 1);
    EXPECT_EQ(check.boundary_edges, 0);
    EXPECT_FALSE(check.printable());
}

TEST(MeshCheck, DuplicatedTriangleMakesNonManifoldEdges)
{
    auto mesh = tetrahedron();
    mesh.triangles.push_back(mesh.triangles[0]);
    EXPECT_EQ(fp::checkMesh(mesh).nonmanifold_edges, 3);
}

TEST(MeshCheck, SeparateShellsAreCounted)
{
    auto mesh = tetrahedron();
    const auto other = tetrahedron(5.0f);
    const auto base = static_cast<uint32_t>(mesh.vertices.size());
    mesh.vertices.insert(mesh.vertices.end(), other.vertices.begin(), other.vertices.end());
    for (auto t : other.triangles) mesh.triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
    const fp::MeshCheck check = fp::checkMesh(mesh);
    EXPECT_EQ(check.shell_count, 2);
    EXPECT_EQ(check.euler_characteristic, 4);
    EXPECT_FALSE(check.printable());
    EXPECT_NE(check.problems().find("shells"), std::string::npos);
}

TEST(MeshCheck, ZeroAreaTriangleIsDegenerate)
{
    auto mesh = tetrahedron();
    mesh.vertices[3] = {0.5f, 0.5f, 0.0f};  // apex pushed onto the base's hypotenuse
    EXPECT_GE(fp::checkMesh(mesh).degenerate_triangles, 1);
}

TEST(MeshCheck, EmptyMeshIsNotPrintable)
{
    EXPECT_EQ(fp::checkMesh({}).problems(), "the mesh is empty");
}

TEST(MeshCheck, WeldingMergesBitIdenticalPositionsOnly)
{
    fp::TriangleMesh soup;
    soup.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0.0000001f}};
    soup.triangles = {{0, 1, 2}, {3, 5, 4}};
    const fp::TriangleMesh welded = fp::weldByPosition(soup);
    EXPECT_EQ(welded.vertices.size(), 4u);
    EXPECT_EQ(welded.triangles[0][1], welded.triangles[1][0]);
}

}  // namespace
