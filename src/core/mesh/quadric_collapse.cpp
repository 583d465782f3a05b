#include "core/mesh/quadric_collapse.h"

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <cstring>
#include <memory>
#include <mutex>
#include <numeric>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "core/huge_page_allocator.h"
#include "core/parallel_for.h"
#include "core/mesh/vec3.h"

namespace fp {
namespace {

Vec3 lerp(const Vec3& a, const Vec3& b, double t)
{
    return {a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]), a[2] + t * (b[2] - a[2])};
}

constexpr Stage kStage = Stage::Decimate;
// A new triangle may turn by at most this (cosine of ~78°) against itself before the collapse.
constexpr double kMinNormalCosine = 0.2;
// A new triangle below this quality (4√3·area / Σ edge², 1 for equilateral) is refused unless it improved.
constexpr double kMinQuality = 0.1;
// A collapse is refused when the merged vertex would have more triangles than this (keeps every fan short).
constexpr uint32_t kMaxFan = 40;
static_assert(kMaxFan + 4 <= kMaxCollapseValence, "a merged fan fits m_fan_size");

// Sum of squared distances to a set of planes n·y + d = 0 (|n| = 1), y measured from the point the quadric is kept
// about: the upper triangle of the 4×4 matrix (A, b, c in yᵀAy + 2bᵀy + c).
struct Quadric {
    std::array<double, 10> q;  // xx xy xz xd yy yz yd zz zd dd; Quadric{} is zero

    /// A plane through the point the quadric is kept about (d = 0).
    void addPlaneThroughOrigin(const Vec3& n)
    {
        size_t k = 0;
        for (int i = 0; i < 3; ++i) {
            for (int j = i; j < 3; ++j) q[k++] += n[i] * n[j];
            ++k;  // the d column stays as it is
        }
    }
    void add(const Quadric& other)
    {
        for (size_t k = 0; k < q.size(); ++k) q[k] += other.q[k];
    }
    /// The same quadric kept about a point `delta` further on (y = y' + delta): A stays, b' = b + A·delta,
    /// c' = c + 2 b·delta + deltaᵀA·delta.
    Quadric movedBy(const Vec3& delta) const
    {
        const double ax = q[0] * delta[0] + q[1] * delta[1] + q[2] * delta[2];
        const double ay = q[1] * delta[0] + q[4] * delta[1] + q[5] * delta[2];
        const double az = q[2] * delta[0] + q[5] * delta[1] + q[7] * delta[2];
        Quadric out = *this;
        out.q[3] += ax;
        out.q[6] += ay;
        out.q[8] += az;
        out.q[9] += 2.0 * (q[3] * delta[0] + q[6] * delta[1] + q[8] * delta[2]) +
                    (ax * delta[0] + ay * delta[1] + az * delta[2]);
        return out;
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

// A vertex's quadric as kept between collapses: float32, about the vertex's own position. Measured from there, the
// entries are sums of products of unit normals and of the small offsets of planes nearby, which float32 holds to
// ~1e-7 of their size, and the 3×3 solve and the costs stay in double: half the memory of the double quadric.
// Every vertex keeps its 3×3 part A here; b and c are 0 until it is merged into (the set-up's planes pass through
// the vertex), and then live in front of its fan (see QuadricCollapser::quadricOf()): 24 bytes a vertex instead of
// 40, 10 MB less on the 300³ phantom's 631 k vertices, for 16 bytes per collapse.
struct StoredQuadric {
    static constexpr std::array<size_t, 6> kA{0, 1, 2, 4, 5, 7};  // xx xy xz yy yz zz in Quadric::q
    static constexpr std::array<size_t, 4> kBC{3, 6, 8, 9};       // xd yd zd dd
    std::array<float, 6> a;

    static StoredQuadric of(const Quadric& quadric)
    {
        StoredQuadric out{};
        for (size_t k = 0; k < kA.size(); ++k) out.a[k] = static_cast<float>(quadric.q[kA[k]]);
        return out;
    }
};

using Point = std::array<float, 3>;
Vec3 toDouble(const Point& p) { return {p[0], p[1], p[2]}; }
Point toFloat(const Vec3& p) { return {static_cast<float>(p[0]), static_cast<float>(p[1]), static_cast<float>(p[2])}; }

// An edge to try: stale once either end changed after it was costed.
struct EdgeEntry {
    uint32_t a, b;  // a < b; b collapses into a
    uint32_t time;  // collapses done when it was costed
};

// An edge waiting in a cost bucket, as a corner of a triangle that ran along it when it was costed (3 · triangle + k:
// from corner k to the next) and that time. Until a collapse changes that triangle the corner gives the same ends;
// once one has, it gives an end that collapse merged into (costed later) or one it removed, so the entry is
// stale either way. 8 bytes where both ends and the time took 12: 785 k of them wait at the end of the 300³
// phantom's partition walks.
struct WaitingEdge {
    uint32_t corner;
    uint32_t time;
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
// into fresh memory (per-bucket vectors did, ~40 MB of first-touch page faults on the 300³ phantom). What one
// walk leaves waiting goes on to another by moving its chunks (append()), not by copying the entries.
class LaterEntries {
public:
    void push(size_t bucket, const WaitingEdge& entry)
    {
        Bucket& b = m_buckets[bucket];
        if (b.empty() || b.back().count == kChunk) b.push_back({freshChunk(), 0});
        Filled& last = b.back();
        last.chunk->entries[last.count++] = entry;
    }

    /// Visits the bucket's entries in order, also those that visit() pushes to it, while more() holds; then
    /// empties the bucket.
    template <typename Visit, typename More>
    void walk(size_t bucket, Visit&& visit, More&& more)
    {
        Bucket& b = m_buckets[bucket];
        for (size_t c = 0; c < b.size() && more(); ++c)
            for (uint32_t i = 0; i < b[c].count && more(); ++i) visit(WaitingEdge(b[c].chunk->entries[i]));
        for (const Filled& filled : b) m_free.push_back(filled.chunk);
        b = Bucket{};
    }

    /// The first bucket with an entry waiting (kBuckets if none).
    size_t firstWaiting() const
    {
        for (size_t k = 0; k < m_buckets.size(); ++k)
            if (!m_buckets[k].empty()) return k;
        return m_buckets.size();
    }

    /// Puts every entry waiting in `other` after this one's, bucket by bucket, in its order; `other` is left empty.
    void append(LaterEntries&& other)
    {
        for (size_t k = 0; k < m_buckets.size(); ++k) {
            m_buckets[k].insert(m_buckets[k].end(), other.m_buckets[k].begin(), other.m_buckets[k].end());
            other.m_buckets[k] = Bucket{};
        }
        for (auto& chunk : other.m_all) m_all.push_back(std::move(chunk));
        m_free.insert(m_free.end(), other.m_free.begin(), other.m_free.end());
        other.m_all.clear();
        other.m_free.clear();
    }

private:
    static constexpr uint32_t kChunk = 4096;
    struct Chunk {
        std::array<WaitingEdge, kChunk> entries;
    };
    struct Filled {
        Chunk* chunk;
        uint32_t count;  ///< entries in use (full, but for the last of a walk's own and those handed over)
    };
    using Bucket = std::vector<Filled>;

    Chunk* freshChunk()
    {
        if (m_free.empty()) {
            m_all.push_back(std::make_unique_for_overwrite<Chunk>());  // written before read
            makeResident(m_all.back().get(), sizeof(Chunk));                // 8 pages in one call, not 8 faults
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

// A neighbour in a ring, with a corner along the edge to it (a WaitingEdge's).
struct RingVertex {
    uint32_t vertex;
    uint32_t corner;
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

// Where v is in t (t holds it).
uint32_t slotOf(const std::array<uint32_t, 3>& t, uint32_t v) { return t[0] == v ? 0 : t[1] == v ? 1 : 2; }

// The corner of triangle f along the edge from v (at its corner k) to its corner j != k, as a WaitingEdge names
// it: the corner at v runs to the vertex after it; the one before v runs from there to v.
uint32_t cornerAlong(uint32_t f, uint32_t k, uint32_t j) { return 3 * f + (j == (k + 1) % 3 ? k : j); }

// Compaction on all cores in fixed blocks: blockStarts() counts the kept items of each block and returns where each
// block's go (the total last); forEachBlock() visits each block's items in order with its running output index.
constexpr size_t kCompactBlock = size_t{1} << 16;

template <typename Keep>
std::vector<uint32_t> blockStarts(size_t count, Keep&& keep)
{
    std::vector<uint32_t> starts((count + kCompactBlock - 1) / kCompactBlock + 1, 0);
    parallelFor(static_cast<int64_t>(starts.size() - 1), [&](int64_t first, int64_t last) {
        for (auto b = static_cast<size_t>(first); b < static_cast<size_t>(last); ++b) {
            uint32_t kept = 0;
            for (size_t i = b * kCompactBlock; i < std::min(count, (b + 1) * kCompactBlock); ++i) kept += keep(i) ? 1 : 0;
            starts[b + 1] = kept;
        }
    }, 1);
    std::partial_sum(starts.begin(), starts.end(), starts.begin());
    return starts;
}

template <typename Visit>
void forEachBlock(const std::vector<uint32_t>& starts, size_t count, Visit&& visit)
{
    parallelFor(static_cast<int64_t>(starts.size() - 1), [&](int64_t first, int64_t last) {
        for (auto b = static_cast<size_t>(first); b < static_cast<size_t>(last); ++b) {
            uint32_t next = starts[b];
            for (size_t i = b * kCompactBlock; i < std::min(count, (b + 1) * kCompactBlock); ++i) visit(i, next);
        }
    }, 1);
}

// The quadric edge collapse on a welded closed manifold (Garland & Heckbert 1997), in one order of cost buckets.
// Set-up on all cores: vertex → triangle fans (flat, one slice per vertex), quadrics, and the cost of every edge,
// counting-sorted into its bucket. Then walks go through the buckets from the cheapest: each entry that is not
// stale is checked against the current fans and collapsed, and the merged vertex's edges are re-costed into
// their buckets (the current one at the cheapest).
//
// A large mesh is first walked in parallel: its vertices are split into a fixed number of index ranges
// (partitions; a surface from marching tetrahedra numbers its vertices layer by layer, so these are slabs), and
// each partition is walked on its own, on any core, up to its share of the collapses. A partition collapses only
// edges whose ends are at least three edges away from every other partition (the vertices nearer are frozen), so
// everything a collapse reads or writes (the two fans, their rings, the rings' fans and marks) belongs to that
// partition, and no collapse changes what another partition sees: each partition's result is the same whichever
// thread ran it and when. A merged vertex gains only the neighbours of the two it merges, so no collapse brings an
// unfrozen vertex next to a frozen one of the first two levels. Then one serial walk finishes on the whole mesh
// (edges at the frozen bands included) until the target is reached, or goes all the way on a small mesh.
class QuadricCollapser {
public:
    QuadricCollapser(TriangleMesh& mesh, double max_error, const Progress& progress, VertexRings rings)
        : m_positions(mesh.vertices), m_quadrics(mesh.vertices.size()), m_normals(mesh.vertices.size()),
          m_triangles(mesh.triangles),
          m_alive_count(static_cast<int64_t>(mesh.triangles.size())), m_max_cost(max_error * max_error),
          m_changed_at(residentVector<uint32_t>(mesh.vertices.size(), 0)),
          m_flags(residentVector<uint8_t>(mesh.vertices.size(), 0)),
          m_fan_pool(residentVector<uint8_t>(mesh.vertices.size(), 0))
    {
        const auto vertex_count = static_cast<int64_t>(mesh.vertices.size());
        buildFans(mesh, std::move(rings));
        progress.report(kStage, 0.0);
        parallelFor(vertex_count, [&](int64_t first, int64_t last) {
            PlaneCache planes;
            for (int64_t v = first; v < last; ++v) {
                if ((v & 0xFFFF) == 0 && progress.cancelled()) return;  // the report below throws
                initialiseVertex(static_cast<uint32_t>(v), planes);
            }
        }, 1024);
        progress.report(kStage, 0.0);
        m_partitions = static_cast<uint32_t>(std::clamp<size_t>(m_positions.size() / kVerticesPerPartition, 1, kMaxPartitions));
        m_groups = m_partitions > 1 ? m_partitions + 1 : 1;
        if (m_partitions > 1) markFrozen();
        costAllEdges(progress);
        m_partition = LargeVector<uint8_t>();
        progress.report(kStage, 0.0);
    }

    void run(int64_t target, const Progress& progress)
    {
        // The walks grow their pools, logs and waiting edges from operator new at the stage's peak: freed large
        // blocks kept for reuse (see LargeBlockReuse) would add to it (3.6 MB on the 300³ phantom).
        LargeBlockReuse::giveBackKept();
        m_start = m_alive_count;
        m_logs.assign(m_partitions > 1 ? m_partitions + 1 : 1, CollapseLog{});
        Walk serial;
        serial.log = &m_logs.back();
        serial.pool = kSerialPool;
        size_t refill_at = kBuckets;  // where the serial walk needs the edges the partitions left waiting
        if (m_partitions > 1 && m_alive_count > target) {
            walkPartitions(m_alive_count - target, progress);
            m_partitions_walked = static_cast<int>(m_partitions);
            for (Walk& walk : m_walks) {
                m_alive_count -= walk.removed;
                m_worst_cost = std::max(m_worst_cost, walk.worst_cost);
                serial.time = std::max(serial.time, walk.time);
                refill_at = std::min(refill_at, walk.left_from);
                // The edges at the frozen bands the partitions re-costed go to the serial walk, partition by
                // partition.
                for (const auto& [bucket, e] : walk.deferred) serial.later.push(bucket, e);
            }
            m_partitions_time = serial.time;
            m_walks.clear();
            progress.report(kStage, doneFraction(target));  // throws if a walk stopped because the user cancelled
        }
        const int64_t alive_before = m_alive_count;
        reserveLog(*serial.log, alive_before - target);
        // Room for its merged fans (~5 entries per triangle removed, and a header per two) before the first compaction.
        pool(kSerialPool).reserve(7 * static_cast<size_t>(std::max<int64_t>(0, alive_before - target)) + 4096);
        uint32_t visited = 0;
        const auto visit = [&](const EdgeEntry& e, const WaitingEdge* waiting) {
            if ((++visited & 0xFFF) == 0) {
                m_alive_count = alive_before - serial.removed;
                progress.report(kStage, doneFraction(target));
            }
            tryEntry(serial, e, waiting);
        };
        const auto more = [&] { return alive_before - serial.removed > target && alive_before - serial.removed > 4; };
        for (serial.current = 0; serial.current < kBuckets && more(); ++serial.current) {
            if (serial.current == refill_at) recostPartitionEdges(serial, progress, doneFraction(target));
            for (size_t g = 0; g < m_groups; ++g) {  // the bucket's set-up edges, group by group
                const size_t key = g * kBuckets + serial.current;
                for (size_t i = m_bucket_begin[key]; i < m_bucket_begin[key + 1] && more(); ++i)
                    visit(setUpEntry(i), nullptr);
            }
            serial.later.walk(serial.current, [&](const WaitingEdge& w) { visit(edgeOf(w), &w); }, more);
        }
        m_alive_count = alive_before - serial.removed;
        m_worst_cost = std::max(m_worst_cost, serial.worst_cost);
    }

    int64_t aliveCount() const { return m_alive_count; }
    int partitionsWalked() const { return m_partitions_walked; }
    int64_t recostedEdges() const { return m_recosted_edges; }
    double doneFraction(int64_t target) const
    {
        const double done = double(m_start - m_alive_count) / double(std::max<int64_t>(1, m_start - target));
        return std::min(1.0, std::max(m_reported, done));  // never below what a partition walk reported
    }
    double worstCost() const { return m_worst_cost; }
    std::vector<CollapseLog> takeLogs() { return std::move(m_logs); }

    /// The decimated mesh, unused vertices dropped, order kept. Frees the collapse's own arrays first, so the
    /// result takes their place rather than adding to the stage's peak; the collapser is spent afterwards.
    TriangleMesh takeResult()
    {
        // Assigned empty vectors, not `= {}` (that keeps the capacity): freed before the result is allocated.
        m_quadrics = LargeVector<StoredQuadric>();
        m_normals = LargeVector<Point>();
        m_pools.clear();
        m_fan_begin = LargeVector<uint32_t>();
        m_fan_pool = LargeVector<uint8_t>();
        m_costed = LargeVector<uint32_t>();
        m_flags = LargeVector<uint8_t>();
        // A vertex is kept when its fan still holds a triangle; m_changed_at becomes the map from old to new
        // indices. Counted per fixed block, offsets in block order, filled on all cores: the same for any threads.
        LargeVector<uint32_t>& remap = m_changed_at;
        const auto vertex_blocks = blockStarts(m_fan_size.size(), [&](size_t v) { return m_fan_size[v] > 0; });
        TriangleMesh out;
        out.vertices.resize(vertex_blocks.back());
        forEachBlock(vertex_blocks, m_fan_size.size(), [&](size_t v, uint32_t& next) {
            if (m_fan_size[v] == 0) return;
            remap[v] = next;
            out.vertices[next++] = m_positions[v];
        });
        // A removed triangle keeps the vertex merged away, whose fan is empty; every other one is in its vertices'
        // fans (no per-triangle flag needed).
        const auto alive = [&](size_t t) {
            const auto& tri = m_triangles[t];
            return m_fan_size[tri[0]] > 0 && m_fan_size[tri[1]] > 0 && m_fan_size[tri[2]] > 0;
        };
        const auto triangle_blocks = blockStarts(m_triangles.size(), alive);
        assert(triangle_blocks.back() == static_cast<uint64_t>(m_alive_count));
        out.triangles.resize(static_cast<size_t>(m_alive_count));
        forEachBlock(triangle_blocks, m_triangles.size(), [&](size_t t, uint32_t& next) {
            if (!alive(t)) return;
            const auto& tri = m_triangles[t];
            out.triangles[next++] = {remap[tri[0]], remap[tri[1]], remap[tri[2]]};
        });
        return out;
    }

private:
    // A partition holds at least this many vertices; at most kMaxPartitions (fixed, not the thread count, so the
    // result is the same on any machine).
    static constexpr size_t kVerticesPerPartition = 4096;
    static constexpr size_t kMaxPartitions = 8;
    // The pools: 0 the set-up's fans, 1 + p partition p's merged fans, then the serial walk's.
    static constexpr uint8_t kSerialPool = kMaxPartitions + 1;
    // Vertices this many edges or fewer from another partition stay as they are while partitions are walked.
    static constexpr int kFrozenLevels = 3;
    // Partitions collapse edges costing at most this share of the bound's (squared error: half the distance).
    static constexpr double kPartitionCostShare = 0.25;

    // The state of one walk through the buckets.
    struct alignas(64) Walk {
        uint32_t lo = 0, hi = UINT32_MAX;  ///< its vertices (a partition's), or all
        bool partitioned = false;          ///< frozen vertices do not collapse; edges at them are deferred
        int64_t quota = 0;                 ///< a partition's share of the triangles to remove
        uint32_t time = 0;                 ///< collapses done (for m_changed_at), counted from the walks before
        size_t current = 0;                ///< the bucket being walked
        int64_t removed = 0;               ///< triangles removed
        double worst_cost = 0.0;
        uint8_t pool = 0;                  ///< where its merged fans go: m_pools[pool]
        CollapseLog* log = nullptr;        ///< where its collapses are written down (one of m_logs)
        bool cancelled = false;
        LaterEntries later;
        std::vector<std::pair<size_t, WaitingEdge>> deferred;  ///< (bucket, entry) at frozen vertices, for the serial walk
        size_t left_from = kBuckets;  ///< a partition's: the first bucket where it left an edge waiting
        std::vector<RingVertex> ring;
        std::vector<uint32_t> retry;
        ResidentAhead pool_ahead, collapses_ahead, corners_ahead;  ///< of its pool and its log's two arrays
    };

    // Partition p's vertices: [lo, hi) of equal index ranges.
    uint32_t partitionStart(uint32_t p) const
    {
        return static_cast<uint32_t>(uint64_t{m_positions.size()} * p / m_partitions);
    }

    void walkPartitions(int64_t to_remove, const Progress& progress)
    {
        m_walks = std::vector<Walk>(m_partitions);
        for (uint32_t p = 0; p < m_partitions; ++p) {
            Walk& walk = m_walks[p];
            walk.lo = partitionStart(p);
            walk.hi = partitionStart(p + 1);
            walk.partitioned = true;
            walk.quota = to_remove * m_owned[p] / static_cast<int64_t>(m_triangles.size());
            walk.pool = static_cast<uint8_t>(1 + p);
            walk.log = &m_logs[p];
            reserveLog(*walk.log, walk.quota);
            pool(walk.pool).reserve(size_t(m_fan_begin[walk.hi - 1] - m_fan_begin[walk.lo]) + 4096);
        }
        int64_t quotas = 0;
        for (const Walk& walk : m_walks) quotas += walk.quota;
        m_partition_share = double(quotas) / double(std::max<int64_t>(1, to_remove));
        parallelForPieces(m_partitions, [&](int64_t first, int64_t last) {
            for (auto p = static_cast<size_t>(first); p < static_cast<size_t>(last); ++p) walkPartition(m_walks[p], progress);
        }, 1);
    }

    // Room in a log for the collapses that remove `triangles` (two each; a merged vertex's fan turns ~4 corners).
    static void reserveLog(CollapseLog& log, int64_t triangles)
    {
        const auto collapses = static_cast<size_t>(std::max<int64_t>(0, triangles) / 2 + 16);
        log.collapses.reserve(collapses);
        log.corners.reserve(5 * collapses);
    }

    // Levels 0 .. kFrozenLevels - 1 from the other partitions: a vertex with a neighbour in another partition is
    // level 0 (found on all cores, each thread marking its own vertices), a neighbour of a level-k vertex that has
    // no level yet is level k + 1 (from the list of the level before: the bands are a small part of the mesh).
    // Also counts each partition's triangles (those whose first vertex is in it) for the quotas.
    void markFrozen()
    {
        m_partition.resize(m_positions.size());
        parallelFor(m_partitions, [&](int64_t first, int64_t last) {
            for (auto p = static_cast<uint32_t>(first); p < static_cast<uint32_t>(last); ++p)
                std::fill(m_partition.begin() + partitionStart(p), m_partition.begin() + partitionStart(p + 1), uint8_t(p));
        }, 1);
        m_owned.assign(m_partitions, 0);
        std::mutex owned_lock;
        parallelFor(static_cast<int64_t>(m_positions.size()), [&](int64_t first, int64_t last) {
            std::vector<int64_t> owned(m_partitions, 0);
            for (auto v = static_cast<uint32_t>(first); v < static_cast<uint32_t>(last); ++v) {
                bool border = false;
                for (const uint32_t* f = fanBegin(v); f != fanEnd(v); ++f) {
                    const auto& t = m_triangles[*f];
                    owned[m_partition[v]] += t[0] == v;
                    for (const uint32_t u : t) border = border || m_partition[u] != m_partition[v];
                }
                if (border) setFrozenLevel(v, 0);
            }
            const std::lock_guard<std::mutex> lock(owned_lock);  // sums of integers: any order gives the same
            for (uint32_t p = 0; p < m_partitions; ++p) m_owned[p] += owned[p];
        });
        std::vector<uint32_t> level;
        for (uint32_t v = 0; v < m_flags.size(); ++v)
            if (frozen(v)) level.push_back(v);
        for (int next = 1; next < kFrozenLevels; ++next) {
            std::vector<uint32_t> ring;
            for (const uint32_t v : level)
                for (const uint32_t* f = fanBegin(v); f != fanEnd(v); ++f)
                    for (const uint32_t u : m_triangles[*f])
                        if (!frozen(u)) {
                            setFrozenLevel(u, next);
                            ring.push_back(u);
                        }
            level = std::move(ring);
        }
    }

    // A vertex's frozen level is kept in its flags as level + 1 (0: not frozen).
    bool frozen(uint32_t v) const { return (m_flags[v] & kFrozenMask) != 0; }
    void setFrozenLevel(uint32_t v, int level) { m_flags[v] |= static_cast<uint8_t>((level + 1) << kFrozenShift); }

    // One partition's walk, up to its quota: its own edges among the set-up's, and what it re-costs.
    void walkPartition(Walk& walk, const Progress& progress)
    {
        // Partition 0 runs on the calling thread (parallelForPieces()' first piece), so it tells the progress sink how far
        // it is, as a share of its quota (Progress::tell(): report() throws on cancel, which a worker must not).
        const bool reporter = &walk == m_walks.data();
        uint32_t visited = 0;
        const auto visit = [&](const EdgeEntry& e, const WaitingEdge* waiting) {
            if ((++visited & 0xFFF) == 0) {
                if (progress.cancelled()) walk.cancelled = true;
                else if (reporter) {
                    // A share of the partitions' part; a little under, so the serial walk's fractions go on from it.
                    m_reported = 0.9 * m_partition_share * std::min(1.0, double(walk.removed) / double(std::max<int64_t>(1, walk.quota)));
                    progress.tell(kStage, m_reported);
                }
            }
            assert(e.a >= walk.lo && e.a < walk.hi && !frozen(e.a) && !frozen(e.b));  // its group's edges only
            tryEntry(walk, e, waiting);
        };
        // Only collapses well within the bound (half the error): where a target needs more, the serial walk
        // takes the rest in the whole mesh's order, so partitions do not spend the bound on their own.
        const size_t last_bucket = bucketOf(kPartitionCostShare * m_max_cost);
        const auto more = [&] { return !walk.cancelled && walk.removed + 2 <= walk.quota && walk.current <= last_bucket; };
        const size_t group = static_cast<size_t>(&walk - m_walks.data());  // partition p's edges are group p
        for (walk.current = 0; walk.current < kBuckets && more(); ++walk.current) {
            const size_t key = group * kBuckets + walk.current;
            const size_t end = m_bucket_begin[key + 1];
            for (size_t i = m_bucket_begin[key]; i < end && more(); ++i) {
                prefetchSetUpEntries(i, end);
                visit(setUpEntry(i), nullptr);
            }
            walk.later.walk(walk.current, [&](const WaitingEdge& w) { visit(edgeOf(w), &w); }, more);
        }
        // What it leaves waiting is freed now, not handed to the serial walk: see recostPartitionEdges(). Its edges
        // wait in the bucket of their length (see pushEdge()), so left_from may lie before the first bucket where one
        // of them is due: the serial walk then re-costs them a little early, never late.
        walk.left_from = walk.later.firstWaiting();
        walk.later = LaterEntries();
    }

    // The edges the partitions left waiting, costed again for the serial walk when it reaches the first bucket
    // where one was left: those of every vertex a partition changed last (its older entries are stale, so this
    // is the entry it would have had), each edge once, into the bucket it costs or the current one. On the 300³
    // phantom the default target's serial walk ends before that bucket: the 785 k entries (6.3 MB) the partitions
    // left were never read, and held at the stage's peak. Lower targets pay a pass over the mesh here. In fixed
    // blocks of vertices on all cores, appended in block order: the same for any thread count.
    void recostPartitionEdges(Walk& serial, const Progress& progress, double done)
    {
        const uint32_t partitions_time = m_partitions_time;
        const auto byPartition = [&](uint32_t v) { return m_changed_at[v] > 0 && m_changed_at[v] <= partitions_time; };
        constexpr size_t kBlock = size_t{1} << 15;
        const size_t vertex_count = m_positions.size();
        std::vector<LaterEntries> blocks((vertex_count + kBlock - 1) / kBlock);
        std::vector<int64_t> pushed(blocks.size(), 0);
        parallelFor(static_cast<int64_t>(blocks.size()), [&](int64_t first, int64_t last) {
            std::vector<uint32_t> ring;
            for (auto block = size_t(first); block < size_t(last); ++block) {
                if (progress.cancelled()) return;  // the caller's report throws
                for (size_t i = block * kBlock; i < std::min(vertex_count, (block + 1) * kBlock); ++i) {
                    const auto v = static_cast<uint32_t>(i);
                    if (!byPartition(v)) continue;
                    ring.clear();
                    for (const uint32_t* f = fanBegin(v); f != fanEnd(v); ++f) {
                        const auto& t = m_triangles[*f];
                        const uint32_t k = slotOf(t, v);
                        for (uint32_t j = 0; j < 3; ++j) {
                            const uint32_t u = t[j];
                            // Each edge from one end: an unchanged neighbour's from here, a partition-changed one's
                            // from the lower index; one the serial walk changed has its entry already.
                            if (u == v || (m_changed_at[u] != 0 && !(byPartition(u) && v < u))) continue;
                            if (std::find(ring.begin(), ring.end(), u) != ring.end()) continue;
                            ring.push_back(u);
                            Candidate c{};
                            if (!cost(std::min(u, v), std::max(u, v), c)) continue;
                            const WaitingEdge entry{cornerAlong(*f, k, j), serial.time};
                            assert(edgeOf(entry).a == std::min(u, v) && edgeOf(entry).b == std::max(u, v));
                            blocks[block].push(std::max<size_t>(bucketOf(c.order), serial.current), entry);
                            ++pushed[block];
                        }
                    }
                }
            }
        }, 1);
        progress.report(kStage, done);  // throws if cancelled
        for (LaterEntries& block : blocks) serial.later.append(std::move(block));
        m_recosted_edges += std::accumulate(pushed.begin(), pushed.end(), int64_t{0});
    }

    // Fans in flat pools: vertex v's triangles are m_pools[m_fan_pool[v]][m_fan_begin[v] .. + m_fan_size[v]).
    // Pool 0 holds the set-up's fans, pool 1 + p partition p's merged fans, pool kSerialPool the serial walk's. A
    // pool is compacted when it runs out of room. The set-up's fans are the rings' (each vertex's triangles in
    // ascending order, a triangle once per corner at the vertex), from the caller's rings when they fit the mesh.
    void buildFans(const TriangleMesh& mesh, VertexRings rings)
    {
        const size_t vertex_count = m_positions.size();
        if (!ringsFitMesh(rings, mesh)) rings = buildVertexRings(mesh);
        if (largestValence(rings) > kMaxCollapseValence)
            throw std::invalid_argument("collapseQuadrics: a vertex is in more than " + std::to_string(kMaxCollapseValence) +
                                        " triangles");
        m_fan_begin.resize(vertex_count);
        resizeForWriting(m_fan_size, vertex_count);  // 1.3 MB on the 300³ phantom: small pages, made resident at once
        parallelFor(static_cast<int64_t>(vertex_count), [&](int64_t first, int64_t last) {
            for (auto v = size_t(first); v < size_t(last); ++v) {
                m_fan_begin[v] = rings.start[v];
                m_fan_size[v] = static_cast<uint16_t>(rings.start[v + 1] - rings.start[v]);
            }
        });
        // Pool 0 is the rings' corner array itself, each corner turned into its triangle in place: no second
        // array of 3 entries per triangle. It has no room to spare, so the serial walk's first merge compacts it.
        m_pools.resize(kSerialPool + 1);
        LargeVector<uint32_t>& pool = this->pool(0);
        pool = std::move(rings.corners);
        parallelFor(static_cast<int64_t>(pool.size()), [&](int64_t first, int64_t last) {
            for (auto k = size_t(first); k < size_t(last); ++k) pool[k] /= 3;
        });
    }

    const uint32_t* fanBegin(uint32_t v) const { return m_pools[m_fan_pool[v]].entries.data() + m_fan_begin[v]; }
    const uint32_t* fanEnd(uint32_t v) const { return fanBegin(v) + m_fan_size[v]; }

    // A merged vertex's b and c, as float32 bits, take the kHeader pool entries in front of its fan.
    static constexpr uint32_t kHeader = 4;
    bool isMerged(uint32_t v) const { return (m_flags[v] & kMerged) != 0; }

    Quadric quadricOf(uint32_t v) const
    {
        Quadric out{};
        for (size_t k = 0; k < StoredQuadric::kA.size(); ++k) out.q[StoredQuadric::kA[k]] = m_quadrics[v].a[k];
        if (isMerged(v)) {
            const uint32_t* header = fanBegin(v) - kHeader;
            for (size_t k = 0; k < kHeader; ++k) {
                float value = 0.0f;
                std::memcpy(&value, header + k, sizeof value);
                out.q[StoredQuadric::kBC[k]] = value;
            }
        }
        return out;
    }

    // The edge a waiting entry names (see WaitingEdge), ends in order.
    EdgeEntry edgeOf(const WaitingEdge& w) const
    {
        const auto& t = m_triangles[w.corner / 3];
        const uint32_t u = t[w.corner % 3], v = t[(w.corner % 3 + 1) % 3];
        return {std::min(u, v), std::max(u, v), w.time};
    }

    // Set-up edge i (costed at time 0), from the corner that runs it from the lower index up.
    EdgeEntry setUpEntry(size_t i) const { return edgeOf({m_costed[i], 0}); }

    // A triangle's plane as the set-up uses it: the area-weighted normal and the unit normal (each of its
    // vertices' quadrics is kept about the vertex, which lies in the plane: the offset there is 0).
    struct Plane {
        uint32_t triangle = UINT32_MAX;
        bool degenerate = false;
        Vec3 weighted, unit;
    };
    // The planes of the triangles last seen, by triangle index: each triangle is in three fans, mostly of vertices
    // numbered close together, so two of its three planes come from here (the same values, computed once). A
    // triangle's three vertices can be a few thousand indices apart (two layers of the surface); on the 300³
    // phantom 4096 slots computed 1.59 M planes for 1.26 M triangles, 16384 (~1 MB) each plane once.
    struct PlaneCache {
        std::vector<Plane> slots;
        PlaneCache() { assignResident(slots, 16384, Plane{}); }  // ~0.9 MB per thread: one call, not a fault per page
    };

    const Plane& planeOf(uint32_t f, PlaneCache& cache) const
    {
        Plane& plane = cache.slots[f % cache.slots.size()];
        if (plane.triangle == f) return plane;
        plane.triangle = f;
        const auto& t = m_triangles[f];
        const Vec3 p0 = position(t[0]);
        Vec3 n = cross(sub(position(t[1]), p0), sub(position(t[2]), p0));
        const double length = std::sqrt(dot(n, n));
        plane.degenerate = !(length > 0.0);
        if (plane.degenerate) return plane;
        plane.weighted = n;  // area-weighted: not yet unit
        const double inverse = 1.0 / length;
        for (double& c : n) c *= inverse;
        plane.unit = n;
        return plane;
    }

    // Quadric (about the vertex) and area-weighted normal of a vertex, summed over its fan in triangle order.
    void initialiseVertex(uint32_t v, PlaneCache& planes)
    {
        Quadric sum{};
        Vec3 normal{0, 0, 0};
        for (const uint32_t* f = fanBegin(v); f != fanEnd(v); ++f) {
            const Plane& plane = planeOf(*f, planes);
            if (plane.degenerate) continue;
            for (int k = 0; k < 3; ++k) normal[k] += plane.weighted[k];
            sum.addPlaneThroughOrigin(plane.unit);
        }
        m_quadrics[v] = StoredQuadric::of(sum);
        m_normals[v] = toFloat(normal);
    }

    Vec3 position(uint32_t v) const { return toDouble(m_positions[v]); }

    // Every edge once (from the triangle that runs it from the lower index up), ordered (setUpOrder()) in fixed
    // blocks of triangles on all cores and counting-sorted by bucket, blocks in order: the same for any thread count.
    void costAllEdges(const Progress& progress)
    {
        constexpr int64_t kBlock = 8192;
        constexpr uint16_t kOver = UINT16_MAX;  // over the error bound: never collapsed
        static_assert((kMaxPartitions + 1) * kBuckets < kOver);
        const size_t keys = m_groups * kBuckets;  // group-major: a partition's inner edges, then the rest
        const auto groupOf = [&](uint32_t a, uint32_t b) -> size_t {
            if (m_groups == 1) return 0;
            return !frozen(a) && !frozen(b) && m_partition[a] == m_partition[b] ? m_partition[a] : m_partitions;
        };
        const auto count = static_cast<int64_t>(m_triangles.size());
        const auto blocks = static_cast<size_t>((count + kBlock - 1) / kBlock);
        const auto forEachOwnedEdge = [&](size_t block, auto&& body) {
            for (int64_t t = int64_t(block) * kBlock; t < std::min(count, int64_t(block + 1) * kBlock); ++t) {
                const auto& tri = m_triangles[size_t(t)];
                for (uint32_t k = 0; k < 3; ++k)
                    if (tri[k] < tri[(k + 1) % 3]) body(tri[k], tri[(k + 1) % 3], 3 * static_cast<uint32_t>(t) + k);
            }
        };
        std::vector<size_t> first_edge(blocks + 1, 0);
        parallelForPieces(int64_t(blocks), [&](int64_t first, int64_t last) {
            for (auto block = size_t(first); block < size_t(last); ++block) {
                size_t owned = 0;
                forEachOwnedEdge(block, [&](uint32_t, uint32_t, uint32_t) { ++owned; });
                first_edge[block + 1] = owned;
            }
        }, 1);
        std::partial_sum(first_edge.begin(), first_edge.end(), first_edge.begin());
        LargeVector<uint16_t> bucket(first_edge.back());
        // Entries of each key in each block, then where they go (below 2^32: 3 · triangles is). 1.4 MB on the 300³
        // phantom, made resident in one call (resizeForWriting()); each block's row is zeroed by the thread that
        // counts it, where a serial zeroing pass before the count left one core idle for ~3 ms.
        assert(first_edge.back() <= UINT32_MAX);
        LargeVector<uint32_t> start;
        resizeForWriting(start, blocks * keys);
        parallelForPieces(int64_t(blocks), [&](int64_t first, int64_t last) {
            for (auto block = size_t(first); block < size_t(last); ++block) {
                if (progress.cancelled()) return;  // the caller's report throws
                std::fill_n(start.begin() + std::ptrdiff_t(block * keys), keys, 0u);
                size_t edge = first_edge[block];
                forEachOwnedEdge(block, [&](uint32_t a, uint32_t b, uint32_t) {
                    double order = 0.0;
                    const uint16_t key = setUpOrder(a, b, order)
                                             ? static_cast<uint16_t>(groupOf(a, b) * kBuckets + bucketOf(order))
                                             : kOver;
                    bucket[edge++] = key;
                    if (key != kOver) ++start[block * keys + key];
                });
            }
        }, 1);
        progress.report(kStage, 0.0);
        // Where each block's entries of each key go: keys in order, blocks in order within a key. In two passes
        // along the table (key totals, then each block's place) rather than one down its columns.
        m_bucket_begin.assign(keys + 1, 0);
        std::vector<size_t> next(keys, 0);
        for (size_t block = 0; block < blocks; ++block)
            for (size_t key = 0; key < keys; ++key) next[key] += start[block * keys + key];
        size_t total = 0;
        for (size_t key = 0; key < keys; ++key) {
            m_bucket_begin[key] = total;
            total += std::exchange(next[key], total);
        }
        m_bucket_begin[keys] = total;
        for (size_t block = 0; block < blocks; ++block)
            for (size_t key = 0; key < keys; ++key) {
                const size_t n = start[block * keys + key];
                start[block * keys + key] = static_cast<uint32_t>(next[key]);
                next[key] += n;
            }
        m_costed.resize(total);
        parallelForPieces(int64_t(blocks), [&](int64_t first, int64_t last) {
            for (auto block = size_t(first); block < size_t(last); ++block) {
                size_t edge = first_edge[block];
                forEachOwnedEdge(block, [&](uint32_t, uint32_t, uint32_t corner) {
                    const uint16_t key = bucket[edge++];
                    if (key != kOver) m_costed[start[block * keys + key]++] = corner;
                });
            }
        }, 1);
    }

    // Both ends' quadrics about a's position.
    Quadric merged(uint32_t a, uint32_t b, const Vec3& edge) const
    {
        Quadric q = quadricOf(a);
        q.add(quadricOf(b).movedBy(sub(Vec3{0, 0, 0}, edge)));
        return q;
    }

    // The cost of merging b into a, worked out about a's position (y = x − a): both quadrics there, the
    // candidates (minimiser, midpoint, ends) as offsets from a.
    bool cost(uint32_t a, uint32_t b, Candidate& candidate) const
    {
        const Vec3 pa = position(a);
        const Vec3 edge = sub(position(b), pa);
        const Vec3 mid = lerp(Vec3{0, 0, 0}, edge, 0.5);
        const Quadric q = merged(a, b, edge);
        const double edge2 = dot(edge, edge);
        Vec3 best{};
        double best_cost = 0.0;
        // The minimiser counts only when it lies near the edge: far away means an ill-posed, nearly flat quadric.
        // Then the cheapest of the midpoint and the ends.
        if (q.minimiser(best) && dot(sub(best, mid), sub(best, mid)) <= edge2) {
            best_cost = q.evaluate(best);
        } else {
            best = mid;
            best_cost = q.evaluate(mid);
            const Vec3 zero{0, 0, 0};
            for (const Vec3* end : {&zero, &edge}) {
                const double c = q.evaluate(*end);
                if (c < best_cost) best = *end, best_cost = c;
            }
        }
        best_cost = std::max(0.0, best_cost);
        if (!(best_cost <= m_max_cost)) return false;
        // Where the vertex will be kept (float32, as written), so that the checks see the collapse as it will be.
        const Vec3 at{pa[0] + best[0], pa[1] + best[1], pa[2] + best[2]};
        candidate = {best_cost, toDouble(toFloat(at)), best_cost + kLengthWeight * edge2};
        return true;
    }

    // Where a set-up edge waits: the merged quadric's smallest value on the edge itself, plus kLengthWeight ·
    // length². There every quadric is still kept about its own vertex with b = c = 0, so at a + t·e it is
    // fa t² + fb (1 − t)² (fa = eᵀAa e, fb = eᵀAb e), smallest at t = fb / (fa + fb): fa fb / (fa + fb). No merge
    // and no 3×3 solve for the 1.9 M edges of the 300³ phantom, most of which are never collapsed: costing them
    // with cost() took 63 ms, this 26–38 ms. cost() may be lower (its minimiser lies off the edge) or higher (where
    // it refuses the minimiser, the cheapest of the midpoint and the ends); it is worked out when the edge's turn
    // comes (tryCollapse()), and decides there, also on the bound. Every re-cost after a collapse is a cost().
    // On the phantom to 1 M and to 200 k triangles this order gave a smaller error (estimate and Hausdorff
    // distance) than cost()'s. False when the edge would break the bound: past it, cost() decides.
    bool setUpOrder(uint32_t a, uint32_t b, double& order) const
    {
        const Vec3 e = sub(position(b), position(a));
        assert(!isMerged(a) && !isMerged(b));  // set-up quadrics only
        const auto form = [&e](const StoredQuadric& quadric) {
            const auto& q = quadric.a;  // xx xy xz yy yz zz
            return double(q[0]) * e[0] * e[0] + double(q[3]) * e[1] * e[1] + double(q[5]) * e[2] * e[2] +
                   2.0 * (double(q[1]) * e[0] * e[1] + double(q[2]) * e[0] * e[2] + double(q[4]) * e[1] * e[2]);
        };
        const double fa = std::max(0.0, form(m_quadrics[a])), fb = std::max(0.0, form(m_quadrics[b]));
        double smallest = fa + fb > 0.0 ? fa * fb / (fa + fb) : 0.0;
        if (!(smallest <= m_max_cost)) {
            Candidate c{};
            if (!cost(a, b, c)) return false;
            smallest = c.cost;
        }
        order = smallest + kLengthWeight * dot(e, e);
        return true;
    }

    // Sets (or clears) kSeen on the vertices of v's fan. A mark lives only while one ring is looked at, and is
    // cleared by going over the same vertices again: a flag bit instead of an array of ring stamps (1.3 MB of
    // decimation's peak on the 300³ phantom). A walk marks only its own vertices: a fan's vertices are within one
    // edge of an unfrozen vertex.
    void markFan(uint32_t v, bool seen)
    {
        for (const uint32_t* f = fanBegin(v); f != fanEnd(v); ++f)
            for (const uint32_t u : m_triangles[*f]) m_flags[u] = seen ? (m_flags[u] | kSeen) : (m_flags[u] & ~kSeen);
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
        markFan(a, true);
        bool common = false;  // another neighbour of both
        for (const uint32_t* f = fanBegin(b); f != fanEnd(b) && !common; ++f)
            for (const uint32_t v : m_triangles[*f])
                common = common || (v != b && v != a && v != opposite[0] && v != opposite[1] && (m_flags[v] & kSeen) != 0);
        markFan(a, false);
        if (common) return false;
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

    // A walk's entry: a set-up edge (waiting: null), or one re-costed after a collapse, which is costed now and tried
    // only when due in the bucket being walked (dueNow()). Stale ones are passed over.
    void tryEntry(Walk& walk, const EdgeEntry& e, const WaitingEdge* waiting)
    {
        if (m_changed_at[e.a] > e.time || m_changed_at[e.b] > e.time) return;  // stale
        Candidate c{};
        if (waiting != nullptr && !dueNow(walk, e, *waiting, c)) return;
        tryCollapse(walk, e.a, e.b, waiting != nullptr ? &c : nullptr);
    }

    // costed: the edge's cost when the caller worked it out already (dueNow()).
    void tryCollapse(Walk& walk, uint32_t a, uint32_t b, const Candidate* costed)
    {
        Candidate c{};
        if (costed != nullptr) c = *costed;
        const bool ok = m_fan_size[a] + m_fan_size[b] <= kMaxFan + 4 && linkConditionHolds(a, b) &&
                        (costed != nullptr || cost(a, b, c)) && shapesHold(a, b, c.position);
        if (!ok) {
            m_flags[a] |= kBlocked;  // worth another try once something around them changes
            m_flags[b] |= kBlocked;
            return;
        }
        collapse(walk, a, b, c);
        recostAround(walk, a);
    }

    // Room for `count` more entries in the walk's pool; when there is none, the fans of the walk's vertices move
    // to a fresh pool of its own, in vertex order (the serial walk's: every fan, the other pools freed).
    void reservePool(Walk& walk, size_t count)
    {
        LargeVector<uint32_t>& current = pool(walk.pool);
        if (current.size() + count <= current.capacity()) return;
        const uint32_t lo = walk.lo;
        const auto hi = static_cast<uint32_t>(std::min<size_t>(walk.hi, m_fan_size.size()));
        size_t live = 0;
        for (uint32_t v = lo; v < hi; ++v) live += m_fan_size[v] + (isMerged(v) ? kHeader : 0);
        LargeVector<uint32_t> pool;
        pool.reserve(live + live / 2 + count);
        for (uint32_t v = lo; v < hi; ++v) {
            const uint32_t* fan = fanBegin(v);
            if (isMerged(v)) pool.insert(pool.end(), fan - kHeader, fan);
            m_fan_begin[v] = static_cast<uint32_t>(pool.size());
            pool.insert(pool.end(), fan, fan + m_fan_size[v]);
            m_fan_pool[v] = walk.pool;
        }
        this->pool(walk.pool) = std::move(pool);
        if (!walk.partitioned)
            for (size_t k = 0; k < m_pools.size(); ++k)
                if (k != walk.pool) this->pool(k) = LargeVector<uint32_t>();  // freed (`= {}` keeps the capacity)
    }

    void removeFromFan(uint32_t v, uint32_t triangle)
    {
        uint32_t* fan = pool(m_fan_pool[v]).data() + m_fan_begin[v];
        uint32_t* last = fan + m_fan_size[v] - 1;
        uint32_t* it = std::find(fan, last + 1, triangle);
        assert(it != last + 1);
        *it = *last;
        --m_fan_size[v];
    }

    // b merges into a at the candidate's position: the two triangles on the edge go, b's others turn to a.
    void collapse(Walk& walk, uint32_t a, uint32_t b, const Candidate& c)
    {
        // Written down before each change, so that even a failed allocation part way leaves a log that undoes all.
        CollapseLog& log = *walk.log;
        walk.collapses_ahead.before(log.collapses, 1);
        walk.corners_ahead.before(log.corners, m_fan_size[b]);
        log.collapses.push_back({a, b, m_positions[a], static_cast<uint32_t>(log.corners.size())});
        reservePool(walk, kHeader + m_fan_size[a] + m_fan_size[b]);
        walk.pool_ahead.before(pool(walk.pool), kHeader + m_fan_size[a] + m_fan_size[b]);
        // The merged quadric, kept about the merged vertex's (float32) position from now on; worked out before the
        // fans change (a merged vertex's b and c are in front of its fan).
        const Vec3 pa = position(a);
        const Quadric quadric = merged(a, b, sub(position(b), pa)).movedBy(sub(c.position, pa));
        LargeVector<uint32_t>& pool = this->pool(walk.pool);
        for (const size_t k : StoredQuadric::kBC) {
            const auto value = static_cast<float>(quadric.q[k]);
            uint32_t bits = 0;
            std::memcpy(&bits, &value, sizeof bits);
            pool.push_back(bits);
        }
        const auto start = static_cast<uint32_t>(pool.size());
        for (const uint32_t* f = fanBegin(a); f != fanEnd(a); ++f)
            if (!hasVertex(m_triangles[*f], b)) pool.push_back(*f);
        for (const uint32_t* f = fanBegin(b); f != fanEnd(b); ++f) {
            const uint32_t t = *f;
            auto& tri = m_triangles[t];
            if (hasVertex(tri, a)) {
                walk.removed += 1;
                for (const uint32_t v : tri)
                    if (v != a && v != b) removeFromFan(v, t);
            } else {
                for (uint32_t k = 0; k < 3; ++k)
                    if (tri[k] == b) {
                        log.corners.push_back(3 * t + k);
                        log.collapses.back().corners_end = static_cast<uint32_t>(log.corners.size());
                        tri[k] = a;
                    }
                pool.push_back(t);
            }
        }
        m_fan_begin[a] = start;
        m_fan_pool[a] = walk.pool;
        m_fan_size[a] = static_cast<uint16_t>(pool.size() - start);  // at most kMaxFan + 2 (tryCollapse())
        m_fan_size[b] = 0;
        m_quadrics[a] = StoredQuadric::of(quadric);
        m_flags[a] |= kMerged;
        m_positions[a] = toFloat(c.position);
        for (int k = 0; k < 3; ++k) m_normals[a][k] += m_normals[b][k];
        walk.worst_cost = std::max(walk.worst_cost, c.cost);
        ++walk.time;
        m_changed_at[b] = UINT32_MAX;  // gone: every entry with it is stale
    }

    // Ring of v: each neighbour once, in fan order, with a corner along the edge to it.
    void collectRing(uint32_t v, std::vector<RingVertex>& ring)
    {
        ring.clear();
        m_flags[v] |= kSeen;
        for (const uint32_t* f = fanBegin(v); f != fanEnd(v); ++f) {
            const auto& t = m_triangles[*f];
            const uint32_t k = slotOf(t, v);
            for (uint32_t j = 0; j < 3; ++j) {
                const uint32_t u = t[j];
                if ((m_flags[u] & kSeen) != 0) continue;  // v itself too
                m_flags[u] |= kSeen;
                ring.push_back({u, cornerAlong(*f, k, j)});
            }
        }
        m_flags[v] &= ~kSeen;  // see markFan()
        for (const RingVertex& u : ring) m_flags[u.vertex] &= ~kSeen;
    }

    // A re-costed edge waits first in the bucket of its length term alone (or the current one): its order is its cost
    // plus kLengthWeight · length², the same double added to a cost >= 0, so it can belong to no bucket before that. Its
    // cost is worked out when that bucket's turn comes, for an edge still live (ends unchanged: the cost it had when
    // pushed), and it moves on to its own bucket if that lies further (dueNow()). On the 300³ phantom's default
    // conversion the walks pushed ~930 k edges and reached ~33 k of them: most turn stale before their bucket comes (a
    // neighbour collapsed) or wait in buckets past where the walk stops. Costing each when pushed made 1.06 M calls
    // of cost() in the walks, this 0.27 M; decimation took ~25 ms less.
    // A partition walk leaves the edges at frozen vertices to the serial walk, costed now.
    void pushEdge(Walk& walk, uint32_t u, const RingVertex& v)
    {
        const uint32_t a = std::min(u, v.vertex), b = std::max(u, v.vertex);
        const WaitingEdge entry{v.corner, walk.time};
        assert(edgeOf(entry).a == a && edgeOf(entry).b == b);
        if (walk.partitioned && (frozen(a) || frozen(b))) {
            Candidate c{};
            if (cost(a, b, c)) walk.deferred.push_back({bucketOf(c.order), entry});
            return;
        }
        const Vec3 edge = sub(position(b), position(a));
        const double length_term = kLengthWeight * dot(edge, edge);
        if (!(length_term >= 0.0)) return;  // not a number: cost() refuses such an edge
        const uint32_t bucket = bucketOf(length_term);
#ifndef NDEBUG
        Candidate c{};
        assert(!cost(a, b, c) || bucketOf(c.order) >= bucket);  // never later than its own bucket
#endif
        walk.later.push(std::max<size_t>(bucket, walk.current), entry);
    }

    // Whether a live waiting edge is to be tried in the bucket being walked: its cost, in c, puts it there. One past the
    // error bound is dropped (never collapsed); one that costs more waits on in its own bucket.
    bool dueNow(Walk& walk, const EdgeEntry& e, const WaitingEdge& waiting, Candidate& c)
    {
        if (!cost(e.a, e.b, c)) return false;
        const size_t bucket = bucketOf(c.order);
        if (bucket <= walk.current) return true;
        walk.later.push(bucket, waiting);
        return false;
    }

    // The merged vertex's edges get new costs; so do those of neighbours whose collapse was refused before (the
    // collapse may have changed what refused it). Each re-costed vertex's older entries turn stale.
    // A partition walk's set-up entries a few ahead of i in their bucket, before their turn: the triangle that
    // names the edge, then the ends' times (most entries are stale, and that is all they read). With the ring
    // prefetch below, the partition walks took ~15 ms less on the 300³ phantom.
    void prefetchSetUpEntries(size_t i, size_t end) const
    {
        if (i + 16 < end) __builtin_prefetch(&m_triangles[m_costed[i + 16] / 3]);
        if (i + 8 < end) {
            const EdgeEntry e = setUpEntry(i + 8);
            __builtin_prefetch(&m_changed_at[e.a]);
            __builtin_prefetch(&m_changed_at[e.b]);
        }
    }

    // What cost() reads of a vertex.
    void prefetchVertex(uint32_t v) const
    {
        __builtin_prefetch(&m_quadrics[v]);
        __builtin_prefetch(&m_positions[v]);
        __builtin_prefetch(&m_flags[v]);
        __builtin_prefetch(&m_fan_begin[v]);
        __builtin_prefetch(&m_fan_pool[v]);
    }

    void recostAround(Walk& walk, uint32_t a)
    {
        m_changed_at[a] = walk.time;
        m_flags[a] &= ~kBlocked;
        collectRing(a, walk.ring);
        for (const RingVertex& v : walk.ring) prefetchVertex(v.vertex);  // their misses overlap, not one by one
        for (const RingVertex& v : walk.ring) pushEdge(walk, a, v);
        walk.retry.clear();
        for (const RingVertex& v : walk.ring)
            if (m_flags[v.vertex] & kBlocked) walk.retry.push_back(v.vertex);
        for (const uint32_t v : walk.retry) {
            m_flags[v] &= ~kBlocked;
            m_changed_at[v] = walk.time;
            collectRing(v, walk.ring);
            for (const RingVertex& u : walk.ring)
                if (m_changed_at[u.vertex] != walk.time) pushEdge(walk, v, u);  // else a or an earlier retry pushed the edge
        }
    }

    // The positions and triangles are the input mesh's own, changed in place (m_logs can undo that); normals and
    // quadrics are float32 (the arithmetic is in double).
    LargeVector<Point>& m_positions;
    LargeVector<StoredQuadric> m_quadrics;
    LargeVector<Point> m_normals;  ///< sum of the original area-weighted normals of the vertices merged into each
    LargeVector<std::array<uint32_t, 3>>& m_triangles;
    std::vector<CollapseLog> m_logs;  ///< one per walk: the partitions' (by partition), then the serial walk's
    int64_t m_alive_count;
    double m_max_cost;
    double m_worst_cost = 0.0;
    LargeVector<uint32_t> m_fan_begin;
    LargeVector<uint16_t> m_fan_size;  ///< at most kMaxCollapseValence (checked in buildFans())
    // A pool on a cache line of its own: walks on other threads append to theirs.
    struct alignas(64) Pool {
        LargeVector<uint32_t> entries;
    };
    LargeVector<uint32_t>& pool(size_t k) { return m_pools[k].entries; }
    std::vector<Pool> m_pools;  ///< see buildFans()
    LargeVector<uint32_t> m_costed;  ///< the set-up's edges by bucket (costed at time 0), as their corners
    std::vector<size_t> m_bucket_begin;  ///< group g's bucket k: m_costed[m_bucket_begin[g·kBuckets + k] .. + 1])
    LargeVector<uint32_t> m_changed_at;  ///< walk time when the vertex's edges were last costed; max once gone
    // Of each vertex: kBlocked, a collapse of one of its edges was refused since it was last costed; kMerged, another
    // vertex was merged into it (its quadric's b and c are in front of its fan); kSeen, a mark while a ring is looked
    // at (markFan()); while partitions are walked, its frozen level + 1 at kFrozenShift (0: not frozen).
    static constexpr uint8_t kBlocked = 1, kMerged = 2, kSeen = 4;
    static constexpr int kFrozenShift = 3;
    static constexpr uint8_t kFrozenMask = 3 << kFrozenShift;
    static_assert(kFrozenLevels <= 3, "level + 1 fits two bits");
    LargeVector<uint8_t> m_flags;
    LargeVector<uint8_t> m_fan_pool;     ///< which pool holds the vertex's fan
    std::vector<Walk> m_walks;           ///< the partitions' walks
    uint32_t m_partitions = 1;           ///< fixed by the vertex count
    size_t m_groups = 1;                 ///< of set-up edges: one per partition and one for the rest (or one in all)
    LargeVector<uint8_t> m_partition;    ///< during the set-up: each vertex's partition
    std::vector<int64_t> m_owned;        ///< per partition: the triangles whose first vertex is in it
    int64_t m_start = 0;
    uint32_t m_partitions_time = 0;  ///< the serial walk's clock when the partitions were done (theirs are below)
    int64_t m_recosted_edges = 0;    ///< by recostPartitionEdges()
    int m_partitions_walked = 1;
    double m_reported = 0.0;         ///< the last fraction partition 0's walk reported
    double m_partition_share = 0.0;  ///< the partitions' quotas as a share of the triangles to remove
};

}  // namespace

QuadricCollapse collapseQuadrics(TriangleMesh& mesh, int64_t target, double max_error, const Progress& progress,
                                 VertexRings rings)
{
    QuadricCollapser collapser(mesh, max_error, progress, std::move(rings));  // changes nothing in mesh yet
    QuadricCollapse result;
    try {
        collapser.run(target, progress);
        result.worst_error = std::sqrt(collapser.worstCost());
        result.partitions = collapser.partitionsWalked();
        result.recosted_edges = collapser.recostedEdges();
        result.mesh = collapser.takeResult();
        result.logs = collapser.takeLogs();
    } catch (...) {
        result.logs = collapser.takeLogs();
        restoreCollapsedInput(mesh, result);
        throw;
    }
    return result;
}

void restoreCollapsedInput(TriangleMesh& mesh, const QuadricCollapse& collapse)
{
    // Partitions changed disjoint triangles and vertices, so only each log's own order matters, and the serial
    // walk's (last) came after them all.
    for (auto log = collapse.logs.rbegin(); log != collapse.logs.rend(); ++log) {
        for (size_t i = log->collapses.size(); i-- > 0;) {
            const CollapseLog::Collapse& c = log->collapses[i];
            const uint32_t begin = i == 0 ? 0 : log->collapses[i - 1].corners_end;
            for (uint32_t k = begin; k < c.corners_end; ++k) {
                const uint32_t corner = log->corners[k];
                mesh.triangles[corner / 3][corner % 3] = c.b;
            }
            mesh.vertices[c.a] = c.position;
        }
    }
}

}  // namespace fp
