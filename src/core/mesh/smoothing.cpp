#include "core/mesh/smoothing.h"

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <cstring>
#include <numeric>
#include <vector>

#include "core/parallel_for.h"

namespace fp {
namespace {

using Vec3 = std::array<double, 3>;

// Neighbours of each vertex (CSR). In a closed oriented manifold every edge a–b appears exactly once as the
// directed edge a → b, so the directed triangle edges list each neighbour once.
struct Adjacency {
    std::vector<uint32_t> start;
    std::vector<uint32_t> neighbours;
};

Adjacency buildAdjacency(const TriangleMesh& mesh)
{
    Adjacency adjacency;
    adjacency.start.assign(mesh.vertices.size() + 1, 0);
    for (const auto& t : mesh.triangles)
        for (int i = 0; i < 3; ++i) ++adjacency.start[t[i] + 1];
    std::partial_sum(adjacency.start.begin(), adjacency.start.end(), adjacency.start.begin());
    std::vector<uint32_t> fill(adjacency.start.begin(), adjacency.start.end() - 1);
    adjacency.neighbours.resize(adjacency.start.back());
    for (const auto& t : mesh.triangles)
        for (int i = 0; i < 3; ++i) adjacency.neighbours[fill[t[i]]++] = t[(i + 1) % 3];
    return adjacency;
}

void umbrellaStep(const Adjacency& adjacency, const std::vector<Vec3>& in, std::vector<Vec3>& out, double factor)
{
    parallelFor(static_cast<int64_t>(in.size()), [&](int64_t begin, int64_t end) {
        for (int64_t v = begin; v < end; ++v) {
            const uint32_t first = adjacency.start[v];
            const uint32_t last = adjacency.start[v + 1];
            if (first == last) {
                out[v] = in[v];
                continue;
            }
            Vec3 sum{0, 0, 0};
            for (uint32_t k = first; k < last; ++k) {
                const Vec3& n = in[adjacency.neighbours[k]];
                sum[0] += n[0];
                sum[1] += n[1];
                sum[2] += n[2];
            }
            const double inv = 1.0 / static_cast<double>(last - first);
            for (int a = 0; a < 3; ++a) out[v][a] = in[v][a] + factor * (sum[a] * inv - in[v][a]);
        }
    });
}

Vec3 normalOf(const std::array<float, 3>& p, const std::array<float, 3>& q, const std::array<float, 3>& r)
{
    const double u[3] = {double(q[0]) - p[0], double(q[1]) - p[1], double(q[2]) - p[2]};
    const double w[3] = {double(r[0]) - p[0], double(r[1]) - p[1], double(r[2]) - p[2]};
    return {u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]};
}

double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

// Per-triangle normals (unnormalised) and, per triangle, the summed normals of the triangles around it.
// Buffers are reused across the safety rounds, so a round allocates nothing.
struct NormalScratch {
    std::vector<Vec3> normals;
    std::vector<Vec3> around;
    std::vector<Vec3> vertex_normals;
    std::vector<char> unsound;
};

void surfaceNormals(const TriangleMesh& mesh, NormalScratch& scratch)
{
    const auto triangle_count = static_cast<int64_t>(mesh.triangles.size());
    scratch.normals.resize(mesh.triangles.size());
    scratch.around.resize(mesh.triangles.size());
    scratch.vertex_normals.assign(mesh.vertices.size(), Vec3{0, 0, 0});
    parallelFor(triangle_count, [&](int64_t begin, int64_t end) {
        for (int64_t f = begin; f < end; ++f) {
            const auto& t = mesh.triangles[f];
            scratch.normals[f] = normalOf(mesh.vertices[t[0]], mesh.vertices[t[1]], mesh.vertices[t[2]]);
        }
    });
    for (size_t f = 0; f < mesh.triangles.size(); ++f)
        for (uint32_t v : mesh.triangles[f])
            for (int a = 0; a < 3; ++a) scratch.vertex_normals[v][a] += scratch.normals[f][a];
    parallelFor(triangle_count, [&](int64_t begin, int64_t end) {
        for (int64_t f = begin; f < end; ++f) {
            Vec3 sum{0, 0, 0};
            for (uint32_t v : mesh.triangles[f])
                for (int a = 0; a < 3; ++a) sum[a] += scratch.vertex_normals[v][a] - scratch.normals[f][a];
            scratch.around[f] = sum;
        }
    });
}

// Marks vertices of triangles that smoothing collapsed (area below 1/1000 of the unsmoothed triangle's) or
// folded over (normal against the surrounding surface's, where the unsmoothed triangle was not), and vertices
// that share their exact float32 position with another vertex (searched only once no triangle is unsound).
// The unsmoothed mesh itself marks nothing, so pulling vertices back always ends. Returns how many were marked.
int64_t markUnsafeVertices(const TriangleMesh& smoothed, const std::vector<Vec3>& original_normals,
                           const std::vector<char>& original_folded, NormalScratch& scratch, std::vector<char>& bad)
{
    bad.assign(smoothed.vertices.size(), 0);
    surfaceNormals(smoothed, scratch);
    scratch.unsound.assign(smoothed.triangles.size(), 0);
    parallelFor(static_cast<int64_t>(smoothed.triangles.size()), [&](int64_t begin, int64_t end) {
        for (int64_t f = begin; f < end; ++f) {
            const Vec3& n = scratch.normals[f];
            const bool collapsed = dot(n, n) <= 1e-6 * dot(original_normals[f], original_normals[f]);
            const bool folded = !original_folded[f] && dot(n, scratch.around[f]) <= 0.0;
            scratch.unsound[f] = collapsed || folded;
        }
    });
    for (size_t f = 0; f < smoothed.triangles.size(); ++f)
        if (scratch.unsound[f])
            for (uint32_t v : smoothed.triangles[f]) bad[v] = 1;
    const auto marked = std::count(bad.begin(), bad.end(), 1);
    if (marked > 0) return marked;
    // Only a mesh whose triangles are all sound is searched for coincident vertices (a sort: the costly part).
    std::vector<uint32_t> order(smoothed.vertices.size());
    std::iota(order.begin(), order.end(), 0u);
    auto bits = [&](uint32_t i) {
        std::array<uint32_t, 3> b{};
        std::memcpy(b.data(), smoothed.vertices[i].data(), sizeof b);
        return b;
    };
    std::sort(order.begin(), order.end(), [&](uint32_t a, uint32_t b) { return bits(a) < bits(b); });
    for (size_t k = 1; k < order.size(); ++k)
        if (bits(order[k]) == bits(order[k - 1])) bad[order[k]] = bad[order[k - 1]] = 1;
    return std::count(bad.begin(), bad.end(), 1);
}

SmoothingReport makePrintSafe(TriangleMesh& mesh, const TriangleMesh& original, const std::vector<Vec3>& smoothed,
                              const Adjacency& adjacency, const Progress& progress)
{
    SmoothingReport report;
    NormalScratch scratch;
    surfaceNormals(original, scratch);
    const std::vector<Vec3> original_normals = scratch.normals;
    std::vector<char> original_folded(original.triangles.size());
    for (size_t f = 0; f < original_folded.size(); ++f)
        original_folded[f] = dot(scratch.normals[f], scratch.around[f]) <= 0.0;

    std::vector<float> weight(mesh.vertices.size(), 1.0f);
    std::vector<char> bad;
    std::vector<char> touched;
    std::vector<char> restored(mesh.vertices.size(), 0);
    constexpr int kHalvingRounds = 6;
    constexpr int kMaxRounds = 64;
    for (int round = 0;; ++round) {
        progress.report("smoothing", 1.0);
        if (markUnsafeVertices(mesh, original_normals, original_folded, scratch, bad) == 0) break;
        report.safety_rounds = round + 1;
        // Past kMaxRounds every vertex is back at its unsmoothed position; what is still marked (coincident or
        // zero-area input, e.g. from a spacing too fine for float32) is the input's, for the mesh check to report.
        if (round > kMaxRounds) break;
        // Pull back each unsafe vertex and its one-ring: halve the smoothing weight, then drop it altogether.
        touched.assign(bad.size(), 0);
        for (size_t v = 0; v < bad.size(); ++v) {
            if (!bad[v] && round < kMaxRounds) continue;
            touched[v] = 1;
            for (uint32_t k = adjacency.start[v]; k < adjacency.start[v + 1]; ++k) touched[adjacency.neighbours[k]] = 1;
        }
        for (size_t v = 0; v < touched.size(); ++v) {
            if (!touched[v]) continue;
            weight[v] = round < kHalvingRounds ? weight[v] * 0.5f : 0.0f;
            restored[v] = 1;
            const auto& o = original.vertices[v];
            for (int a = 0; a < 3; ++a)
                mesh.vertices[v][a] = static_cast<float>(o[a] + weight[v] * (smoothed[v][a] - o[a]));
        }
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
    const Adjacency adjacency = buildAdjacency(mesh);
    std::vector<Vec3> a(mesh.vertices.size());
    for (size_t v = 0; v < a.size(); ++v) a[v] = {mesh.vertices[v][0], mesh.vertices[v][1], mesh.vertices[v][2]};
    std::vector<Vec3> b(a.size());
    for (int i = 0; i < options.iterations; ++i) {
        progress.report("smoothing", 0.95 * static_cast<double>(i) / options.iterations);
        umbrellaStep(adjacency, a, b, options.lambda);
        if (options.method == SmoothingMethod::Taubin) umbrellaStep(adjacency, b, a, options.mu);
        else std::swap(a, b);
    }
    const TriangleMesh original = mesh;
    for (size_t v = 0; v < a.size(); ++v)
        for (int k = 0; k < 3; ++k) mesh.vertices[v][k] = static_cast<float>(a[v][k]);
    return makePrintSafe(mesh, original, a, adjacency, progress);
}

}  // namespace fp
