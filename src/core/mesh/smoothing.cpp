#include "core/mesh/smoothing.h"

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <cstring>
#include <vector>

#include "core/mesh/mesh_check.h"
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
std::vector<uint32_t> followingVertices(const TriangleMesh& mesh, const VertexRings& rings)
{
    std::vector<uint32_t> next(rings.corners.size());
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
void umbrellaStep(const VertexRings& rings, const std::vector<uint32_t>& next, const std::vector<Float4>& in,
                  std::vector<Float4>& out, float factor)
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
            for (uint32_t k = first; k < last; ++k) sum += in[next[k]];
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

// The safety pass's view of a mesh: per-triangle normals (unnormalised) and per-vertex sums of them. A triangle
// is unsound when smoothing collapsed it (area below 1/1000 of the unsmoothed triangle's) or folded it over
// (normal against the summed normals of the triangles around it, where the unsmoothed triangle was not).
// After vertices move, only the triangles within two rings of them are recomputed; every value is computed by
// the same expression, in the same order, as a full pass would, so incremental and full agree bit for bit.
class SurfaceState {
public:
    SurfaceState(const TriangleMesh& mesh, const VertexRings& rings)
        : m_mesh(mesh), m_rings(rings), m_normals(mesh.triangles.size()), m_vertex_normals(mesh.vertices.size()),
          m_triangle_stamp(mesh.triangles.size(), 0), m_vertex_stamp(mesh.vertices.size(), 0)
    {
    }

    void computeAll()
    {
        parallelFor(triangleCount(), [&](int64_t begin, int64_t end) {
            for (int64_t f = begin; f < end; ++f) updateNormal(static_cast<uint32_t>(f));
        });
        parallelFor(static_cast<int64_t>(m_vertex_normals.size()), [&](int64_t begin, int64_t end) {
            for (int64_t v = begin; v < end; ++v) updateVertexNormal(static_cast<uint32_t>(v));
        });
    }

    /// Recomputes what depends on the moved vertices; returns the triangles whose soundness may have changed.
    const std::vector<uint32_t>& update(const std::vector<uint32_t>& moved)
    {
        ++m_epoch;
        m_triangles.clear();
        for (uint32_t v : moved) addIncident(v, m_triangles);
        for (uint32_t f : m_triangles) updateNormal(f);
        m_vertices.clear();
        for (uint32_t f : m_triangles)
            for (uint32_t v : m_mesh.triangles[f])
                if (m_vertex_stamp[v] != m_epoch) {
                    m_vertex_stamp[v] = m_epoch;
                    m_vertices.push_back(v);
                }
        for (uint32_t v : m_vertices) updateVertexNormal(v);
        ++m_epoch;
        m_triangles.clear();
        for (uint32_t v : m_vertices) addIncident(v, m_triangles);
        return m_triangles;
    }

    const Vec3& normal(uint32_t f) const { return m_normals[f]; }
    /// The summed normals of the triangles that share a vertex with f (f counted once per shared vertex).
    Vec3 around(uint32_t f) const
    {
        Vec3 sum{0, 0, 0};
        for (uint32_t v : m_mesh.triangles[f])
            for (int a = 0; a < 3; ++a) sum[a] += m_vertex_normals[v][a] - m_normals[f][a];
        return sum;
    }
    int64_t triangleCount() const { return static_cast<int64_t>(m_normals.size()); }

private:
    void updateNormal(uint32_t f)
    {
        const auto& t = m_mesh.triangles[f];
        m_normals[f] = normalOf(m_mesh.vertices[t[0]], m_mesh.vertices[t[1]], m_mesh.vertices[t[2]]);
    }
    void updateVertexNormal(uint32_t v)
    {
        Vec3 sum{0, 0, 0};
        for (uint32_t k = m_rings.start[v]; k < m_rings.start[v + 1]; ++k)
            for (int a = 0; a < 3; ++a) sum[a] += m_normals[m_rings.corners[k] / 3][a];
        m_vertex_normals[v] = sum;
    }
    void addIncident(uint32_t v, std::vector<uint32_t>& out)
    {
        for (uint32_t k = m_rings.start[v]; k < m_rings.start[v + 1]; ++k) {
            const uint32_t f = m_rings.corners[k] / 3;
            if (m_triangle_stamp[f] == m_epoch) continue;
            m_triangle_stamp[f] = m_epoch;
            out.push_back(f);
        }
    }

    const TriangleMesh& m_mesh;
    const VertexRings& m_rings;
    std::vector<Vec3> m_normals;
    std::vector<Vec3> m_vertex_normals;
    std::vector<uint32_t> m_triangle_stamp;
    std::vector<uint32_t> m_vertex_stamp;
    uint32_t m_epoch = 0;
    std::vector<uint32_t> m_triangles;
    std::vector<uint32_t> m_vertices;
};

// What the unsmoothed mesh looked like, per triangle: its squared doubled area and whether it was folded already.
struct OriginalShape {
    std::vector<double> area_squared;
    std::vector<char> folded;
};

OriginalShape originalShape(const SurfaceState& state)
{
    OriginalShape shape;
    shape.area_squared.resize(static_cast<size_t>(state.triangleCount()));
    shape.folded.resize(shape.area_squared.size());
    parallelFor(state.triangleCount(), [&](int64_t begin, int64_t end) {
        for (int64_t f = begin; f < end; ++f) {
            const auto t = static_cast<uint32_t>(f);
            shape.area_squared[f] = dot(state.normal(t), state.normal(t));
            shape.folded[f] = dot(state.normal(t), state.around(t)) <= 0.0;
        }
    });
    return shape;
}

bool unsound(const SurfaceState& state, const OriginalShape& original, uint32_t f)
{
    const Vec3& n = state.normal(f);
    const bool collapsed = dot(n, n) <= 1e-6 * original.area_squared[f];
    const bool folded = !original.folded[f] && dot(n, state.around(f)) <= 0.0;
    return collapsed || folded;
}

// The unsound triangles among all (in ascending order).
std::vector<uint32_t> allUnsound(const SurfaceState& state, const OriginalShape& original)
{
    std::vector<char> flag(static_cast<size_t>(state.triangleCount()));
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
SmoothingReport makePrintSafe(TriangleMesh& mesh, const std::vector<std::array<float, 3>>& original,
                              const std::vector<Float4>& smoothed, const VertexRings& rings,
                              const std::vector<uint32_t>& next, const OriginalShape& original_shape,
                              SurfaceState& state, const Progress& progress)
{
    SmoothingReport report;
    const size_t vertex_count = mesh.vertices.size();
    std::vector<uint32_t> unsound_triangles = allUnsound(state, original_shape);
    std::vector<float> weight(vertex_count, 1.0f);
    std::vector<char> restored(vertex_count, 0);
    std::vector<uint32_t> mark(vertex_count, 0);  // round + 1 where marked bad or touched in that round
    std::vector<uint32_t> touch(vertex_count, 0);
    std::vector<char> coincident;
    std::vector<uint32_t> bad;
    std::vector<uint32_t> moved;
    constexpr int kHalvingRounds = 6;
    constexpr int kMaxRounds = 64;
    for (int round = 0;; ++round) {
        progress.report("smoothing", 1.0);
        const auto stamp = static_cast<uint32_t>(round + 1);
        bad.clear();
        for (uint32_t f : unsound_triangles)
            for (uint32_t v : mesh.triangles[f])
                if (mark[v] != stamp) {
                    mark[v] = stamp;
                    bad.push_back(v);
                }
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
        auto touchVertex = [&](uint32_t v) {
            if (touch[v] == stamp) return;
            touch[v] = stamp;
            moved.push_back(v);
        };
        if (round < kMaxRounds) {
            for (uint32_t v : bad) {
                touchVertex(v);
                for (uint32_t k = rings.start[v]; k < rings.start[v + 1]; ++k) touchVertex(next[k]);
            }
        } else {
            for (uint32_t v = 0; v < vertex_count; ++v) touchVertex(v);
        }
        for (uint32_t v : moved) {
            weight[v] = round < kHalvingRounds ? weight[v] * 0.5f : 0.0f;
            restored[v] = 1;
            const auto& o = original[v];
            for (int a = 0; a < 3; ++a)
                mesh.vertices[v][a] = static_cast<float>(o[a] + weight[v] * (double(smoothed[v][a]) - o[a]));
        }
        // Every unsound triangle had its vertices moved, so the only candidates are those near moved vertices.
        unsound_triangles.clear();
        for (uint32_t f : state.update(moved))
            if (unsound(state, original_shape, f)) unsound_triangles.push_back(f);
    }
    report.vertices_restored = std::count(restored.begin(), restored.end(), 1);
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

SmoothingReport smoothMesh(TriangleMesh& mesh, const SmoothingOptions& options, const Progress& progress)
{
    assert(options.iterations >= 0);
    assert(options.lambda > 0.0 && options.lambda <= 1.0);
    if (options.method == SmoothingMethod::None || options.iterations == 0 || mesh.vertices.empty()) return {};
    assert(options.method != SmoothingMethod::Taubin || options.mu < 0.0);
    const VertexRings rings = buildVertexRings(mesh);
    const std::vector<uint32_t> next = followingVertices(mesh, rings);
    std::vector<Float4> a(mesh.vertices.size());
    for (size_t v = 0; v < a.size(); ++v) a[v] = Float4{mesh.vertices[v][0], mesh.vertices[v][1], mesh.vertices[v][2], 0};
    std::vector<Float4> b(a.size());
    const auto lambda = static_cast<float>(options.lambda);
    const auto mu = static_cast<float>(options.mu);
    for (int i = 0; i < options.iterations; ++i) {
        progress.report("smoothing", 0.95 * static_cast<double>(i) / options.iterations);
        umbrellaStep(rings, next, a, b, lambda);
        if (options.method == SmoothingMethod::Taubin) umbrellaStep(rings, next, b, a, mu);
        else std::swap(a, b);
    }
    b = {};
    SurfaceState state(mesh, rings);
    state.computeAll();
    const OriginalShape original_shape = originalShape(state);
    const std::vector<std::array<float, 3>> original = mesh.vertices;
    for (size_t v = 0; v < a.size(); ++v)
        for (int k = 0; k < 3; ++k) mesh.vertices[v][k] = a[v][k];
    state.computeAll();
    return makePrintSafe(mesh, original, a, rings, next, original_shape, state, progress);
}

}  // namespace fp
