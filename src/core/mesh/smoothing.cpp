#include "core/mesh/smoothing.h"

#include <algorithm>
#include <array>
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

// The one-ring of each vertex as the vertex that follows it in each incident triangle, in triangle order. In
// a closed oriented manifold every edge a–b appears exactly once as the directed edge a → b, so this lists each
// neighbour once. Shares VertexRings::start.
LargeVector<uint32_t> followingVertices(const TriangleMesh& mesh, const VertexRings& rings)
{
    LargeVector<uint32_t> next(rings.corners.size());
    parallelFor(static_cast<int64_t>(next.size()), [&](int64_t begin, int64_t end) {
        for (int64_t k = begin; k < end; ++k) {
            const uint32_t c = rings.corners[k];
            next[k] = mesh.triangles[c / 3][(c % 3 + 1) % 3];
        }
    });
    return next;
}

// One Jacobi sweep of the umbrella operator: out = in + factor (mean of neighbours − in). Each vertex reads only
// `in`, so the result is the same for any thread count.
void umbrellaStep(const VertexRings& rings, const LargeVector<uint32_t>& next, const LargeVector<Float4>& in,
                  LargeVector<Float4>& out, float factor)
{
    parallelFor(static_cast<int64_t>(in.size()), [&](int64_t begin, int64_t end) {
        for (int64_t v = begin; v < end; ++v) {
            const uint32_t first = rings.start[v];
            const uint32_t last = rings.start[v + 1];
            if (first == last) {
                out[v] = in[v];
                continue;
            }
            Float4 sum = {0, 0, 0, 0};
            if (last - first == 6) {
                // Two thirds of a marching-tetrahedra surface's vertices have six neighbours: unrolled, in the
                // same order as the loop (the same sums bit for bit), without its mispredicted exit. ~7 % faster.
                const uint32_t* n = next.data() + first;
                sum += in[n[0]];
                sum += in[n[1]];
                sum += in[n[2]];
                sum += in[n[3]];
                sum += in[n[4]];
                sum += in[n[5]];
            } else {
                for (uint32_t k = first; k < last; ++k) sum += in[next[k]];
            }
            const float inv = 1.0f / static_cast<float>(last - first);
            out[v] = in[v] + factor * (sum * inv - in[v]);
        }
    }, 1 << 14);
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

// The normals of v's triangles summed in ring order (in double), kept in float: a vertex normal of the safety pass.
Point summedNormal(const TriangleMesh& mesh, const Point* positions, const VertexRings& rings, uint32_t v)
{
    Vec3 sum{0, 0, 0};
    for (uint32_t k = rings.start[v]; k < rings.start[v + 1]; ++k) {
        const Vec3 n = triangleNormal(mesh, positions, rings.corners[k] / 3);
        for (int a = 0; a < 3; ++a) sum[a] += n[a];
    }
    return {static_cast<float>(sum[0]), static_cast<float>(sum[1]), static_cast<float>(sum[2])};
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

    void computeAll()
    {
        parallelFor(static_cast<int64_t>(m_vertex_normals.size()), [&](int64_t begin, int64_t end) {
            for (int64_t v = begin; v < end; ++v) updateVertexNormal(static_cast<uint32_t>(v));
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
    parallelFor(state.triangleCount(), [&](int64_t begin, int64_t end) {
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
    VertexRings rings = buildVertexRings(mesh);
    LargeVector<uint32_t> next = followingVertices(mesh, rings);
    rings.corners = LargeVector<uint32_t>();  // the sweeps need only start and next; refilled for the safety pass
    LargeVector<Float4> a(mesh.vertices.size());
    for (size_t v = 0; v < a.size(); ++v) a[v] = Float4{mesh.vertices[v][0], mesh.vertices[v][1], mesh.vertices[v][2], 0};
    LargeVector<Float4> b(a.size());
    const auto lambda = static_cast<float>(options.lambda);
    const auto mu = static_cast<float>(options.mu);
    for (int i = 0; i < options.iterations; ++i) {
        progress.report(Stage::Smoothing, 0.95 * static_cast<double>(i) / options.iterations);
        umbrellaStep(rings, next, a, b, lambda);
        if (options.method == SmoothingMethod::Taubin) umbrellaStep(rings, next, b, a, mu);
        else std::swap(a, b);
    }
    // Freed, not just cleared (`b = {}` would keep the capacity): the safety pass below is the stage's peak.
    b = LargeVector<Float4>();
    next = LargeVector<uint32_t>();
    fillRingCorners(mesh, rings);
    // mesh.vertices still hold the input: kept as the original, then replaced by the smoothed positions.
    SurfaceState state(mesh, rings);
    const OriginalShape original{mesh, rings, {mesh.vertices.begin(), mesh.vertices.end()}};
    for (size_t v = 0; v < a.size(); ++v)
        for (int k = 0; k < 3; ++k) mesh.vertices[v][k] = a[v][k];
    a = LargeVector<Float4>();
    state.computeAll();
    const SmoothingReport report = makePrintSafe(mesh, original, rings, state, progress);
    if (rings_out != nullptr) *rings_out = std::move(rings);
    return report;
}

}  // namespace fp
