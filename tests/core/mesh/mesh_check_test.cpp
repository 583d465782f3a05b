#include "core/mesh/mesh_check.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstring>
#include <map>
#include <numeric>
#include <random>
#include <set>

#include "core/mesh/marching_tetrahedra.h"
#include "core/parallel_for.h"
#include "support/mask_shapes.h"
#include "support/mesh_shapes.h"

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

// Two poles in 200,000 triangles each (a file can hold a cone's apex like this): each is checked as one fan, in
// O(d log d) steps. A search through all of a vertex's corners at each step of its fan walk was O(d²): ~2·10¹⁰
// comparisons here, which never finished within the test's time limit.
TEST(MeshCheck, AVertexInHundredsOfThousandsOfTrianglesIsCheckedAsOneFan)
{
    const fp::TriangleMesh mesh = fp::test::uvSphere(10.0, {0, 0, 0}, 2, 200000);  // a bipyramid
    const fp::MeshCheck check = fp::checkMesh(mesh);
    EXPECT_TRUE(check.printable()) << check.problems();
    EXPECT_EQ(check.nonmanifold_vertices, 0);
    EXPECT_EQ(check.vertex_count, 200002);
    // The same poles with one triangle turned: the fan at each of its three vertices breaks, and so do the edges.
    fp::TriangleMesh broken = mesh;
    std::swap(broken.triangles[1000][1], broken.triangles[1000][2]);
    const fp::MeshCheck broken_check = fp::checkMesh(broken);
    EXPECT_FALSE(broken_check.printable());
    EXPECT_EQ(broken_check.misoriented_edges, 3);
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

// The check's definitions, computed the plain serial way: a map of undirected edges, a fan walk per vertex,
// a union-find of shells.
fp::MeshCheck referenceCheck(const fp::TriangleMesh& mesh)
{
    fp::MeshCheck check;
    check.triangle_count = static_cast<int64_t>(mesh.triangles.size());
    std::map<std::pair<uint32_t, uint32_t>, std::pair<int, int>> edges;  // → (uses, traversed low → high)
    std::vector<std::vector<uint32_t>> incident(mesh.vertices.size());
    std::vector<uint32_t> parent(mesh.vertices.size());
    std::iota(parent.begin(), parent.end(), 0u);
    auto root = [&](uint32_t v) {
        while (parent[v] != v) v = parent[v] = parent[parent[v]];
        return v;
    };
    double volume6 = 0.0;
    for (uint32_t f = 0; f < mesh.triangles.size(); ++f) {
        const auto& t = mesh.triangles[f];
        for (int i = 0; i < 3; ++i) {
            const uint32_t a = t[i];
            const uint32_t b = t[(i + 1) % 3];
            auto& edge = edges[{std::min(a, b), std::max(a, b)}];
            ++edge.first;
            edge.second += a < b;
            incident[a].push_back(f);
            const uint32_t ra = root(t[0]);
            const uint32_t rb = root(t[i]);
            parent[std::max(ra, rb)] = std::min(ra, rb);
        }
        const auto& p = mesh.vertices[t[0]];
        const auto& q = mesh.vertices[t[1]];
        const auto& r = mesh.vertices[t[2]];
        const double u[3] = {double(q[0]) - p[0], double(q[1]) - p[1], double(q[2]) - p[2]};
        const double w[3] = {double(r[0]) - p[0], double(r[1]) - p[1], double(r[2]) - p[2]};
        const double n[3] = {u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]};
        const double twice_area = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
        check.area_mm2 += 0.5 * twice_area;
        if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2] || twice_area == 0.0) ++check.degenerate_triangles;
        volume6 += double(p[0]) * (double(q[1]) * r[2] - double(q[2]) * r[1]) -
                   double(p[1]) * (double(q[0]) * r[2] - double(q[2]) * r[0]) +
                   double(p[2]) * (double(q[0]) * r[1] - double(q[1]) * r[0]);
    }
    check.volume_mm3 = volume6 / 6.0;
    for (const auto& [key, edge] : edges) {
        ++check.edge_count;
        if (edge.first == 1) ++check.boundary_edges;
        else if (edge.first > 2) ++check.nonmanifold_edges;
        else if (edge.second != 1) ++check.misoriented_edges;
    }
    bool first = true;
    for (uint32_t v = 0; v < mesh.vertices.size(); ++v) {
        if (incident[v].empty()) continue;
        ++check.vertex_count;
        if (root(v) == v) ++check.shell_count;
        for (int a = 0; a < 3; ++a) {
            const float c = mesh.vertices[v][a] == 0.0f ? 0.0f : mesh.vertices[v][a];
            check.min[a] = first ? c : std::min(check.min[a], c);
            check.max[a] = first ? c : std::max(check.max[a], c);
        }
        first = false;
        // Fan walk: from the first triangle, repeatedly step to an unvisited triangle whose prev is the current next.
        std::vector<std::pair<uint32_t, uint32_t>> link;
        for (uint32_t f : incident[v]) {
            const auto& t = mesh.triangles[f];
            const int i = t[0] == v ? 0 : t[1] == v ? 1 : 2;
            link.emplace_back(t[(i + 1) % 3], t[(i + 2) % 3]);
        }
        std::vector<bool> used(link.size());
        used[0] = true;
        size_t visited = 1;
        uint32_t current = link[0].first;
        for (bool stepped = true; stepped;) {
            stepped = false;
            for (size_t j = 0; j < link.size() && !stepped; ++j)
                if (!used[j] && link[j].second == current) {
                    used[j] = stepped = true;
                    ++visited;
                    current = link[j].first;
                }
        }
        if (visited != link.size()) ++check.nonmanifold_vertices;
    }
    check.euler_characteristic = check.vertex_count - check.edge_count + check.triangle_count;
    return check;
}

void expectSameCheck(const fp::MeshCheck& check, const fp::MeshCheck& reference)
{
    EXPECT_EQ(check.vertex_count, reference.vertex_count);
    EXPECT_EQ(check.triangle_count, reference.triangle_count);
    EXPECT_EQ(check.edge_count, reference.edge_count);
    EXPECT_EQ(check.boundary_edges, reference.boundary_edges);
    EXPECT_EQ(check.nonmanifold_edges, reference.nonmanifold_edges);
    EXPECT_EQ(check.misoriented_edges, reference.misoriented_edges);
    EXPECT_EQ(check.nonmanifold_vertices, reference.nonmanifold_vertices);
    EXPECT_EQ(check.degenerate_triangles, reference.degenerate_triangles);
    EXPECT_EQ(check.shell_count, reference.shell_count);
    EXPECT_EQ(check.euler_characteristic, reference.euler_characteristic);
    EXPECT_NEAR(check.volume_mm3, reference.volume_mm3, 1e-9 * (1.0 + std::abs(reference.volume_mm3)));
    EXPECT_NEAR(check.area_mm2, reference.area_mm2, 1e-9 * (1.0 + reference.area_mm2));
    EXPECT_EQ(check.min, reference.min);
    EXPECT_EQ(check.max, reference.max);
}

TEST(MeshCheck, MatchesTheReferenceOnRandomBrokenMeshes)
{
    // Random index triples over few vertices: repeated indices, non-manifold edges and fans, unreferenced
    // vertices, misoriented pairs, several shells.
    std::mt19937 random(11);
    for (int trial = 0; trial < 200; ++trial) {
        fp::TriangleMesh mesh;
        const uint32_t vertex_count = 3 + random() % 30;
        std::uniform_real_distribution<float> coordinate(-2.0f, 2.0f);
        for (uint32_t v = 0; v < vertex_count; ++v)
            mesh.vertices.push_back({coordinate(random), random() % 4 == 0 ? -0.0f : coordinate(random), 0.5f});
        std::uniform_int_distribution<uint32_t> index(0, vertex_count - 1);
        const int triangle_count = 1 + static_cast<int>(random() % 60);
        for (int f = 0; f < triangle_count; ++f) mesh.triangles.push_back({index(random), index(random), index(random)});
        SCOPED_TRACE(trial);
        expectSameCheck(fp::checkMesh(mesh), referenceCheck(mesh));
    }
}

TEST(MeshCheck, MatchesTheReferenceOnALargeDamagedSurface)
{
    // Large enough that every pass runs split over threads: two spheres, with holes, flips and a pinch.
    fp::TriangleMesh mesh = fp::extractMarchingTetrahedra(fp::test::sphereMask(90, 40.0));
    const auto first = static_cast<uint32_t>(mesh.vertices.size());
    const fp::TriangleMesh second = fp::extractMarchingTetrahedra(fp::test::sphereMask(20, 6.0));
    for (const auto& v : second.vertices) mesh.vertices.push_back({v[0] + 100.0f, v[1], v[2]});
    for (const auto& t : second.triangles) mesh.triangles.push_back({t[0] + first, t[1] + first, t[2] + first});
    ASSERT_GT(mesh.triangles.size(), 100000u);
    for (size_t f = 0; f < mesh.triangles.size(); f += 9973) std::swap(mesh.triangles[f][0], mesh.triangles[f][1]);
    for (size_t f = 5; f < mesh.triangles.size(); f += 15013) mesh.triangles.erase(mesh.triangles.begin() + static_cast<long>(f));
    mesh.triangles[1234][2] = mesh.triangles[70000][0];
    expectSameCheck(fp::checkMesh(mesh), referenceCheck(mesh));
    // And the same bits for any thread count (area and volume are summed in fixed blocks, in order).
    fp::setThreadLimit(1);
    const fp::MeshCheck one = fp::checkMesh(mesh);
    fp::setThreadLimit(3);
    const fp::MeshCheck three = fp::checkMesh(mesh);
    fp::setThreadLimit(0);
    expectSameCheck(one, three);
    EXPECT_EQ(one.area_mm2, three.area_mm2);
    EXPECT_EQ(one.volume_mm3, three.volume_mm3);
}

TEST(MeshCheck, MarksCoincidentVerticesAndCountsSignedZeroAsZero)
{
    const std::vector<std::array<float, 3>> positions = {{0, 1, 2}, {0, 1, 2.0000002f}, {-0.0f, 1, 2}, {3, 3, 3},
                                                         {0, 1, 2}, {3, 3, -3}};
    std::vector<char> marked;
    EXPECT_EQ(fp::markCoincidentVertices(positions, marked), 3);
    EXPECT_EQ(marked, (std::vector<char>{1, 0, 1, 0, 1, 0}));
}

TEST(MeshCheck, MarksCoincidentVerticesInALargeSet)
{
    std::vector<std::array<float, 3>> positions;
    for (int i = 0; i < 200000; ++i) positions.push_back({float(i % 400), float(i / 400), 0.25f});
    positions.push_back(positions[123456]);
    positions.push_back(positions[7]);
    std::vector<char> marked;
    EXPECT_EQ(fp::markCoincidentVertices(positions, marked), 4);
    EXPECT_TRUE(marked[123456] && marked[7] && marked[200000] && marked[200001]);
}

// The fingerprint that lets the export reuse a check: equal meshes agree for any thread count, and a change
// of one coordinate bit or one index changes it.
TEST(MeshCheck, FingerprintFollowsEveryBitOfTheMesh)
{
    const fp::TriangleMesh mesh = fp::extractMarchingTetrahedra(fp::test::sphereMask(90, 40.0));
    const uint64_t all = fp::meshFingerprint(mesh);
    fp::setThreadLimit(1);
    const uint64_t one = fp::meshFingerprint(mesh);
    fp::setThreadLimit(0);
    EXPECT_EQ(one, all);
    EXPECT_EQ(fp::checkMesh(mesh).mesh_fingerprint, all);
    fp::TriangleMesh changed = mesh;
    uint32_t bits = 0;
    std::memcpy(&bits, &changed.vertices[mesh.vertices.size() / 2][1], 4);
    bits ^= 1;
    std::memcpy(&changed.vertices[mesh.vertices.size() / 2][1], &bits, 4);
    EXPECT_NE(fp::meshFingerprint(changed), all);
    changed = mesh;
    std::swap(changed.triangles.back()[0], changed.triangles.back()[1]);
    EXPECT_NE(fp::meshFingerprint(changed), all);
    changed = mesh;
    changed.vertices.pop_back();
    EXPECT_NE(fp::meshFingerprint(changed), all);
    changed = mesh;  // two 12-byte records swapped: words move between the hash's lanes
    std::swap(changed.vertices[1000], changed.vertices[1001]);
    ASSERT_NE(changed.vertices[1000], mesh.vertices[1000]);
    EXPECT_NE(fp::meshFingerprint(changed), all);
    changed = mesh;  // the same 32 bytes further on: the same lane, another place in its chain
    std::swap(changed.triangles[800], changed.triangles[808]);
    ASSERT_NE(changed.triangles[800], mesh.triangles[800]);
    EXPECT_NE(fp::meshFingerprint(changed), all);
}

// The check honours cancellation (the 100 ms rule at every stage): a cancelled run stops with CancelledError.
TEST(MeshCheck, StopsWhenCancelled)
{
    const fp::TriangleMesh mesh = fp::extractMarchingTetrahedra(fp::test::sphereMask(40, 15.0));
    std::atomic<bool> cancel{true};
    const fp::Progress progress{{}, &cancel};
    EXPECT_THROW(fp::checkMesh(mesh, progress), fp::CancelledError);
    cancel = false;
    EXPECT_TRUE(fp::checkMesh(mesh, progress).printable());
}

// The check with the rings smoothing kept gives the same result as with its own.
TEST(MeshCheck, GivenRingsGiveTheSameCheck)
{
    const fp::TriangleMesh mesh = fp::extractMarchingTetrahedra(fp::test::sphereMask(40, 15.0));
    const fp::VertexRings rings = fp::buildVertexRings(mesh);
    const fp::MeshCheck own = fp::checkMesh(mesh);
    const fp::MeshCheck given = fp::checkMesh(mesh, {}, &rings);
    EXPECT_EQ(given.summary(), own.summary());
    EXPECT_EQ(given.edge_count, own.edge_count);
    EXPECT_EQ(given.shell_count, own.shell_count);
    EXPECT_EQ(given.nonmanifold_vertices, own.nonmanifold_vertices);
}

}  // namespace
