#include "core/mesh/vertex_rings.h"

#include <algorithm>
#include <atomic>
#include <cassert>
#include <mutex>
#include <vector>

#include "core/parallel_for.h"

namespace fp {

static_assert(sizeof(std::array<uint32_t, 3>) == 3 * sizeof(uint32_t), "triangles are read as one index array");

namespace {

// The vertices of one thread's range, as buildRingStarts() and fillRings() split them.
constexpr int64_t kVerticesPerThread = 1 << 16;

// For each corner c at a vertex v, in ascending order, out[first[v] + i] = value(c) for its i-th (first: each
// vertex's offset in out, rings.start for the rings' own order). Each thread owns a range of vertices and scans
// the corners, all of them or the span `spans` gives for its range: no atomics, and the same result for any split.
template <typename Value>
void fillRings(const TriangleMesh& mesh, const std::vector<VertexRings::CornerSpan>& spans, const uint32_t* first,
               uint32_t* out, Value&& value)
{
    const auto vertex_count = static_cast<int64_t>(mesh.vertices.size());
    const auto corner_count = static_cast<uint32_t>(mesh.triangles.size() * 3);
    const uint32_t* index = mesh.triangles.empty() ? nullptr : mesh.triangles.front().data();
    parallelFor(vertex_count, [&](int64_t begin, int64_t end) {
        const auto lo = static_cast<uint32_t>(begin);
        const auto span = static_cast<uint32_t>(end - begin);
        uint32_t from = 0, to = corner_count;
        for (const VertexRings::CornerSpan& s : spans)
            if (s.first_vertex == lo && s.end_vertex == static_cast<uint32_t>(end)) from = s.first_corner, to = s.end_corner;
        std::vector<uint32_t> fill;
        reserveResident(fill, span);
        fill.assign(first + begin, first + end);
        for (uint32_t c = from; c < to; ++c)
            if (index[c] - lo < span) out[fill[index[c] - lo]++] = value(index, c);
    }, kVerticesPerThread);
}

}  // namespace

bool ringsFitMesh(const VertexRings& rings, const TriangleMesh& mesh)
{
    return rings.start.size() == mesh.vertices.size() + 1 && rings.corners.size() == 3 * mesh.triangles.size();
}

uint32_t largestValence(const VertexRings& rings)
{
    if (rings.start.size() < 2) return 0;
    std::atomic<uint32_t> largest{0};
    parallelFor(static_cast<int64_t>(rings.start.size() - 1), [&](int64_t first, int64_t last) {
        uint32_t local = 0;
        for (auto v = size_t(first); v < size_t(last); ++v) local = std::max(local, rings.start[v + 1] - rings.start[v]);
        for (uint32_t seen = largest.load(); local > seen && !largest.compare_exchange_weak(seen, local);) {
        }
    });
    return largest.load();
}

VertexRings buildRingStarts(const TriangleMesh& mesh)
{
    assert(mesh.triangles.size() * 3 < (uint64_t{1} << 32));
    const auto vertex_count = static_cast<int64_t>(mesh.vertices.size());
    const auto corner_count = static_cast<uint32_t>(mesh.triangles.size() * 3);
    const uint32_t* index = mesh.triangles.empty() ? nullptr : mesh.triangles.front().data();
    VertexRings rings;
    assignResident(rings.start, static_cast<size_t>(vertex_count) + 1, 0u);
    // Each thread owns a range of vertices and scans every corner: no atomics, and the same result for any split.
    // Where its corners lie is noted for the fill (fillRings()).
    uint32_t* count = rings.start.data() + 1;
    std::mutex spans_lock;
    parallelFor(vertex_count, [&](int64_t begin, int64_t end) {
        const auto lo = static_cast<uint32_t>(begin);
        const auto span = static_cast<uint32_t>(end - begin);
        uint32_t first = corner_count, end_corner = 0;  // none yet: an empty span
        for (uint32_t c = 0; c < corner_count; ++c)
            if (index[c] - lo < span) {
                ++count[index[c]];
                first = std::min(first, c);
                end_corner = c + 1;
            }
        const std::lock_guard<std::mutex> lock(spans_lock);
        rings.spans.push_back({lo, static_cast<uint32_t>(end), std::min(first, end_corner), end_corner});
    }, kVerticesPerThread);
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
    assert(rings.start.size() == mesh.vertices.size() + 1 && rings.start.back() == mesh.triangles.size() * 3);
    rings.corners.resize(mesh.triangles.size() * 3);
    fillRings(mesh, rings.spans, rings.start.data(), rings.corners.data(), [](const uint32_t*, uint32_t c) { return c; });
}

void fillRingSuccessors(const TriangleMesh& mesh, const LargeVector<uint32_t>& first, const LargeVector<uint32_t>& map,
                        LargeVector<uint32_t>& out, const VertexRings& rings)
{
    assert(first.size() >= mesh.vertices.size() && map.size() >= mesh.vertices.size());
    assert(out.size() == mesh.triangles.size() * 3);
    const uint32_t* to = map.data();
    fillRings(mesh, rings.spans, first.data(), out.data(),
              [to](const uint32_t* index, uint32_t c) { return to[index[c % 3 == 2 ? c - 2 : c + 1]]; });
}

}  // namespace fp
