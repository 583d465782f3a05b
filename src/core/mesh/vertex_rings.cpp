#include "core/mesh/vertex_rings.h"

#include <cassert>
#include <vector>

#include "core/parallel_for.h"

namespace fp {

static_assert(sizeof(std::array<uint32_t, 3>) == 3 * sizeof(uint32_t), "triangles are read as one index array");

namespace {

// For each vertex in turn (its rings.start slice), value(c) of each corner c at it, in ascending corner order. Each
// thread owns a range of vertices and scans every corner: no atomics, and the same result for any split.
template <typename Value>
void fillRings(const TriangleMesh& mesh, const VertexRings& rings, LargeVector<uint32_t>& out, Value&& value)
{
    const auto vertex_count = static_cast<int64_t>(mesh.vertices.size());
    const auto corner_count = static_cast<uint32_t>(mesh.triangles.size() * 3);
    assert(rings.start.size() == static_cast<size_t>(vertex_count) + 1 && rings.start.back() == corner_count);
    const uint32_t* index = mesh.triangles.empty() ? nullptr : mesh.triangles.front().data();
    out.resize(corner_count);
    parallelFor(vertex_count, [&](int64_t begin, int64_t end) {
        const auto lo = static_cast<uint32_t>(begin);
        const auto span = static_cast<uint32_t>(end - begin);
        std::vector<uint32_t> fill(rings.start.begin() + begin, rings.start.begin() + end);
        for (uint32_t c = 0; c < corner_count; ++c)
            if (index[c] - lo < span) out[fill[index[c] - lo]++] = value(index, c);
    }, 1 << 16);
}

}  // namespace

VertexRings buildRingStarts(const TriangleMesh& mesh)
{
    assert(mesh.triangles.size() * 3 < (uint64_t{1} << 32));
    const auto vertex_count = static_cast<int64_t>(mesh.vertices.size());
    const auto corner_count = static_cast<uint32_t>(mesh.triangles.size() * 3);
    const uint32_t* index = mesh.triangles.empty() ? nullptr : mesh.triangles.front().data();
    VertexRings rings;
    rings.start.assign(static_cast<size_t>(vertex_count) + 1, 0);
    // Each thread owns a range of vertices and scans every corner: no atomics, and the same result for any split.
    uint32_t* count = rings.start.data() + 1;
    parallelFor(vertex_count, [&](int64_t begin, int64_t end) {
        const auto lo = static_cast<uint32_t>(begin);
        const auto span = static_cast<uint32_t>(end - begin);
        for (uint32_t c = 0; c < corner_count; ++c)
            if (index[c] - lo < span) ++count[index[c]];
    }, 1 << 16);
    for (int64_t v = 0; v < vertex_count; ++v) rings.start[v + 1] += rings.start[v];
    return rings;
}

VertexRings buildVertexRings(const TriangleMesh& mesh)
{
    VertexRings rings = buildRingStarts(mesh);
    fillRingCorners(mesh, rings);
    return rings;
}

void fillRingCorners(const TriangleMesh& mesh, VertexRings& rings)
{
    fillRings(mesh, rings, rings.corners, [](const uint32_t*, uint32_t c) { return c; });
}

void fillRingSuccessors(const TriangleMesh& mesh, const VertexRings& rings, LargeVector<uint32_t>& successors)
{
    fillRings(mesh, rings, successors, [](const uint32_t* index, uint32_t c) { return index[c % 3 == 2 ? c - 2 : c + 1]; });
}

}  // namespace fp
