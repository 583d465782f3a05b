#include "core/mesh/vertex_rings.h"

#include <gtest/gtest.h>

#include <random>

#include "core/parallel_for.h"

namespace {

std::vector<uint32_t> list(const fp::LargeVector<uint32_t>& values) { return {values.begin(), values.end()}; }

// The rings as the header defines them, built the obvious way.
fp::VertexRings referenceRings(const fp::TriangleMesh& mesh)
{
    fp::VertexRings rings;
    std::vector<std::vector<uint32_t>> lists(mesh.vertices.size());
    for (uint32_t f = 0; f < mesh.triangles.size(); ++f)
        for (uint32_t i = 0; i < 3; ++i) lists[mesh.triangles[f][i]].push_back(3 * f + i);
    rings.start.push_back(0);
    for (const auto& list : lists) {
        rings.corners.insert(rings.corners.end(), list.begin(), list.end());
        rings.start.push_back(static_cast<uint32_t>(rings.corners.size()));
    }
    return rings;
}

// A mesh of random triangles over `vertices` vertices (rings do not look at positions).
fp::TriangleMesh randomMesh(uint32_t vertices, int triangles, unsigned seed)
{
    fp::TriangleMesh mesh;
    mesh.vertices.assign(vertices, {0.0f, 0.0f, 0.0f});
    std::mt19937 random(seed);
    std::uniform_int_distribution<uint32_t> index(0, vertices - 1);
    for (int f = 0; f < triangles; ++f) mesh.triangles.push_back({index(random), index(random), index(random)});
    return mesh;
}

TEST(VertexRings, ListsCornersPerSlotInTriangleOrder)
{
    fp::TriangleMesh mesh;
    mesh.vertices.resize(5);  // vertex 4 is not referenced
    mesh.triangles = {{0, 1, 2}, {2, 1, 3}, {3, 3, 0}};
    const fp::VertexRings rings = fp::buildVertexRings(mesh);
    EXPECT_EQ(list(rings.start), (std::vector<uint32_t>{0, 2, 4, 6, 9, 9}));
    EXPECT_EQ(list(rings.corners), (std::vector<uint32_t>{0, 8, 1, 4, 2, 3, 5, 6, 7}));
}

TEST(VertexRings, LargeRandomMeshMatchesTheReference)
{
    // Enough vertices that the build runs split over threads.
    const fp::TriangleMesh mesh = randomMesh(300000, 400000, 7);
    const fp::VertexRings rings = fp::buildVertexRings(mesh);
    const fp::VertexRings reference = referenceRings(mesh);
    EXPECT_EQ(list(rings.start), list(reference.start));
    EXPECT_EQ(list(rings.corners), list(reference.corners));
}

// Smoothing frees the corners during its sweeps and fills them again from start.
TEST(VertexRings, RefilledCornersEqualTheFirstBuild)
{
    const fp::TriangleMesh mesh = randomMesh(200000, 250000, 11);
    fp::VertexRings rings = fp::buildVertexRings(mesh);
    const std::vector<uint32_t> first = list(rings.corners);
    rings.corners = fp::LargeVector<uint32_t>();
    fp::fillRingCorners(mesh, rings);
    EXPECT_EQ(list(rings.corners), first);
    EXPECT_EQ(list(rings.corners), list(referenceRings(mesh).corners));
}

// Smoothing's sweeps read each corner's next vertex, in ring order but placed and numbered their own way, filled
// without the corners.
TEST(VertexRings, SuccessorsAreEachCornersNextVertexInRingOrder)
{
    const fp::TriangleMesh mesh = randomMesh(100000, 150000, 13);
    const fp::VertexRings rings = fp::buildVertexRings(mesh);
    const fp::VertexRings starts = fp::buildRingStarts(mesh);
    EXPECT_EQ(list(starts.start), list(rings.start));
    EXPECT_TRUE(starts.corners.empty());
    // Mapped through a permutation, each vertex's where another order puts them (here: vertices last to first).
    const auto n = static_cast<uint32_t>(mesh.vertices.size());
    fp::LargeVector<uint32_t> map(n), first(n);
    uint32_t at = 0;
    for (uint32_t v = n; v-- > 0;) {
        map[v] = n - 1 - v;
        first[v] = at;
        at += starts.start[v + 1] - starts.start[v];
    }
    fp::LargeVector<uint32_t> successors(rings.corners.size());
    fp::fillRingSuccessors(mesh, first, map, successors, starts);
    for (uint32_t v = 0; v < n; ++v)
        for (uint32_t i = 0; i < rings.start[v + 1] - rings.start[v]; ++i) {
            const uint32_t c = rings.corners[rings.start[v] + i];
            ASSERT_EQ(successors[first[v] + i], map[mesh.triangles[c / 3][(c % 3 + 1) % 3]]) << "vertex " << v;
        }
}

// A strip numbered along its length, as a surface from marching tetrahedra is layer by layer: each thread's range of
// vertices has its corners in part of the triangles, and the fill reads only that part.
TEST(VertexRings, FillsEachRangeFromTheCornersItsVerticesHave)
{
    fp::TriangleMesh mesh;
    const uint32_t n = 300000;
    mesh.vertices.assign(n, {0.0f, 0.0f, 0.0f});
    for (uint32_t i = 0; i + 2 < n; ++i) mesh.triangles.push_back(i % 2 == 0 ? std::array<uint32_t, 3>{i, i + 1, i + 2} : std::array<uint32_t, 3>{i + 1, i, i + 2});
    const fp::VertexRings reference = referenceRings(mesh);
    for (const int threads : {1, 2, 3}) {
        fp::setThreadLimit(threads);
        const fp::VertexRings rings = fp::buildVertexRings(mesh);
        EXPECT_EQ(list(rings.corners), list(reference.corners)) << threads << " threads";
        ASSERT_EQ(rings.spans.size(), static_cast<size_t>(threads));
        for (const auto& span : rings.spans) {  // each a part only, where there are several
            if (threads > 1) {
                EXPECT_LT(span.end_corner - span.first_corner, rings.corners.size()) << threads << " threads";
            }
        }
        // Spans of another split are not used: filled on another thread count, the rings are still the same.
        fp::VertexRings refill = rings;
        refill.corners = fp::LargeVector<uint32_t>();
        fp::setThreadLimit(threads == 1 ? 2 : 1);
        fp::fillRingCorners(mesh, refill);
        EXPECT_EQ(list(refill.corners), list(reference.corners)) << threads << " threads, refilled on another count";
    }
    fp::setThreadLimit(0);
}

TEST(VertexRings, EmptyMeshHasEmptyRings)
{
    fp::TriangleMesh mesh;
    mesh.vertices.resize(3);
    const fp::VertexRings rings = fp::buildVertexRings(mesh);
    EXPECT_EQ(list(rings.start), (std::vector<uint32_t>{0, 0, 0, 0}));
    EXPECT_TRUE(rings.corners.empty());
}

}  // namespace
