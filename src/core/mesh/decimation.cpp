#include "core/mesh/decimation.h"

#include <meshoptimizer.h>

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <cstdlib>
#include <memory>
#include <numeric>
#include <utility>
#include <vector>

#include "core/mesh/mesh_check.h"
#include "core/huge_page_allocator.h"
#include "core/parallel_for.h"

namespace fp {
namespace {

using Vec3 = std::array<double, 3>;

Vec3 sub(const Vec3& a, const Vec3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
Vec3 cross(const Vec3& a, const Vec3& b)
{
    return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
Vec3 lerp(const Vec3& a, const Vec3& b, double t)
{
    return {a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]), a[2] + t * (b[2] - a[2])};
}

constexpr Stage kStage = Stage::Decimate;
// A new triangle may turn by at most this (cosine of ~78°) against itself before the collapse.
constexpr double kMinNormalCosine = 0.2;
// A new triangle below this quality (4√3·area / Σ edge², 1 for equilateral) is refused unless it improved.
constexpr double kMinQuality = 0.1;
// meshoptimizer's error is a quadric estimate, not a distance bound: measured up to ~1.03× the target on a
// torus, so it is asked for half the bound.
constexpr double kMeshoptimizerMargin = 0.5;
// A collapse is refused when the merged vertex would have more triangles than this (keeps every fan short).
constexpr uint32_t kMaxFan = 40;

// Sum of squared distances to a set of planes n·x + d = 0 (|n| = 1): the upper triangle of the 4×4 matrix.
struct Quadric {
    std::array<double, 10> q;  // xx xy xz xd yy yz yd zz zd dd; Quadric{} is zero

    void addPlane(const Vec3& n, double d)
    {
        const double p[4] = {n[0], n[1], n[2], d};
        size_t k = 0;
        for (int i = 0; i < 4; ++i)
            for (int j = i; j < 4; ++j) q[k++] += p[i] * p[j];
    }
    void add(const Quadric& other)
    {
        for (size_t k = 0; k < q.size(); ++k) q[k] += other.q[k];
    }
    double evaluate(const Vec3& v) const
    {
        const double x = v[0], y = v[1], z = v[2];
        return q[0] * x * x + 2 * q[1] * x * y + 2 * q[2] * x * z + 2 * q[3] * x + q[4] * y * y + 2 * q[5] * y * z +
               2 * q[6] * y + q[7] * z * z + 2 * q[8] * z + q[9];
    }
    // The minimiser when the 3×3 part is well conditioned (Cramer's rule); false otherwise.
    bool minimiser(Vec3& v) const
    {
        const double a = q[0], b = q[1], c = q[2], e = q[4], f = q[5], i = q[7];
        const double det = a * (e * i - f * f) - b * (b * i - f * c) + c * (b * f - e * c);
        const double trace = a + e + i;
        if (!(std::abs(det) > 1e-10 * trace * trace * trace)) return false;
        const double r0 = -q[3], r1 = -q[6], r2 = -q[8];
        const double inverse = 1.0 / det;
        v[0] = (r0 * (e * i - f * f) - b * (r1 * i - f * r2) + c * (r1 * f - e * r2)) * inverse;
        v[1] = (a * (r1 * i - f * r2) - r0 * (b * i - f * c) + c * (b * r2 - r1 * c)) * inverse;
        v[2] = (a * (e * r2 - r1 * f) - b * (b * r2 - r1 * c) + r0 * (b * f - e * c)) * inverse;
        return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]);
    }
};

using Point = std::array<float, 3>;
Vec3 toDouble(const Point& p) { return {p[0], p[1], p[2]}; }
Point toFloat(const Vec3& p) { return {static_cast<float>(p[0]), static_cast<float>(p[1]), static_cast<float>(p[2])}; }

// Storage that the set-up fills on all cores: elements are default-initialised (left as they are for plain
// data), so each page is first touched by the thread that writes it, once.
template <typename T>
struct FillLaterAllocator : HugePageAllocator<T> {
    template <typename U>
    struct rebind {
        using other = FillLaterAllocator<U>;
    };
    FillLaterAllocator() = default;
    template <typename U>
    FillLaterAllocator(const FillLaterAllocator<U>&) noexcept  // NOLINT: allocators convert implicitly
    {
    }
    template <typename U>
    void construct(U* p) noexcept
    {
        ::new (static_cast<void*>(p)) U;
    }
    template <typename U, typename... Args>
    void construct(U* p, Args&&... args)
    {
        ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
    }
};
template <typename T>
using FillLaterVector = std::vector<T, FillLaterAllocator<T>>;

// An edge waiting in a cost bucket: stale once either end changed after it was costed.
struct EdgeEntry {
    uint32_t a, b;  // a < b; b collapses into a
    uint32_t time;  // collapses done when it was costed
};

// Collapses go in order of cost buckets, each a factor 2 wide (a float's exponent), and within a bucket in the
// order the edges arrived (mesh order first): the greedy order within a factor 2, and a pass through a bucket
// walks the mesh in memory order instead of jumping across it. On the 300³ phantom to 1 M triangles, buckets
// 2^(1/4) wide gave an error estimate of 0.0029 instead of 0.0037 mm and a slower collapse loop.
constexpr int kBucketShift = 23;
constexpr size_t kBuckets = size_t{1} << (31 - kBucketShift);
// Among edges of about equal error the shorter goes first: this multiple of its squared length is added to the
// order (never to the error), which keeps collapses from making slivers that refuse the next ones.
constexpr double kLengthWeight = 1e-4;

uint32_t bucketOf(double order)
{
    const float key = static_cast<float>(order);
    uint32_t bits = 0;
    std::memcpy(&bits, &key, sizeof bits);
    return bits >> kBucketShift;  // order >= 0: the sign bit is clear
}

// The entries re-costed during the run, by bucket, in the order pushed. Each bucket is a list of fixed-size
// chunks, and a walked bucket's chunks are reused by the buckets after it (a re-cost goes to the bucket being
// walked or a later one): the run holds only the entries still waiting, and growing a bucket never copies it
// into fresh memory (per-bucket vectors did, ~40 MB of first-touch page faults on the 300³ phantom).
class LaterEntries {
public:
    void push(size_t bucket, const EdgeEntry& entry)
    {
        Bucket& b = m_buckets[bucket];
        if (b.size == b.chunks.size() * kChunk) b.chunks.push_back(freshChunk());
        b.chunks[b.size / kChunk]->entries[b.size % kChunk] = entry;
        ++b.size;
    }

    /// Visits the bucket's entries in order, also those that visit() pushes to it, while more() holds; then
    /// empties the bucket.
    template <typename Visit, typename More>
    void walk(size_t bucket, Visit&& visit, More&& more)
    {
        Bucket& b = m_buckets[bucket];
        for (size_t i = 0; i < b.size && more(); ++i) visit(EdgeEntry(b.chunks[i / kChunk]->entries[i % kChunk]));
        for (Chunk* chunk : b.chunks) m_free.push_back(chunk);
        b = Bucket{};
    }

private:
    static constexpr size_t kChunk = 4096;
    struct Chunk {
        std::array<EdgeEntry, kChunk> entries;
    };
    struct Bucket {
        std::vector<Chunk*> chunks;
        size_t size = 0;
    };

    Chunk* freshChunk()
    {
        if (m_free.empty()) {
            m_all.push_back(std::make_unique<Chunk>());
            return m_all.back().get();
        }
        Chunk* chunk = m_free.back();
        m_free.pop_back();
        return chunk;
    }

    std::vector<Bucket> m_buckets = std::vector<Bucket>(kBuckets);
    std::vector<std::unique_ptr<Chunk>> m_all;
    std::vector<Chunk*> m_free;
};

struct Candidate {
    double cost;
    Vec3 position;
    double order;  ///< cost + kLengthWeight · length²
};

double quality(const Vec3& p0, const Vec3& p1, const Vec3& p2, double& area2)
{
    const Vec3 n = cross(sub(p1, p0), sub(p2, p0));
    area2 = std::sqrt(dot(n, n));
    const double edges = dot(sub(p1, p0), sub(p1, p0)) + dot(sub(p2, p1), sub(p2, p1)) + dot(sub(p0, p2), sub(p0, p2));
    return edges > 0.0 ? 2.0 * std::sqrt(3.0) * area2 / edges : 0.0;
}

bool hasVertex(const std::array<uint32_t, 3>& t, uint32_t v) { return t[0] == v || t[1] == v || t[2] == v; }

// The quadric edge collapse on a welded closed manifold (Garland & Heckbert 1997), in one order of cost buckets.
// Set-up on all cores: vertex → triangle fans (flat, one slice per vertex), quadrics, and the cost of every edge,
// counting-sorted into its bucket. Then one thread walks the buckets from the cheapest: each entry that is not
// stale is checked against the current fans and collapsed, and the merged vertex's edges are re-costed into
// their buckets (the current one at the cheapest). It stops the moment the target is reached.
class QuadricCollapser {
public:
    QuadricCollapser(const TriangleMesh& mesh, double max_error, const Progress& progress)
        : m_positions(mesh.vertices.size()), m_quadrics(mesh.vertices.size()), m_normals(mesh.vertices.size()),
          m_triangles(mesh.triangles.size()), m_alive(mesh.triangles.size(), 1),
          m_alive_count(static_cast<int64_t>(mesh.triangles.size())), m_max_cost(max_error * max_error),
          m_changed_at(mesh.vertices.size(), 0), m_blocked(mesh.vertices.size(), 0), m_seen(mesh.vertices.size(), 0)
    {
        const auto vertex_count = static_cast<int64_t>(mesh.vertices.size());
        parallelFor(vertex_count, [&](int64_t first, int64_t last) {
            for (int64_t v = first; v < last; ++v)
                m_positions[size_t(v)] = mesh.vertices[size_t(v)];
        });
        parallelFor(static_cast<int64_t>(m_triangles.size()), [&](int64_t first, int64_t last) {
            std::copy(mesh.triangles.begin() + first, mesh.triangles.begin() + last, m_triangles.begin() + first);
        });
        buildFans();
        progress.report(kStage, 0.0);
        parallelFor(vertex_count, [&](int64_t first, int64_t last) {
            for (int64_t v = first; v < last; ++v) {
                if ((v & 0xFFFF) == 0 && progress.cancelled()) return;  // the report below throws
                initialiseVertex(static_cast<uint32_t>(v));
            }
        }, 1024);
        progress.report(kStage, 0.0);
        costAllEdges(progress);
        progress.report(kStage, 0.0);
    }

    void run(int64_t target, const Progress& progress)
    {
        m_start = m_alive_count;
        uint32_t visited = 0;
        const auto visit = [&](const EdgeEntry& e) {
            if ((++visited & 0xFFF) == 0) progress.report(kStage, doneFraction(target));
            if (m_changed_at[e.a] > e.time || m_changed_at[e.b] > e.time) return;  // stale
            tryCollapse(e.a, e.b);
        };
        const auto more = [&] { return m_alive_count > target && m_alive_count > 4; };
        for (m_current = 0; m_current < kBuckets && more(); ++m_current) {
            for (size_t i = m_bucket_begin[m_current]; i < m_bucket_begin[m_current + 1] && more(); ++i)
                visit(EdgeEntry{m_costed[i][0], m_costed[i][1], 0});
            m_later.walk(m_current, visit, more);
        }
    }

    int64_t aliveCount() const { return m_alive_count; }
    double doneFraction(int64_t target) const
    {
        return std::min(1.0, double(m_start - m_alive_count) / double(std::max<int64_t>(1, m_start - target)));
    }
    double worstCost() const { return m_worst_cost; }

    /// The decimated mesh, unused vertices dropped, order kept. Frees the collapse's own arrays first, so the
    /// result takes their place rather than adding to the stage's peak; the collapser is spent afterwards.
    TriangleMesh takeResult()
    {
        m_quadrics = {};
        m_normals = {};
        m_pool = {};
        m_fan_begin = {};
        m_fan_size = LargeVector<uint32_t>();
        m_costed = {};
        m_later = {};
        m_seen = LargeVector<uint32_t>();
        m_blocked = LargeVector<uint8_t>();
        // m_changed_at becomes the map from old to new vertex indices.
        LargeVector<uint32_t>& remap = m_changed_at;
        std::fill(remap.begin(), remap.end(), UINT32_MAX);
        for (size_t t = 0; t < m_triangles.size(); ++t)
            if (m_alive[t])
                for (const uint32_t v : m_triangles[t]) remap[v] = 0;
        uint32_t used = 0;
        for (uint32_t& r : remap)
            if (r != UINT32_MAX) r = used++;
        TriangleMesh out;
        out.vertices.resize(used);
        for (size_t v = 0; v < remap.size(); ++v)
            if (remap[v] != UINT32_MAX) out.vertices[remap[v]] = m_positions[v];
        m_positions = {};
        out.triangles.resize(static_cast<size_t>(m_alive_count));
        size_t next = 0;
        for (size_t t = 0; t < m_triangles.size(); ++t)
            if (m_alive[t]) {
                const auto& tri = m_triangles[t];
                out.triangles[next++] = {remap[tri[0]], remap[tri[1]], remap[tri[2]]};
            }
        return out;
    }

private:
    // Fans in one flat pool: vertex v's triangles are m_pool[m_fan_begin[v] .. + m_fan_size[v]). A collapse
    // appends the merged fan; the pool is compacted when it runs out of room.
    void buildFans()
    {
        const size_t vertex_count = m_positions.size();
        m_fan_begin.resize(vertex_count);
        m_fan_size.assign(vertex_count, 0);
        for (const auto& t : m_triangles)
            for (const uint32_t v : t) ++m_fan_size[v];
        uint32_t offset = 0;
        for (size_t v = 0; v < vertex_count; ++v) {
            m_fan_begin[v] = offset;
            offset += m_fan_size[v];
            m_fan_size[v] = 0;
        }
        m_pool.reserve(size_t(offset) + size_t(offset) / 2);
        m_pool.resize(offset);
        for (size_t t = 0; t < m_triangles.size(); ++t)
            for (const uint32_t v : m_triangles[t]) m_pool[m_fan_begin[v] + m_fan_size[v]++] = static_cast<uint32_t>(t);
    }

    const uint32_t* fanBegin(uint32_t v) const { return m_pool.data() + m_fan_begin[v]; }
    const uint32_t* fanEnd(uint32_t v) const { return m_pool.data() + m_fan_begin[v] + m_fan_size[v]; }

    // Quadric and area-weighted normal of a vertex, summed over its fan in triangle order.
    void initialiseVertex(uint32_t v)
    {
        Quadric sum{};
        Vec3 normal{0, 0, 0};
        for (const uint32_t* f = fanBegin(v); f != fanEnd(v); ++f) {
            const auto& t = m_triangles[*f];
            const Vec3 p0 = position(t[0]);
            Vec3 n = cross(sub(position(t[1]), p0), sub(position(t[2]), p0));
            const double length = std::sqrt(dot(n, n));
            if (!(length > 0.0)) continue;
            for (int k = 0; k < 3; ++k) normal[k] += n[k];  // area-weighted: n is not yet unit
            const double inverse = 1.0 / length;
            for (double& c : n) c *= inverse;
            sum.addPlane(n, -dot(n, p0));
        }
        m_quadrics[v] = sum;
        m_normals[v] = toFloat(normal);
    }

    Vec3 position(uint32_t v) const { return toDouble(m_positions[v]); }

    // Every edge once (from the triangle that runs it from the lower index up), costed in fixed blocks of
    // triangles on all cores and counting-sorted by bucket, blocks in order: the same for any thread count.
    void costAllEdges(const Progress& progress)
    {
        constexpr int64_t kBlock = 8192;
        constexpr uint16_t kOver = UINT16_MAX;  // over the error bound: never collapsed
        static_assert(kBuckets < kOver);
        const auto count = static_cast<int64_t>(m_triangles.size());
        const auto blocks = static_cast<size_t>((count + kBlock - 1) / kBlock);
        const auto forEachOwnedEdge = [&](size_t block, auto&& body) {
            for (int64_t t = int64_t(block) * kBlock; t < std::min(count, int64_t(block + 1) * kBlock); ++t) {
                const auto& tri = m_triangles[size_t(t)];
                for (int k = 0; k < 3; ++k)
                    if (tri[k] < tri[(k + 1) % 3]) body(tri[k], tri[(k + 1) % 3]);
            }
        };
        std::vector<size_t> first_edge(blocks + 1, 0);
        parallelFor(int64_t(blocks), [&](int64_t first, int64_t last) {
            for (auto block = size_t(first); block < size_t(last); ++block) {
                size_t owned = 0;
                forEachOwnedEdge(block, [&](uint32_t, uint32_t) { ++owned; });
                first_edge[block + 1] = owned;
            }
        }, 1);
        std::partial_sum(first_edge.begin(), first_edge.end(), first_edge.begin());
        FillLaterVector<uint16_t> bucket(first_edge.back());
        std::vector<size_t> start(blocks * kBuckets, 0);  // entries of each bucket in each block, then where they go
        parallelFor(int64_t(blocks), [&](int64_t first, int64_t last) {
            for (auto block = size_t(first); block < size_t(last); ++block) {
                if (progress.cancelled()) return;  // the caller's report throws
                size_t edge = first_edge[block];
                forEachOwnedEdge(block, [&](uint32_t a, uint32_t b) {
                    Candidate c{};
                    const uint16_t key = cost(a, b, c) ? static_cast<uint16_t>(bucketOf(c.order)) : kOver;
                    bucket[edge++] = key;
                    if (key != kOver) ++start[block * kBuckets + key];
                });
            }
        }, 1);
        progress.report(kStage, 0.0);
        m_bucket_begin.assign(kBuckets + 1, 0);
        size_t total = 0;
        for (size_t key = 0; key < kBuckets; ++key) {
            m_bucket_begin[key] = total;
            for (size_t block = 0; block < blocks; ++block) {
                const size_t n = start[block * kBuckets + key];
                start[block * kBuckets + key] = total;
                total += n;
            }
        }
        m_bucket_begin[kBuckets] = total;
        m_costed.resize(total);
        parallelFor(int64_t(blocks), [&](int64_t first, int64_t last) {
            for (auto block = size_t(first); block < size_t(last); ++block) {
                size_t edge = first_edge[block];
                forEachOwnedEdge(block, [&](uint32_t a, uint32_t b) {
                    const uint16_t key = bucket[edge++];
                    if (key != kOver) m_costed[start[block * kBuckets + key]++] = {a, b};
                });
            }
        }, 1);
    }

    bool cost(uint32_t a, uint32_t b, Candidate& candidate) const
    {
        Quadric q = m_quadrics[a];
        q.add(m_quadrics[b]);
        const Vec3 pa = position(a);
        const Vec3 pb = position(b);
        const Vec3 mid = lerp(pa, pb, 0.5);
        const double edge2 = dot(sub(pb, pa), sub(pb, pa));
        Vec3 best{};
        double best_cost = 0.0;
        // The minimiser counts only when it lies near the edge: far away means an ill-posed, nearly flat quadric.
        // Then the cheapest of the midpoint and the ends.
        if (q.minimiser(best) && dot(sub(best, mid), sub(best, mid)) <= edge2) {
            best_cost = q.evaluate(best);
        } else {
            best = mid;
            best_cost = q.evaluate(mid);
            for (const Vec3* end : {&pa, &pb}) {
                const double c = q.evaluate(*end);
                if (c < best_cost) best = *end, best_cost = c;
            }
        }
        best_cost = std::max(0.0, best_cost);
        if (!(best_cost <= m_max_cost)) return false;
        // Where the vertex will be kept (float32, as written), so that the checks see the collapse as it will be.
        candidate = {best_cost, toDouble(toFloat(best)), best_cost + kLengthWeight * edge2};
        return true;
    }

    // A fresh stamp for m_seen (marks the vertices of one ring without clearing the array).
    uint32_t nextSeenStamp()
    {
        if (++m_seen_stamp == 0) {
            std::fill(m_seen.begin(), m_seen.end(), 0);
            m_seen_stamp = 1;
        }
        return m_seen_stamp;
    }

    // The link condition: the common neighbours of a and b are exactly the two vertices opposite the edge, and
    // the edge between those two is not in both links (a tetrahedron would fold flat).
    bool linkConditionHolds(uint32_t a, uint32_t b)
    {
        std::array<uint32_t, 2> opposite{};
        int shared = 0;
        for (const uint32_t* f = fanBegin(b); f != fanEnd(b); ++f) {
            const auto& t = m_triangles[*f];
            if (!hasVertex(t, a)) continue;
            if (shared == 2) return false;
            opposite[shared++] = t[0] != a && t[0] != b ? t[0] : t[1] != a && t[1] != b ? t[1] : t[2];
        }
        if (shared != 2 || opposite[0] == opposite[1]) return false;
        const uint32_t stamp = nextSeenStamp();
        for (const uint32_t* f = fanBegin(a); f != fanEnd(a); ++f)
            for (const uint32_t v : m_triangles[*f]) m_seen[v] = stamp;
        for (const uint32_t* f = fanBegin(b); f != fanEnd(b); ++f)
            for (const uint32_t v : m_triangles[*f]) {
                if (v == b || v == a || v == opposite[0] || v == opposite[1]) continue;
                if (m_seen[v] == stamp) return false;
            }
        const auto hasTriangleWith = [&](uint32_t centre, uint32_t x, uint32_t y) {
            for (const uint32_t* f = fanBegin(centre); f != fanEnd(centre); ++f)
                if (hasVertex(m_triangles[*f], x) && hasVertex(m_triangles[*f], y)) return true;
            return false;
        };
        return !(hasTriangleWith(a, opposite[0], opposite[1]) && hasTriangleWith(b, opposite[0], opposite[1]));
    }

    // No surviving triangle around a or b may flip, degenerate or turn into a sliver when both move to p.
    bool shapesHold(uint32_t a, uint32_t b, const Vec3& p) const
    {
        const Vec3 merged{double(m_normals[a][0]) + m_normals[b][0], double(m_normals[a][1]) + m_normals[b][1],
                          double(m_normals[a][2]) + m_normals[b][2]};
        for (const uint32_t centre : {a, b}) {
            for (const uint32_t* f = fanBegin(centre); f != fanEnd(centre); ++f) {
                const auto& t = m_triangles[*f];
                if (hasVertex(t, a) && hasVertex(t, b)) continue;  // removed by the collapse
                std::array<Vec3, 3> before{}, after{};
                for (int k = 0; k < 3; ++k) {
                    before[k] = position(t[k]);
                    after[k] = t[k] == centre ? p : before[k];
                }
                const Vec3 n0 = cross(sub(before[1], before[0]), sub(before[2], before[0]));
                const Vec3 n1 = cross(sub(after[1], after[0]), sub(after[2], after[0]));
                double area0 = 0.0, area1 = 0.0;
                const double q1 = quality(after[0], after[1], after[2], area1);
                if (!(area1 > 0.0)) return false;
                if (q1 < kMinQuality && q1 < quality(before[0], before[1], before[2], area0)) return false;
                area0 = std::sqrt(dot(n0, n0));
                if (dot(n0, n1) <= kMinNormalCosine * area0 * area1) return false;
                // Small turns add up over many collapses: each corner's original surface normal (summed over
                // every input vertex merged into it) must still see the triangle's front, at the same angle.
                for (int k = 0; k < 3; ++k) {
                    const Vec3 original = t[k] == centre ? merged : toDouble(m_normals[t[k]]);
                    if (!(dot(n1, original) > kMinNormalCosine * area1 * std::sqrt(dot(original, original)))) return false;
                }
            }
        }
        return true;
    }

    void tryCollapse(uint32_t a, uint32_t b)
    {
        Candidate c{};
        const bool ok = m_fan_size[a] + m_fan_size[b] <= kMaxFan + 4 && linkConditionHolds(a, b) && cost(a, b, c) &&
                        shapesHold(a, b, c.position);
        if (!ok) {
            m_blocked[a] = m_blocked[b] = 1;  // worth another try once something around them changes
            return;
        }
        collapse(a, b, c);
        recostAround(a);
    }

    // Room for `count` more pool entries; when there is none, the live slices move to a fresh pool, in vertex order.
    void reservePool(size_t count)
    {
        if (m_pool.size() + count <= m_pool.capacity()) return;
        size_t live = 0;
        for (size_t v = 0; v < m_fan_size.size(); ++v) live += m_fan_size[v];
        FillLaterVector<uint32_t> pool;
        pool.reserve(live + live / 2 + count);
        for (size_t v = 0; v < m_fan_size.size(); ++v) {
            const uint32_t begin = m_fan_begin[v];
            m_fan_begin[v] = static_cast<uint32_t>(pool.size());
            pool.insert(pool.end(), m_pool.begin() + begin, m_pool.begin() + begin + m_fan_size[v]);
        }
        m_pool = std::move(pool);
    }

    void removeFromFan(uint32_t v, uint32_t triangle)
    {
        uint32_t* fan = m_pool.data() + m_fan_begin[v];
        uint32_t* last = fan + m_fan_size[v] - 1;
        uint32_t* it = std::find(fan, last + 1, triangle);
        assert(it != last + 1);
        *it = *last;
        --m_fan_size[v];
    }

    // b merges into a at the candidate's position: the two triangles on the edge go, b's others turn to a.
    void collapse(uint32_t a, uint32_t b, const Candidate& c)
    {
        reservePool(size_t(m_fan_size[a]) + m_fan_size[b]);
        const auto start = static_cast<uint32_t>(m_pool.size());
        for (uint32_t i = 0; i < m_fan_size[a]; ++i) {
            const uint32_t t = m_pool[m_fan_begin[a] + i];
            if (!hasVertex(m_triangles[t], b)) m_pool.push_back(t);
        }
        for (uint32_t i = 0; i < m_fan_size[b]; ++i) {
            const uint32_t t = m_pool[m_fan_begin[b] + i];
            auto& tri = m_triangles[t];
            if (hasVertex(tri, a)) {
                m_alive[t] = 0;
                --m_alive_count;
                for (const uint32_t v : tri)
                    if (v != a && v != b) removeFromFan(v, t);
            } else {
                for (uint32_t& v : tri)
                    if (v == b) v = a;
                m_pool.push_back(t);
            }
        }
        m_fan_begin[a] = start;
        m_fan_size[a] = static_cast<uint32_t>(m_pool.size()) - start;
        m_fan_size[b] = 0;
        m_positions[a] = toFloat(c.position);
        m_quadrics[a].add(m_quadrics[b]);
        for (int k = 0; k < 3; ++k) m_normals[a][k] += m_normals[b][k];
        m_worst_cost = std::max(m_worst_cost, c.cost);
        ++m_time;
        m_changed_at[b] = UINT32_MAX;  // gone: every entry with it is stale
    }

    // Ring of v: each neighbour once, in fan order.
    void collectRing(uint32_t v, std::vector<uint32_t>& ring)
    {
        ring.clear();
        const uint32_t stamp = nextSeenStamp();
        m_seen[v] = stamp;
        for (const uint32_t* f = fanBegin(v); f != fanEnd(v); ++f)
            for (const uint32_t u : m_triangles[*f])
                if (m_seen[u] != stamp) {
                    m_seen[u] = stamp;
                    ring.push_back(u);
                }
    }

    void pushEdge(uint32_t u, uint32_t v)
    {
        const uint32_t a = std::min(u, v), b = std::max(u, v);
        Candidate c{};
        if (!cost(a, b, c)) return;
        m_later.push(std::max<size_t>(bucketOf(c.order), m_current), {a, b, m_time});
    }

    // The merged vertex's edges get new costs; so do those of neighbours whose collapse was refused before (the
    // collapse may have changed what refused it). Each re-costed vertex's older entries turn stale.
    void recostAround(uint32_t a)
    {
        m_changed_at[a] = m_time;
        m_blocked[a] = 0;
        collectRing(a, m_ring);
        for (const uint32_t v : m_ring) pushEdge(a, v);
        m_retry.clear();
        for (const uint32_t v : m_ring)
            if (m_blocked[v]) m_retry.push_back(v);
        for (const uint32_t v : m_retry) {
            m_blocked[v] = 0;
            m_changed_at[v] = m_time;
            collectRing(v, m_ring);
            for (const uint32_t u : m_ring)
                if (m_changed_at[u] != m_time) pushEdge(v, u);  // else a or an earlier retry pushed the edge
        }
    }

    // Positions and normals in float32, as the mesh holds them (the arithmetic is in double): 15 MB less at 1.26 M
    // triangles. Quadrics in float32 about each vertex (26 MB less again) cost ~10 % more time and were not kept.
    FillLaterVector<Point> m_positions;
    FillLaterVector<Quadric> m_quadrics;
    FillLaterVector<Point> m_normals;  ///< sum of the original area-weighted normals of the vertices merged into each
    FillLaterVector<std::array<uint32_t, 3>> m_triangles;
    LargeVector<uint8_t> m_alive;
    int64_t m_alive_count;
    double m_max_cost;
    double m_worst_cost = 0.0;
    FillLaterVector<uint32_t> m_fan_begin;
    LargeVector<uint32_t> m_fan_size;
    FillLaterVector<uint32_t> m_pool;
    FillLaterVector<std::array<uint32_t, 2>> m_costed;  ///< the set-up's edges by bucket (costed at time 0)
    std::vector<size_t> m_bucket_begin;  ///< bucket k's set-up entries: m_costed[m_bucket_begin[k] .. [k + 1])
    LaterEntries m_later;                ///< re-costed
    size_t m_current = 0;                ///< the bucket being walked
    LargeVector<uint32_t> m_changed_at;  ///< collapse count when the vertex's edges were last costed; max once gone
    LargeVector<uint8_t> m_blocked;      ///< a collapse of one of its edges was refused since it was last costed
    LargeVector<uint32_t> m_seen;        ///< ring marks (m_seen_stamp)
    uint32_t m_seen_stamp = 0;
    std::vector<uint32_t> m_ring, m_retry;
    uint32_t m_time = 0;
    int64_t m_start = 0;
};

// Drops vertices no triangle uses, keeping the order of the rest.
TriangleMesh compact(const LargeVector<std::array<float, 3>>& vertices, const std::vector<unsigned int>& indices)
{
    TriangleMesh out;
    std::vector<uint32_t> remap(vertices.size(), UINT32_MAX);
    for (const unsigned int v : indices) remap[v] = 0;
    for (size_t v = 0; v < vertices.size(); ++v) {
        if (remap[v] == UINT32_MAX) continue;
        remap[v] = static_cast<uint32_t>(out.vertices.size());
        out.vertices.push_back(vertices[v]);
    }
    out.triangles.resize(indices.size() / 3);
    for (size_t t = 0; t < out.triangles.size(); ++t)
        for (size_t k = 0; k < 3; ++k) out.triangles[t][k] = remap[indices[3 * t + k]];
    return out;
}

Vec3 toVec(const std::array<float, 3>& p) { return {p[0], p[1], p[2]}; }

// True when every triangle faces the same way as the original surface at each of its corners (meshoptimizer
// keeps vertex positions, so the original area-weighted vertex normal is the surface normal there).
bool facesAgreeWithOriginal(const TriangleMesh& original, const std::vector<unsigned int>& indices)
{
    std::vector<Vec3> normals(original.vertices.size(), Vec3{0, 0, 0});
    for (const auto& t : original.triangles) {
        const Vec3 n = cross(sub(toVec(original.vertices[t[1]]), toVec(original.vertices[t[0]])),
                             sub(toVec(original.vertices[t[2]]), toVec(original.vertices[t[0]])));
        for (const uint32_t v : t)
            for (int k = 0; k < 3; ++k) normals[v][k] += n[k];
    }
    for (size_t t = 0; t + 2 < indices.size(); t += 3) {
        const Vec3 p0 = toVec(original.vertices[indices[t]]);
        const Vec3 n = cross(sub(toVec(original.vertices[indices[t + 1]]), p0), sub(toVec(original.vertices[indices[t + 2]]), p0));
        for (size_t k = 0; k < 3; ++k)
            if (!(dot(n, normals[indices[t + k]]) > 0.0)) return false;
    }
    return true;
}

TriangleMesh decimateWithMeshoptimizer(const TriangleMesh& mesh, const DecimationOptions& options,
                                       DecimationReport& report, const Progress& progress)
{
    progress.report(kStage, 0.0);
    std::vector<unsigned int> indices(mesh.triangles.size() * 3);
    for (size_t t = 0; t < mesh.triangles.size(); ++t)
        for (size_t k = 0; k < 3; ++k) indices[3 * t + k] = mesh.triangles[t][k];
    const float* positions = mesh.vertices.front().data();
    const float scale = meshopt_simplifyScale(positions, mesh.vertices.size(), sizeof(mesh.vertices[0]));
    std::vector<unsigned int> simplified(indices.size());
    float relative_error = 0.0f;
    const size_t count = meshopt_simplify(simplified.data(), indices.data(), indices.size(), positions,
                                          mesh.vertices.size(), sizeof(mesh.vertices[0]),
                                          static_cast<size_t>(options.target_triangles) * 3,
                                          static_cast<float>(kMeshoptimizerMargin * options.max_error / scale), 0, &relative_error);
    simplified.resize(count);
    progress.report(kStage, 0.8);
    TriangleMesh out = compact(mesh.vertices, simplified);
    report.error_estimate = static_cast<double>(relative_error) * scale;
    const MeshCheck check = checkMesh(out);
    std::string problem;
    if (!check.printable()) problem = check.problems();
    else if (!facesAgreeWithOriginal(mesh, simplified)) problem = "a triangle turned against the original surface";
    progress.report(kStage, 1.0);
    if (!problem.empty()) {
        report.output_triangles = report.input_triangles;
        report.error_estimate = 0.0;
        report.reason = "meshoptimizer's result failed the safety check (" + problem + "); the mesh was kept as it was";
        return mesh;
    }
    report.output_triangles = static_cast<int64_t>(out.triangles.size());
    report.check = check;
    return out;
}

}  // namespace

const char* decimationMethodName(DecimationMethod method)
{
    return method == DecimationMethod::Quadric ? "quadric" : "meshoptimizer";
}

TriangleMesh decimateMesh(const TriangleMesh& mesh, const DecimationOptions& options, DecimationReport& report,
                          const Progress& progress)
{
    assert(options.target_triangles >= 4 && options.max_error > 0.0);
    report = {};
    report.input_triangles = static_cast<int64_t>(mesh.triangles.size());
    report.output_triangles = report.input_triangles;
    if (report.input_triangles <= options.target_triangles) {
        report.target_reached = true;
        return mesh;
    }
    TriangleMesh out;
    if (options.method == DecimationMethod::Meshoptimizer) {
        out = decimateWithMeshoptimizer(mesh, options, report, progress);
    } else {
        {  // the collapser is gone before the check: the check's memory takes its place
            QuadricCollapser collapser(mesh, options.max_error, progress);
            collapser.run(options.target_triangles, progress);
            report.output_triangles = collapser.aliveCount();
            report.error_estimate = std::sqrt(collapser.worstCost());
            out = collapser.takeResult();
        }
        progress.report(kStage, 1.0);
        // The invariants keep the mesh printable; this guard keeps a bug from ever costing the user the print.
        const MeshCheck check = checkMesh(out);
        if (!check.printable()) {
            report.output_triangles = report.input_triangles;
            report.error_estimate = 0.0;
            report.reason = "decimation broke the mesh (" + check.problems() + "); the mesh was kept as it was";
            return mesh;
        }
        report.check = check;
    }
    report.target_reached = report.output_triangles <= options.target_triangles;
    if (!report.target_reached && report.reason.empty()) {
        char bound[32];
        std::snprintf(bound, sizeof bound, "%.3g", options.max_error);
        report.reason = std::string("the error bound of ") + bound + " stops simplification at " +
                        std::to_string(report.output_triangles) + " triangles";
    }
    return out;
}

}  // namespace fp
