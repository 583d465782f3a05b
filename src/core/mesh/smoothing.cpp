#include "core/mesh/smoothing.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cassert>
#include <cmath>
#include <cstring>
#include <vector>

#include "core/mesh/mesh_check.h"
#include "core/huge_page_allocator.h"
#include "core/mesh/vertex_rings.h"
#include "core/parallel_for.h"

namespace fp {
namespace {

using Vec3 = std::array<double, 3>;
// A position padded to 16 bytes: one aligned load and one SIMD add per neighbour (GCC/Clang vector extension;
// without SIMD it compiles to the same per-lane float arithmetic, so results are identical everywhere).
typedef float Float4 __attribute__((vector_size(16)));

// The one-rings as the sweeps read them. Two thirds of a marching-tetrahedra surface's vertices have six
// neighbours and most of the rest four, five, seven or eight; a loop whose trip count changes from vertex to
// vertex mispredicts its exit about once a vertex, a quarter of a sweep's time on the 300³ phantom. So each block
// of vertices (a range of indices) is reordered by valence, and each valence's loop has a fixed count. The sweeps
// keep positions in this order ("slots"): a block's slots are its own vertices, so reads stay as local as in
// the mesh, and each slot is read and written in sequence. A slot's neighbours are the vertex that follows it in
// each incident triangle, in triangle order (in a closed oriented manifold every edge a–b is the directed edge
// a → b exactly once, so each neighbour once), as slots. The sums are in that order, so every position is the
// same as in one loop over the vertices.
struct SweepRings {
    static constexpr uint32_t kMinFixed = 3;
    static constexpr uint32_t kMaxFixed = 8;
    static constexpr size_t kGroups = kMaxFixed - kMinFixed + 2;  // one per fixed valence, then the rest
    static constexpr int64_t kBlock = 4096;

    LargeVector<uint32_t> vertex;      ///< of each slot: by block, then valence group, then index
    LargeVector<uint32_t> neighbours;  ///< of each slot in turn, as slots
    /// {first slot, first neighbour} of block b's group g at b · kGroups + g; one more entry for the end.
    std::vector<std::array<uint32_t, 2>> groups;

    static size_t groupOf(uint32_t valence)
    {
        return valence >= kMinFixed && valence <= kMaxFixed ? valence - kMinFixed : kGroups - 1;
    }
    int64_t blocks() const { return static_cast<int64_t>(groups.size() - 1) / int64_t{kGroups}; }
    /// Calls visit(first, last) for the vertices (as indices) of each block on all cores, in pieces taken first come,
    /// first served: these passes write fresh memory, whose first touch costs more or less as the host has it at hand;
    /// with halves fixed in advance a perf timeline of the 300³ phantom showed one thread alone for ~5 ms.
    template <typename Visit>
    void forEachBlock(Visit&& visit) const
    {
        const auto count = static_cast<int64_t>(vertex.size());
        parallelForPieces(blocks(), [&](int64_t first, int64_t last) {
            for (int64_t block = first; block < last; ++block) visit(block * kBlock, std::min(count, (block + 1) * kBlock));
        }, 1);
    }
};

// Each block on its own (its slots are its own vertex indices, its neighbours start where its rings do), on all
// cores; the neighbours, as slots, once every slot is known. The same for any thread count. rings: start only.
SweepRings buildSweepRings(const TriangleMesh& mesh, const VertexRings& rings)
{
    constexpr size_t kGroups = SweepRings::kGroups;
    const auto valence = [&](int64_t v) { return rings.start[size_t(v) + 1] - rings.start[size_t(v)]; };
    SweepRings out;
    out.vertex.resize(rings.start.size() - 1);
    const size_t blocks = size_t((int64_t(out.vertex.size()) + SweepRings::kBlock - 1) / SweepRings::kBlock);
    out.groups.resize(blocks * kGroups + 1);
    out.groups.back() = {static_cast<uint32_t>(out.vertex.size()), rings.start.back()};
    LargeVector<uint32_t> slot_of(out.vertex.size());
    LargeVector<uint32_t> first_neighbour(out.vertex.size());
    out.forEachBlock([&](int64_t first, int64_t last) {
        std::array<uint32_t, kGroups> count{}, neighbours{};
        for (int64_t v = first; v < last; ++v) {
            const size_t g = SweepRings::groupOf(valence(v));
            count[g] += 1;
            neighbours[g] += valence(v);
        }
        std::array<uint32_t, kGroups> next{};
        std::array<uint32_t, 2> at{static_cast<uint32_t>(first), rings.start[size_t(first)]};
        for (size_t g = 0; g < kGroups; ++g) {
            out.groups[size_t(first / SweepRings::kBlock) * kGroups + g] = at;
            next[g] = at[0];
            at[0] += count[g];
            at[1] += neighbours[g];
        }
        for (int64_t v = first; v < last; ++v) {
            const uint32_t slot = next[SweepRings::groupOf(valence(v))]++;
            out.vertex[slot] = static_cast<uint32_t>(v);
            slot_of[size_t(v)] = slot;
        }
        uint32_t neighbour = rings.start[size_t(first)];  // where each slot's neighbours go, in slot order
        for (int64_t slot = first; slot < last; ++slot) {
            const uint32_t v = out.vertex[size_t(slot)];
            first_neighbour[v] = neighbour;
            neighbour += valence(v);
        }
    });
    // Straight from the corners, in the slots' order (through each corner's triangle, those reads jumped across
    // the mesh: this pass took 16–24 ms so on the 300³ phantom).
    out.neighbours.resize(rings.start.back());
    fillRingSuccessors(mesh, first_neighbour, slot_of, out.neighbours, rings);
    return out;
}

// A position moved toward its neighbours' mean: self + factor (sum · inverse − self), inverse = 1 / valence.
inline Float4 movedToward(const Float4& self, const Float4& sum, float inverse, float factor)
{
    return self + factor * (sum * inverse - self);
}

// Slot i of a sweep: out = in + factor (mean of neighbours − in), the neighbours summed in ring order.
inline void umbrellaSlot(uint32_t i, const uint32_t* neighbours, uint32_t valence, const Float4* in, Float4* out,
                         float factor)
{
    if (valence == 0) {
        out[i] = in[i];
        return;
    }
    Float4 sum = {0, 0, 0, 0};
    for (uint32_t k = 0; k < valence; ++k) sum += in[neighbours[k]];
    out[i] = movedToward(in[i], sum, 1.0f / static_cast<float>(valence), factor);
}

// Slots [first, first + count) of a group of this valence: the loop above with a constant trip count, the same sums
// in the same order. The sweeps are bound by loads (~14 a slot of valence 6, ~6 cycles at 2.1 GHz), so two
// neighbours' indices are read in one 64-bit load: ~9 % less time in the sweeps on the 300³ phantom.
template <uint32_t kValence>
void umbrellaGroup(uint32_t first, uint32_t count, const uint32_t* neighbours, const Float4* in, Float4* out,
                   float factor)
{
    if constexpr (std::endian::native != std::endian::little) {
        for (uint32_t i = first; i < first + count; ++i, neighbours += kValence) umbrellaSlot(i, neighbours, kValence, in, out, factor);
    } else {
        const float inv = 1.0f / static_cast<float>(kValence);
        for (uint32_t i = first; i < first + count; ++i, neighbours += kValence) {
            Float4 sum = {0, 0, 0, 0};
            for (uint32_t k = 0; k + 2 <= kValence; k += 2) {
                uint64_t pair = 0;  // neighbours k (low half) and k + 1
                std::memcpy(&pair, neighbours + k, sizeof pair);
                sum += in[static_cast<uint32_t>(pair)];
                sum += in[static_cast<uint32_t>(pair >> 32)];
            }
            if constexpr (kValence % 2 == 1) sum += in[neighbours[kValence - 1]];
            out[i] = movedToward(in[i], sum, inv, factor);
        }
    }
}

// One Jacobi sweep of the umbrella operator over positions in slot order (start: the rings' offsets, for the
// valences of the rest). Each slot reads only `in`, so the result is the same for any thread count.
void umbrellaStep(const SweepRings& rings, const LargeVector<uint32_t>& start, const LargeVector<Float4>& in,
                  LargeVector<Float4>& out, float factor)
{
    static_assert(SweepRings::kMinFixed == 3 && SweepRings::kMaxFixed == 8, "one umbrellaGroup per fixed valence");
    constexpr size_t kGroups = SweepRings::kGroups;
    const Float4* from = in.data();
    Float4* to = out.data();
    parallelForPieces(rings.blocks(), [&](int64_t first, int64_t last) {
        for (auto block = size_t(first); block < size_t(last); ++block)
            for (size_t g = 0; g < kGroups; ++g) {
                const auto [slot, neighbour] = rings.groups[block * kGroups + g];
                const uint32_t count = rings.groups[block * kGroups + g + 1][0] - slot;
                const uint32_t* neighbours = rings.neighbours.data() + neighbour;
                switch (g) {
                case 0: umbrellaGroup<3>(slot, count, neighbours, from, to, factor); break;
                case 1: umbrellaGroup<4>(slot, count, neighbours, from, to, factor); break;
                case 2: umbrellaGroup<5>(slot, count, neighbours, from, to, factor); break;
                case 3: umbrellaGroup<6>(slot, count, neighbours, from, to, factor); break;
                case 4: umbrellaGroup<7>(slot, count, neighbours, from, to, factor); break;
                case 5: umbrellaGroup<8>(slot, count, neighbours, from, to, factor); break;
                default:  // fewer than three neighbours or more than eight: any count
                    for (uint32_t i = slot; i < slot + count; ++i) {
                        const uint32_t v = rings.vertex[i];
                        umbrellaSlot(i, neighbours, start[v + 1] - start[v], from, to, factor);
                        neighbours += start[v + 1] - start[v];
                    }
                }
            }
    }, 4);
}

Vec3 normalOf(const std::array<float, 3>& p, const std::array<float, 3>& q, const std::array<float, 3>& r)
{
    const double u[3] = {double(q[0]) - p[0], double(q[1]) - p[1], double(q[2]) - p[2]};
    const double w[3] = {double(r[0]) - p[0], double(r[1]) - p[1], double(r[2]) - p[2]};
    return {u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]};
}

double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

using Point = std::array<float, 3>;

// Triangle f's (unnormalised) normal at these positions.
Vec3 triangleNormal(const TriangleMesh& mesh, const Point* positions, uint32_t f)
{
    const auto& t = mesh.triangles[f];
    return normalOf(positions[t[0]], positions[t[1]], positions[t[2]]);
}

// The normals of v's triangles (normalOf(f)) summed in ring order (in double), kept in float: a vertex normal of
// the safety pass.
template <typename NormalOf>
Point summedNormal(const VertexRings& rings, uint32_t v, NormalOf&& normalOf)
{
    Vec3 sum{0, 0, 0};
    for (uint32_t k = rings.start[v]; k < rings.start[v + 1]; ++k) {
        const Vec3 n = normalOf(rings.corners[k] / 3);
        for (int a = 0; a < 3; ++a) sum[a] += n[a];
    }
    return {static_cast<float>(sum[0]), static_cast<float>(sum[1]), static_cast<float>(sum[2])};
}

// The same with each triangle's normal at these positions.
Point summedNormal(const TriangleMesh& mesh, const Point* positions, const VertexRings& rings, uint32_t v)
{
    return summedNormal(rings, v, [&](uint32_t f) { return triangleNormal(mesh, positions, f); });
}

// The summed normals of the triangles that share a vertex with f (f counted once per shared vertex), from
// vertexNormal(v) (a summedNormal()) and f's own normal n.
template <typename VertexNormal>
Vec3 aroundTriangle(const TriangleMesh& mesh, uint32_t f, const Vec3& n, VertexNormal&& vertexNormal)
{
    Vec3 sum{0, 0, 0};
    for (uint32_t v : mesh.triangles[f]) {
        const Point m = vertexNormal(v);
        for (int a = 0; a < 3; ++a) sum[a] += double(m[a]) - n[a];
    }
    return sum;
}

// Sorts and deduplicates a small list (the sets the safety pass grows round by round).
void sortUnique(std::vector<uint32_t>& list)
{
    std::sort(list.begin(), list.end());
    list.erase(std::unique(list.begin(), list.end()), list.end());
}

// The safety pass's view of a mesh: per-vertex sums of the (unnormalised) normals of its triangles, triangle
// normals computed when needed. A triangle is unsound when smoothing collapsed it (area below 1/1000 of the
// unsmoothed triangle's) or folded it over (normal against the summed normals of the triangles around it,
// where the unsmoothed triangle was not). After vertices move, only the vertex sums within one ring of them
// are recomputed; every value comes from the same expression in the same order as in a full pass, so the
// incremental and the full pass agree bit for bit.
class SurfaceState {
public:
    SurfaceState(const TriangleMesh& mesh, const VertexRings& rings)
        : m_mesh(mesh), m_rings(rings), m_vertex_normals(mesh.vertices.size())
    {
    }

    /// Every vertex's sum. A triangle is in three vertices' rings, mostly of vertices numbered close together, so
    /// each thread keeps the normals it worked out last by triangle index (the same values: computed once, not
    /// three times).
    void computeAll()
    {
        parallelForPieces(static_cast<int64_t>(m_vertex_normals.size()), [&](int64_t begin, int64_t end) {  // fresh memory
            struct Slot {
                uint32_t triangle = UINT32_MAX;
                Vec3 normal{};
            };
            std::vector<Slot> cache;
            assignResident(cache, kNormalCacheSlots, Slot{});
            const auto cachedNormal = [&](uint32_t f) {
                Slot& slot = cache[f % kNormalCacheSlots];
                if (slot.triangle != f) slot = {f, triangleNormal(m_mesh, m_mesh.vertices.data(), f)};
                return slot.normal;
            };
            for (int64_t v = begin; v < end; ++v)
                m_vertex_normals[size_t(v)] = summedNormal(m_rings, static_cast<uint32_t>(v), cachedNormal);
        });
    }

    /// Recomputes what depends on the moved vertices; returns the triangles whose soundness may have changed
    /// (those within one ring of a moved vertex), ascending.
    const std::vector<uint32_t>& update(const std::vector<uint32_t>& moved)
    {
        incidentTriangles(moved, m_triangles);
        m_vertices.clear();
        for (uint32_t f : m_triangles)
            for (uint32_t v : m_mesh.triangles[f]) m_vertices.push_back(v);
        sortUnique(m_vertices);
        for (uint32_t v : m_vertices) updateVertexNormal(v);
        incidentTriangles(m_vertices, m_triangles);
        return m_triangles;
    }

    Vec3 normal(uint32_t f) const { return triangleNormal(m_mesh, m_mesh.vertices.data(), f); }
    /// The summed normals of the triangles that share a vertex with f (f counted once per shared vertex).
    Vec3 around(uint32_t f, const Vec3& n) const
    {
        return aroundTriangle(m_mesh, f, n, [&](uint32_t v) { return m_vertex_normals[v]; });
    }
    int64_t triangleCount() const { return static_cast<int64_t>(m_mesh.triangles.size()); }

private:
    void updateVertexNormal(uint32_t v) { m_vertex_normals[v] = summedNormal(m_mesh, m_mesh.vertices.data(), m_rings, v); }
    void incidentTriangles(const std::vector<uint32_t>& vertices, std::vector<uint32_t>& out) const
    {
        out.clear();
        for (uint32_t v : vertices)
            for (uint32_t k = m_rings.start[v]; k < m_rings.start[v + 1]; ++k) out.push_back(m_rings.corners[k] / 3);
        sortUnique(out);
    }

    static constexpr size_t kNormalCacheSlots = 8192;  ///< 256 KiB a thread
    const TriangleMesh& m_mesh;
    const VertexRings& m_rings;
    LargeVector<std::array<float, 3>> m_vertex_normals;  // summed in double, kept in float: the stage's peak memory
    std::vector<uint32_t> m_triangles;
    std::vector<uint32_t> m_vertices;
};

// The unsmoothed mesh, for comparison: its positions (areas are recomputed from them), and whether one of its
// triangles was folded already, worked out only for the few that smoothing leaves folded, by SurfaceState's
// functions (the same bits as a full pass over the unsmoothed mesh).
struct OriginalShape {
    const TriangleMesh& mesh;
    const VertexRings& rings;
    LargeVector<Point> positions;

    double areaSquared(uint32_t f) const
    {
        const Vec3 n = triangleNormal(mesh, positions.data(), f);
        return dot(n, n);
    }
    bool folded(uint32_t f) const
    {
        const Vec3 n = triangleNormal(mesh, positions.data(), f);
        const Vec3 around = aroundTriangle(
            mesh, f, n, [&](uint32_t v) { return summedNormal(mesh, positions.data(), rings, v); });
        return dot(n, around) <= 0.0;
    }
};

bool unsound(const SurfaceState& state, const OriginalShape& original, uint32_t f)
{
    const Vec3 n = state.normal(f);
    const bool collapsed = dot(n, n) <= 1e-6 * original.areaSquared(f);
    const bool folded = dot(n, state.around(f, n)) <= 0.0 && !original.folded(f);
    return collapsed || folded;
}

// The unsound triangles among all, ascending.
std::vector<uint32_t> allUnsound(const SurfaceState& state, const OriginalShape& original)
{
    LargeVector<char> flag(static_cast<size_t>(state.triangleCount()));
    parallelForPieces(state.triangleCount(), [&](int64_t begin, int64_t end) {
        for (int64_t f = begin; f < end; ++f) flag[f] = unsound(state, original, static_cast<uint32_t>(f));
    });
    std::vector<uint32_t> list;
    for (size_t f = 0; f < flag.size(); ++f)
        if (flag[f]) list.push_back(static_cast<uint32_t>(f));
    return list;
}

// Wherever smoothing collapsed or folded a triangle, or made two vertices coincide in float32, pulls the
// vertices involved and their one-rings back toward the unsmoothed positions: the weight is halved for
// kHalvingRounds rounds, then dropped. The unsmoothed mesh itself marks nothing, so this always ends.
// The smoothed positions of the vertices the safety pass has moved, saved when each is first moved; the others
// are still in the mesh. Spares a full copy of the smoothed mesh beside the unsmoothed one.
class SmoothedPositions {
public:
    explicit SmoothedPositions(size_t vertex_count) : m_slot(vertex_count, kNone) {}

    /// v's smoothed position; current is v's position in the mesh, which is the smoothed one until v first moves.
    std::array<float, 3> of(uint32_t v, const std::array<float, 3>& current)
    {
        if (m_slot[v] == kNone) {
            m_slot[v] = static_cast<uint32_t>(m_saved.size());
            m_saved.push_back(current);
        }
        return m_saved[m_slot[v]];
    }

private:
    static constexpr uint32_t kNone = UINT32_MAX;
    LargeVector<uint32_t> m_slot;
    std::vector<std::array<float, 3>> m_saved;
};

SmoothingReport makePrintSafe(TriangleMesh& mesh, const OriginalShape& original, const VertexRings& rings,
                              SurfaceState& state, const Progress& progress)
{
    SmoothingReport report;
    const size_t vertex_count = mesh.vertices.size();
    std::vector<uint32_t> unsound_triangles = allUnsound(state, original);
    LargeVector<float> weight(vertex_count, 1.0f);  // below 1 once restored
    SmoothedPositions smoothed(vertex_count);
    std::vector<char> coincident;
    std::vector<uint32_t> bad;
    std::vector<uint32_t> moved;
    constexpr int kHalvingRounds = 6;
    constexpr int kMaxRounds = 64;
    for (int round = 0;; ++round) {
        progress.report(Stage::Smoothing, 1.0);
        bad.clear();
        for (uint32_t f : unsound_triangles)
            for (uint32_t v : mesh.triangles[f]) bad.push_back(v);
        sortUnique(bad);
        // Only a mesh whose triangles are all sound is searched for coincident vertices (the costly part).
        if (bad.empty() && markCoincidentVertices(mesh.vertices, coincident) > 0)
            for (uint32_t v = 0; v < vertex_count; ++v)
                if (coincident[v]) bad.push_back(v);
        if (bad.empty()) break;
        report.safety_rounds = round + 1;
        // Past kMaxRounds every vertex is back at its unsmoothed position; what is still marked (coincident or
        // zero-area input, e.g. from a spacing too fine for float32) is the input's, for the mesh check to report.
        if (round > kMaxRounds) break;
        moved.clear();
        if (round < kMaxRounds) {
            for (uint32_t v : bad) {
                moved.push_back(v);
                for (uint32_t k = rings.start[v]; k < rings.start[v + 1]; ++k) {
                    const uint32_t c = rings.corners[k];
                    moved.push_back(mesh.triangles[c / 3][(c % 3 + 1) % 3]);
                }
            }
            sortUnique(moved);
        } else {
            moved.resize(vertex_count);
            for (uint32_t v = 0; v < vertex_count; ++v) moved[v] = v;
        }
        for (uint32_t v : moved) {
            weight[v] = round < kHalvingRounds ? weight[v] * 0.5f : 0.0f;
            const auto& o = original.positions[v];
            const std::array<float, 3> s = smoothed.of(v, mesh.vertices[v]);
            for (int a = 0; a < 3; ++a) mesh.vertices[v][a] = static_cast<float>(o[a] + weight[v] * (double(s[a]) - o[a]));
        }
        // Every unsound triangle had its vertices moved, so the only candidates are those near moved vertices.
        unsound_triangles.clear();
        for (uint32_t f : state.update(moved))
            if (unsound(state, original, f)) unsound_triangles.push_back(f);
    }
    report.vertices_restored = std::count_if(weight.begin(), weight.end(), [](float w) { return w < 1.0f; });
    return report;
}

}  // namespace

SmoothingOptions defaultSmoothing(SmoothingMethod method)
{
    SmoothingOptions options;
    options.method = method;
    options.iterations = method == SmoothingMethod::Taubin ? 50 : method == SmoothingMethod::Laplacian ? 40 : 0;
    return options;
}

bool parseSmoothingMethod(const std::string& text, SmoothingMethod& method)
{
    if (text == "laplacian") method = SmoothingMethod::Laplacian;
    else if (text == "taubin") method = SmoothingMethod::Taubin;
    else if (text == "none") method = SmoothingMethod::None;
    else return false;
    return true;
}

const char* smoothingMethodName(SmoothingMethod method)
{
    switch (method) {
    case SmoothingMethod::Laplacian: return "laplacian";
    case SmoothingMethod::Taubin: return "taubin";
    case SmoothingMethod::None: break;
    }
    return "none";
}

SmoothingReport smoothMesh(TriangleMesh& mesh, const SmoothingOptions& options, const Progress& progress,
                           VertexRings* rings_out)
{
    assert(options.iterations >= 0);
    assert(options.lambda > 0.0 && options.lambda <= 1.0);
    if (options.method == SmoothingMethod::None || options.iterations == 0 || mesh.vertices.empty()) return {};
    assert(options.method != SmoothingMethod::Taubin || options.mu < 0.0);
    VertexRings rings = buildRingStarts(mesh);  // the corners are filled for the safety pass, after the sweeps
    SweepRings sweep_rings = buildSweepRings(mesh, rings);
    LargeVector<Float4> a(mesh.vertices.size());
    sweep_rings.forEachBlock([&](int64_t first, int64_t last) {
        for (int64_t i = first; i < last; ++i) {
            const auto& p = mesh.vertices[sweep_rings.vertex[size_t(i)]];
            a[size_t(i)] = Float4{p[0], p[1], p[2], 0};
        }
    });
    LargeVector<Float4> b(a.size());
    const auto lambda = static_cast<float>(options.lambda);
    const auto mu = static_cast<float>(options.mu);
    for (int i = 0; i < options.iterations; ++i) {
        progress.report(Stage::Smoothing, 0.95 * static_cast<double>(i) / options.iterations);
        umbrellaStep(sweep_rings, rings.start, a, b, lambda);
        if (options.method == SmoothingMethod::Taubin) umbrellaStep(sweep_rings, rings.start, b, a, mu);
        else std::swap(a, b);
    }
    // Freed, not just cleared (`b = {}` would keep the capacity): the safety pass below is the stage's peak.
    b = LargeVector<Float4>();
    sweep_rings.neighbours = LargeVector<uint32_t>();
    fillRingCorners(mesh, rings);
    // mesh.vertices still hold the input: moved to the original (no copy), and a new array takes the smoothed
    // positions.
    SurfaceState state(mesh, rings);
    OriginalShape original{mesh, rings, std::move(mesh.vertices)};
    mesh.vertices = LargeVector<Point>(original.positions.size());  // every element written below
    sweep_rings.forEachBlock([&](int64_t first, int64_t last) {
        for (int64_t i = first; i < last; ++i)
            for (int k = 0; k < 3; ++k) mesh.vertices[sweep_rings.vertex[size_t(i)]][k] = a[size_t(i)][k];
    });
    sweep_rings = SweepRings();
    a = LargeVector<Float4>();
    state.computeAll();
    const SmoothingReport report = makePrintSafe(mesh, original, rings, state, progress);
    if (rings_out != nullptr) *rings_out = std::move(rings);
    return report;
}

}  // namespace fp
