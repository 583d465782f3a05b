#include "core/mesh/mesh_check.h"

#include <algorithm>
#include <atomic>
#include <cassert>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <mutex>
#include <numeric>
#include <utility>
#include <vector>

#include "core/huge_page_allocator.h"
#include "core/mesh/vertex_rings.h"
#include "core/parallel_for.h"

namespace fp {
namespace {

// Area, volume and degenerate count of the triangles [begin, end), summed in triangle order.
struct TriangleSums {
    double area = 0.0;
    double volume6 = 0.0;
    int64_t degenerate = 0;
};

// What the per-vertex pass counts; merged across threads by addition, min and max (order-independent).
struct VertexCounts {
    int64_t vertices = 0;
    int64_t edges = 0;
    int64_t boundary = 0;
    int64_t nonmanifold_edges = 0;
    int64_t misoriented = 0;
    int64_t nonmanifold_vertices = 0;
    bool any = false;
    std::array<float, 3> min{0, 0, 0};
    std::array<float, 3> max{0, 0, 0};

    void merge(const VertexCounts& other)
    {
        vertices += other.vertices;
        edges += other.edges;
        boundary += other.boundary;
        nonmanifold_edges += other.nonmanifold_edges;
        misoriented += other.misoriented;
        nonmanifold_vertices += other.nonmanifold_vertices;
        for (int a = 0; a < 3 && other.any; ++a) {
            min[a] = any ? std::min(min[a], other.min[a]) : other.min[a];
            max[a] = any ? std::max(max[a], other.max[a]) : other.max[a];
        }
        any = any || other.any;
    }
};

struct VertexScratch {
    std::vector<uint64_t> edge_keys;                  // (other end << 1) | traversed low → high
    std::vector<std::pair<uint32_t, uint32_t>> link;  // (next, prev) around v, one per incident corner
    std::vector<std::pair<uint32_t, uint32_t>> by_prev;
    std::vector<uint32_t> first_unused;
    std::vector<char> used;
};

// The undirected edges whose lower end is v, each classified once: every directed edge a → b of the mesh is
// listed at min(a, b), as v's outgoing edge (v → w, w >= v) or incoming edge (u → v, u > v).
void classifyEdges(const TriangleMesh& mesh, const VertexRings& rings, uint32_t v, VertexScratch& scratch,
                   VertexCounts& counts)
{
    auto& keys = scratch.edge_keys;
    keys.clear();
    for (uint32_t k = rings.start[v]; k < rings.start[v + 1]; ++k) {
        const uint32_t c = rings.corners[k];
        const auto& t = mesh.triangles[c / 3];
        const uint32_t w = t[(c % 3 + 1) % 3];
        const uint32_t u = t[(c % 3 + 2) % 3];
        if (w >= v) keys.push_back((uint64_t{w} << 1) | (v < w ? 1u : 0u));
        if (u > v) keys.push_back(uint64_t{u} << 1);
    }
    std::sort(keys.begin(), keys.end());
    for (size_t i = 0; i < keys.size();) {
        size_t j = i;
        int forward = 0;
        while (j < keys.size() && (keys[j] >> 1) == (keys[i] >> 1)) forward += static_cast<int>(keys[j++] & 1);
        const size_t uses = j - i;
        ++counts.edges;
        if (uses == 1) ++counts.boundary;
        else if (uses > 2) ++counts.nonmanifold_edges;
        else if (forward != 1) ++counts.misoriented;
        i = j;
    }
}

// A manifold vertex's triangles, linked through their shared edges, form one fan: from the first corner, step to
// the first unused corner (in ring order) whose previous vertex is this one's next, until there is none; every
// corner must be visited. The corners are sorted by previous vertex for the steps, and each group of equal ones
// keeps where its first unused corner is: O(d log d) for a vertex of d corners, also for one in a huge number
// of triangles (a file's cone apex), where a search through all corners at each step would be O(d²).
bool formsOneFan(const TriangleMesh& mesh, const VertexRings& rings, uint32_t v, VertexScratch& scratch)
{
    auto& link = scratch.link;
    link.clear();
    for (uint32_t k = rings.start[v]; k < rings.start[v + 1]; ++k) {
        const auto& t = mesh.triangles[rings.corners[k] / 3];
        const int i = t[0] == v ? 0 : t[1] == v ? 1 : 2;
        link.emplace_back(t[(i + 1) % 3], t[(i + 2) % 3]);
    }
    auto& by_prev = scratch.by_prev;  // (prev, corner), ascending
    by_prev.clear();
    for (uint32_t j = 0; j < link.size(); ++j) by_prev.emplace_back(link[j].second, j);
    std::sort(by_prev.begin(), by_prev.end());
    auto& first_unused = scratch.first_unused;  // at a group's first position: its first corner not yet used
    first_unused.resize(by_prev.size());
    for (uint32_t p = 0; p < by_prev.size(); ++p) first_unused[p] = p;
    scratch.used.assign(link.size(), 0);
    size_t visited = 1;
    scratch.used[0] = 1;
    uint32_t current = link[0].first;
    for (;;) {
        const auto group = std::lower_bound(by_prev.begin(), by_prev.end(), std::pair<uint32_t, uint32_t>{current, 0});
        if (group == by_prev.end() || group->first != current) break;
        const auto g = static_cast<size_t>(group - by_prev.begin());
        size_t p = first_unused[g];
        while (p < by_prev.size() && by_prev[p].first == current && scratch.used[by_prev[p].second]) ++p;
        first_unused[g] = static_cast<uint32_t>(p);
        if (p == by_prev.size() || by_prev[p].first != current) break;
        const uint32_t found = by_prev[p].second;
        scratch.used[found] = 1;
        ++visited;
        current = link[found].first;
    }
    return visited == link.size();
}

// The common case in one pass, without sorting: around v, each corner's next and previous vertex (w, u). v is a
// closed manifold vertex whose edges are consistently oriented exactly when each w is the u of one corner only
// (each edge v–w then has two triangles, run opposite ways) and stepping from a corner to the one whose u is its
// w visits every corner in one cycle (one fan). Then v's edges to higher vertices are counted, as classifyEdges()
// and formsOneFan() would count them. False (nothing counted): those decide, with the full classification.
template <uint32_t kCorners>
bool countPerfectVertexUpTo(const TriangleMesh& mesh, const VertexRings& rings, uint32_t v, VertexCounts& counts)
{
    const uint32_t first = rings.start[v];
    const uint32_t d = rings.start[v + 1] - first;
    // Past the d corners, u holds v itself, which no w equals (a corner with w == v is degenerate, refused
    // below): each search then runs over all kCorners slots with a fixed count and no early exit, so it has no
    // branch to mispredict (one would fail once a corner, its match being at a random place).
    uint32_t w[kCorners], u[kCorners];
    for (uint32_t k = 0; k < kCorners; ++k) u[k] = v;
    uint32_t degenerate = 0;
    for (uint32_t k = 0; k < d; ++k) {
        const uint32_t c = rings.corners[first + k];
        const auto& t = mesh.triangles[c / 3];
        w[k] = t[(c % 3 + 1) % 3];
        u[k] = t[(c % 3 + 2) % 3];
        degenerate |= static_cast<uint32_t>(w[k] == v) | static_cast<uint32_t>(u[k] == v) | static_cast<uint32_t>(w[k] == u[k]);
    }
    if (degenerate != 0) return false;
    uint8_t following[kCorners];
    uint32_t unmatched = 0;
    for (uint32_t i = 0; i < d; ++i) {
        uint32_t matches = 0, found = 0;
        for (uint32_t j = 0; j < kCorners; ++j) {
            const uint32_t hit = u[j] == w[i] ? 1 : 0;
            matches += hit;
            found |= (0u - hit) & j;
        }
        unmatched |= matches ^ 1;  // none: a boundary or a misoriented edge; two or more: a non-manifold edge
        following[i] = static_cast<uint8_t>(found);
    }
    if (unmatched != 0) return false;
    uint32_t at = 0;
    for (uint32_t step = 1; step < d; ++step) {
        at = following[at];
        if (at == 0) return false;  // a cycle shorter than the fan: several fans meet at v
    }
    if (following[at] != 0) return false;
    for (uint32_t k = 0; k < d; ++k) counts.edges += w[k] > v ? 1 : 0;
    return true;
}

// The common case in one pass, without sorting: around v, each corner's next and previous vertex (w, u). v is a
// closed manifold vertex whose edges are consistently oriented exactly when each w is the u of one corner only
// (each edge v–w then has two triangles, run opposite ways) and stepping from a corner to the one whose u is its
// w visits every corner in one cycle (one fan). Then v's edges to higher vertices are counted, as classifyEdges()
// and formsOneFan() would count them. False (nothing counted): those decide, with the full classification.
bool countPerfectVertex(const TriangleMesh& mesh, const VertexRings& rings, uint32_t v, VertexCounts& counts)
{
    const uint32_t d = rings.start[v + 1] - rings.start[v];
    if (d < 3) return false;
    if (d <= 8) return countPerfectVertexUpTo<8>(mesh, rings, v, counts);
    if (d <= 16) return countPerfectVertexUpTo<16>(mesh, rings, v, counts);  // decimation's merged vertices
    if (d <= 32) return countPerfectVertexUpTo<32>(mesh, rings, v, counts);
    return false;
}

void examineVertex(const TriangleMesh& mesh, const VertexRings& rings, uint32_t v, VertexScratch& scratch,
                   VertexCounts& counts)
{
    if (rings.start[v] == rings.start[v + 1]) return;  // not referenced
    ++counts.vertices;
    for (int a = 0; a < 3; ++a) {
        float c = mesh.vertices[v][a];
        if (std::isnan(c)) continue;
        if (c == 0.0f) c = 0.0f;  // one zero, so min and max do not depend on the visiting order
        counts.min[a] = counts.any ? std::min(counts.min[a], c) : c;
        counts.max[a] = counts.any ? std::max(counts.max[a], c) : c;
    }
    counts.any = true;
    if (countPerfectVertex(mesh, rings, v, counts)) return;
    classifyEdges(mesh, rings, v, scratch, counts);
    if (!formsOneFan(mesh, rings, v, scratch)) ++counts.nonmanifold_vertices;
}

// Lock-free union-find: a root is only ever linked under a smaller root, so the roots, and their number, are
// the same whatever the order of the unions. Path halving stores with a plain (relaxed) store, not a
// compare-and-swap: only a root's parent is ever swapped (in unite()), and a non-root's parent only ever moves
// to one of its ancestors, so any halving step that lands stores an ancestor and every path still ends at the
// same root. The parents are plain integers, accessed atomically through std::atomic_ref while threads unite
// (an array of std::atomic cannot be made resident before it is zeroed: see makeResident()).
using Parent = std::atomic_ref<uint32_t>;

uint32_t findRoot(LargeVector<uint32_t>& parent, uint32_t v)
{
    for (;;) {
        const uint32_t p = Parent(parent[v]).load(std::memory_order_relaxed);
        if (p == v) return v;
        const uint32_t g = Parent(parent[p]).load(std::memory_order_relaxed);
        if (g != p) Parent(parent[v]).store(g, std::memory_order_relaxed);
        v = g;
    }
}

void unite(LargeVector<uint32_t>& parent, uint32_t a, uint32_t b)
{
    for (;;) {
        a = findRoot(parent, a);
        b = findRoot(parent, b);
        if (a == b) return;
        if (a < b) std::swap(a, b);
        uint32_t expected = a;
        if (Parent(parent[a]).compare_exchange_strong(expected, b)) return;
    }
}

// Triangles [begin, end) in one pass: their area and signed volume summed in order, degenerate ones counted,
// and each one's vertices united (parent: every vertex its own root before the first pass).
TriangleSums sumAndUniteTriangles(const TriangleMesh& mesh, int64_t begin, int64_t end,
                                  LargeVector<uint32_t>& parent)
{
    TriangleSums sums;
    for (int64_t f = begin; f < end; ++f) {
        const auto& t = mesh.triangles[f];
        const TriangleGeometry g = triangleGeometry(mesh, static_cast<size_t>(f));
        sums.area += 0.5 * g.twice_area;
        if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2] || g.twice_area == 0.0) ++sums.degenerate;
        sums.volume6 += g.volume6;
        unite(parent, t[0], t[1]);
        unite(parent, t[0], t[2]);
    }
    return sums;
}

// Shells: the roots among the referenced vertices once every triangle is united.
int64_t countShells(const VertexRings& rings, const LargeVector<uint32_t>& parent)
{
    std::atomic<int64_t> shells{0};
    parallelFor(static_cast<int64_t>(parent.size()), [&](int64_t begin, int64_t end) {
        int64_t local = 0;
        for (int64_t v = begin; v < end; ++v)
            if (rings.start[v] != rings.start[v + 1] && parent[v] == v) ++local;
        shells += local;
    });
    return shells;
}

uint32_t canonicalBits(float value)
{
    if (value == 0.0f) value = 0.0f;
    uint32_t bits = 0;
    std::memcpy(&bits, &value, sizeof bits);
    return bits;
}

uint64_t positionHash(const std::array<float, 3>& p)
{
    uint64_t h = canonicalBits(p[0]) * 0x9E3779B97F4A7C15ull;
    h = (h ^ (h >> 29) ^ canonicalBits(p[1])) * 0xBF58476D1CE4E5B9ull;
    h = (h ^ (h >> 32) ^ canonicalBits(p[2])) * 0x94D049BB133111EBull;
    return h ^ (h >> 31);
}

bool samePosition(const std::array<float, 3>& a, const std::array<float, 3>& b)
{
    return canonicalBits(a[0]) == canonicalBits(b[0]) && canonicalBits(a[1]) == canonicalBits(b[1]) &&
           canonicalBits(a[2]) == canonicalBits(b[2]);
}

}  // namespace

bool MeshCheck::printable() const { return problems().empty(); }

std::string MeshCheck::problems() const
{
    std::string text;
    auto add = [&](int64_t n, const char* what) {
        if (n == 0) return;
        if (!text.empty()) text += "; ";
        text += std::to_string(n) + " " + what;
    };
    if (triangle_count == 0) return "the mesh is empty";
    add(boundary_edges, "boundary edges (holes)");
    add(nonmanifold_edges, "non-manifold edges");
    add(nonmanifold_vertices, "non-manifold vertices");
    add(misoriented_edges, "inconsistently oriented edges");
    add(degenerate_triangles, "degenerate triangles");
    if (shell_count > 1) add(shell_count, "separate shells (expected 1)");
    if (misoriented_edges == 0 && volume_mm3 <= 0.0) {
        if (!text.empty()) text += "; ";
        text += "normals point inward (negative volume)";
    }
    return text;
}

std::string MeshCheck::summary() const
{
    char buffer[256];
    std::snprintf(buffer, sizeof buffer, "%s, %s, %s, %lld shell%s, Euler %lld, %.1f cm3, %.1f x %.1f x %.1f mm",
                  watertight() ? "watertight" : "NOT watertight", manifold() ? "2-manifold" : "NOT manifold",
                  oriented() ? "outward-oriented" : "NOT oriented", static_cast<long long>(shell_count),
                  shell_count == 1 ? "" : "s", static_cast<long long>(euler_characteristic), volume_mm3 / 1000.0,
                  static_cast<double>(max[0] - min[0]), static_cast<double>(max[1] - min[1]),
                  static_cast<double>(max[2] - min[2]));
    std::string text = buffer;
    if (degenerate_triangles > 0) text += ", " + std::to_string(degenerate_triangles) + " degenerate triangles";
    return text;
}

namespace {

// A hash of n bytes read as 8-byte words (the tail zero-padded), in order: four multiply-xorshift chains, each
// over every fourth word, so that their multiplies overlap (one chain over all words ran at ~1.2 bytes a cycle:
// 2.2 ms a fingerprint of the 300³ phantom's mesh, taken three times a conversion).
uint64_t hashBytes(const unsigned char* bytes, size_t n, uint64_t seed)
{
    const auto mix = [](uint64_t h, uint64_t word) {
        h = (h ^ word) * 0xBF58476D1CE4E5B9ull;
        return h ^ (h >> 31);
    };
    uint64_t lane[4] = {seed ^ (n * 0x9E3779B97F4A7C15ull), seed + 0x632BE59BD9B4E019ull,
                        seed ^ 0x85EBCA77C2B2AE63ull, seed + 0xC2B2AE3D27D4EB4Full};
    size_t i = 0;
    for (; i + 32 <= n; i += 32) {
        uint64_t words[4];
        std::memcpy(words, bytes + i, 32);
        for (int k = 0; k < 4; ++k) lane[k] = mix(lane[k], words[k]);
    }
    for (; i + 8 <= n; i += 8) {
        uint64_t word = 0;
        std::memcpy(&word, bytes + i, 8);
        lane[0] = mix(lane[0], word);
    }
    uint64_t tail = 0;
    if (n > i) std::memcpy(&tail, bytes + i, n - i);  // bytes may be null when n is 0
    uint64_t h = mix(mix(mix(lane[0], lane[1]), lane[2]), lane[3]);
    h = (h ^ tail) * 0x94D049BB133111EBull;
    return h ^ (h >> 29);
}

// hashBytes() over fixed blocks on all cores, the block hashes combined in order: the same for any thread count.
uint64_t hashArray(const void* data, size_t n, uint64_t seed)
{
    constexpr size_t kBlock = size_t{1} << 20;
    const auto* bytes = static_cast<const unsigned char*>(data);
    const size_t blocks = (n + kBlock - 1) / kBlock;
    std::vector<uint64_t> hashes(blocks);
    parallelFor(static_cast<int64_t>(blocks), [&](int64_t begin, int64_t end) {
        for (int64_t b = begin; b < end; ++b) {
            const size_t first = static_cast<size_t>(b) * kBlock;
            hashes[static_cast<size_t>(b)] =
                hashBytes(bytes + first, std::min(kBlock, n - first), seed + static_cast<uint64_t>(b));
        }
    }, 1);
    return hashBytes(reinterpret_cast<const unsigned char*>(hashes.data()), hashes.size() * sizeof(uint64_t), seed ^ n);
}

}  // namespace

uint64_t meshFingerprint(const TriangleMesh& mesh)
{
    static_assert(sizeof(mesh.vertices[0]) == 12 && sizeof(mesh.triangles[0]) == 12, "packed coordinates and indices");
    const uint64_t vertices = hashArray(mesh.vertices.data(), mesh.vertices.size() * 12, 1);
    const uint64_t triangles = hashArray(mesh.triangles.data(), mesh.triangles.size() * 12, 2);
    return hashBytes(reinterpret_cast<const unsigned char*>(&vertices), 8, triangles);
}

MeshCheck checkMesh(const TriangleMesh& mesh, const Progress& progress, const VertexRings* known_rings)
{
    const auto stopIfCancelled = [&progress] {
        if (progress.cancelled()) throw CancelledError{};
    };
    MeshCheck check;
    check.triangle_count = static_cast<int64_t>(mesh.triangles.size());
    check.mesh_fingerprint = meshFingerprint(mesh);
    if (mesh.triangles.empty()) return check;

    VertexRings built;
    if (known_rings == nullptr) built = buildVertexRings(mesh);
    const VertexRings& rings = known_rings != nullptr ? *known_rings : built;
    assert(rings.start.size() == mesh.vertices.size() + 1 && rings.corners.size() == 3 * mesh.triangles.size());
    stopIfCancelled();
    // The vertex pass also makes every vertex its own root for the shells' union-find.
    LargeVector<uint32_t> parent;  // written in whole by the vertex pass
    reserveResident(parent, mesh.vertices.size());
    parent.resize(mesh.vertices.size());
    VertexCounts counts;
    std::mutex merge;
    // In pieces that either thread takes (a merged vertex's fan takes longer: decimation's are not spread evenly).
    parallelForPieces(static_cast<int64_t>(mesh.vertices.size()), [&](int64_t begin, int64_t end) {
        VertexScratch scratch;
        VertexCounts local;
        for (int64_t v = begin; v < end; ++v) {
            parent[v] = static_cast<uint32_t>(v);
            examineVertex(mesh, rings, static_cast<uint32_t>(v), scratch, local);
        }
        const std::lock_guard<std::mutex> lock(merge);
        counts.merge(local);
    });
    check.vertex_count = counts.vertices;
    check.edge_count = counts.edges;
    check.boundary_edges = counts.boundary;
    check.nonmanifold_edges = counts.nonmanifold_edges;
    check.misoriented_edges = counts.misoriented;
    check.nonmanifold_vertices = counts.nonmanifold_vertices;
    check.min = counts.min;
    check.max = counts.max;
    stopIfCancelled();
    // One pass over the triangles in fixed blocks on all cores: the sums of each block, added in block order (the
    // same bits for any thread count), and the unions for the shells (whose roots are the same in any order).
    constexpr int64_t kBlock = 1 << 15;
    const int64_t block_count = (check.triangle_count + kBlock - 1) / kBlock;
    std::vector<TriangleSums> blocks(static_cast<size_t>(block_count));
    parallelForPieces(block_count, [&](int64_t begin, int64_t end) {
        for (int64_t b = begin; b < end; ++b)
            blocks[b] = sumAndUniteTriangles(mesh, b * kBlock, std::min(check.triangle_count, (b + 1) * kBlock), parent);
    }, 1);
    double volume6 = 0.0;
    for (const TriangleSums& sums : blocks) {
        check.area_mm2 += sums.area;
        volume6 += sums.volume6;
        check.degenerate_triangles += sums.degenerate;
    }
    check.volume_mm3 = volume6 / 6.0;
    check.shell_count = countShells(rings, parent);
    check.euler_characteristic = check.vertex_count - check.edge_count + check.triangle_count;
    return check;
}

int64_t markCoincidentVertices(std::span<const std::array<float, 3>> positions, std::vector<char>& marked)
{
    const auto count = static_cast<int64_t>(positions.size());
    assignResident(marked, positions.size(), char{0});
    // 32 bits of the hash: the partition from the top, the slot from the bottom (they meet only past 2^28
    // vertices per partition); half the memory of 64, and this runs at the safety pass, smoothing's peak.
    LargeVector<uint32_t> hashes;
    resizeForWriting(hashes, positions.size());
    parallelForPieces(count, [&](int64_t begin, int64_t end) {  // fresh memory: first come, first served
        for (int64_t v = begin; v < end; ++v) {
            const uint64_t h = positionHash(positions[v]);
            hashes[v] = static_cast<uint32_t>(h ^ (h >> 32));
        }
    });
    // The hash's top bits split the positions into partitions, each searched on its own (open addressing):
    // equal positions share a partition, so the marks do not depend on which thread took which. The members of
    // each partition are listed first (a counting sort, ascending within each), so no partition scans them all.
    constexpr int kPartitionBits = 3;
    constexpr size_t kPartitions = size_t{1} << kPartitionBits;
    const auto partitionOf = [&](int64_t v) { return static_cast<size_t>(hashes[v] >> (32 - kPartitionBits)); };
    // Counted and listed in fixed blocks of vertices on all cores, each block's members after the blocks before.
    constexpr int64_t kBlock = int64_t{1} << 16;
    const int64_t blocks = (count + kBlock - 1) / kBlock;
    std::vector<std::array<size_t, kPartitions>> at(static_cast<size_t>(blocks));
    parallelFor(blocks, [&](int64_t first_block, int64_t last_block) {
        for (int64_t b = first_block; b < last_block; ++b) {
            std::array<size_t, kPartitions> in_block{};
            for (int64_t v = b * kBlock; v < std::min(count, (b + 1) * kBlock); ++v) ++in_block[partitionOf(v)];
            at[static_cast<size_t>(b)] = in_block;
        }
    }, 1);
    std::array<size_t, kPartitions + 1> first{};
    for (size_t p = 0; p < kPartitions; ++p) {
        size_t next = first[p];
        for (auto& block : at) next += std::exchange(block[p], next);
        first[p + 1] = next;
    }
    LargeVector<uint32_t> members;
    resizeForWriting(members, positions.size());
    parallelFor(blocks, [&](int64_t first_block, int64_t last_block) {
        for (int64_t b = first_block; b < last_block; ++b) {
            std::array<size_t, kPartitions> next = at[static_cast<size_t>(b)];
            for (int64_t v = b * kBlock; v < std::min(count, (b + 1) * kBlock); ++v)
                members[next[partitionOf(v)]++] = static_cast<uint32_t>(v);
        }
    }, 1);
    std::atomic<int64_t> total{0};
    parallelFor(static_cast<int64_t>(kPartitions), [&](int64_t first_partition, int64_t last_partition) {
        std::vector<uint32_t> table;
        int64_t local = 0;
        for (auto partition = static_cast<size_t>(first_partition); partition < static_cast<size_t>(last_partition);
             ++partition) {
            const size_t in_partition = first[partition + 1] - first[partition];
            size_t size = 16;
            while (size < 2 * in_partition) size *= 2;
            assignResident(table, size, UINT32_MAX);  // ~1 MB: one call, not a fault per page
            const size_t mask = size - 1;
            for (size_t m = first[partition]; m < first[partition + 1]; ++m) {
                const uint32_t v = members[m];
                for (size_t slot = hashes[v] & mask;; slot = (slot + 1) & mask) {
                    const uint32_t other = table[slot];
                    if (other == UINT32_MAX) {
                        table[slot] = v;
                        break;
                    }
                    if (hashes[other] == hashes[v] && samePosition(positions[other], positions[v])) {
                        local += marked[other] ? 1 : 2;
                        marked[other] = marked[v] = 1;
                        break;
                    }
                }
            }
        }
        total += local;
    }, 1);
    return total;
}

TriangleMesh weldByPosition(const TriangleMesh& mesh)
{
    std::vector<uint32_t> order(mesh.vertices.size());
    std::iota(order.begin(), order.end(), 0u);
    auto bits = [&](uint32_t i) {
        std::array<uint32_t, 3> b{};
        std::memcpy(b.data(), mesh.vertices[i].data(), sizeof b);
        return b;
    };
    std::sort(order.begin(), order.end(), [&](uint32_t a, uint32_t b) { return bits(a) < bits(b); });
    TriangleMesh welded;
    std::vector<uint32_t> remap(mesh.vertices.size());
    for (size_t k = 0; k < order.size(); ++k) {
        if (k == 0 || bits(order[k]) != bits(order[k - 1])) welded.vertices.push_back(mesh.vertices[order[k]]);
        remap[order[k]] = static_cast<uint32_t>(welded.vertices.size() - 1);
    }
    welded.triangles.reserve(mesh.triangles.size());
    for (const auto& t : mesh.triangles) welded.triangles.push_back({remap[t[0]], remap[t[1]], remap[t[2]]});
    return welded;
}

}  // namespace fp
