#include "core/mesh/decimation.h"

#include <meshoptimizer.h>

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <thread>

#include "core/mesh/mesh_check.h"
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

// Sum of squared distances to a set of planes n·x + d = 0 (|n| = 1): the upper triangle of the 4×4 matrix.
struct Quadric {
    std::array<double, 10> q{};  // xx xy xz xd yy yz yd zz zd dd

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
        v[0] = (r0 * (e * i - f * f) - b * (r1 * i - f * r2) + c * (r1 * f - e * r2)) / det;
        v[1] = (a * (r1 * i - f * r2) - r0 * (b * i - f * c) + c * (b * r2 - r1 * c)) / det;
        v[2] = (a * (e * r2 - r1 * f) - b * (b * r2 - r1 * c) + r0 * (b * f - e * c)) / det;
        return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]);
    }
};

// What the pass sorts: 16 bytes, the position recomputed for the few edges tried.
struct EdgeKey {
    double cost;
    uint32_t a, b;
};

struct Candidate {
    double cost;
    uint32_t a, b;  // a < b; b collapses into a
    Vec3 position;
};

double quality(const Vec3& p0, const Vec3& p1, const Vec3& p2, double& area2)
{
    const Vec3 n = cross(sub(p1, p0), sub(p2, p0));
    area2 = std::sqrt(dot(n, n));
    const double edges = dot(sub(p1, p0), sub(p1, p0)) + dot(sub(p2, p1), sub(p2, p1)) + dot(sub(p0, p2), sub(p0, p2));
    return edges > 0.0 ? 2.0 * std::sqrt(3.0) * area2 / edges : 0.0;
}

// The quadric edge collapse on a welded closed manifold, in passes: each pass rebuilds the vertex → triangle
// fans, costs every edge, and collapses the cheapest edges whose one-rings no earlier collapse of the pass
// touched (so every fan it reads is current).
class QuadricCollapser {
public:
    QuadricCollapser(const TriangleMesh& mesh, double max_error)
        : m_positions(mesh.vertices.size()), m_quadrics(mesh.vertices.size()),
          m_normals(mesh.vertices.size(), Vec3{0, 0, 0}), m_triangles(mesh.triangles),
          m_alive(mesh.triangles.size(), 1), m_alive_count(static_cast<int64_t>(mesh.triangles.size())),
          m_max_cost(max_error * max_error), m_touched(mesh.vertices.size(), 0), m_changed(mesh.vertices.size(), 0)
    {
        for (size_t v = 0; v < mesh.vertices.size(); ++v)
            for (int k = 0; k < 3; ++k) m_positions[v][k] = mesh.vertices[v][k];
        for (const auto& t : m_triangles) {
            Vec3 n = cross(sub(m_positions[t[1]], m_positions[t[0]]), sub(m_positions[t[2]], m_positions[t[0]]));
            const double length = std::sqrt(dot(n, n));
            if (!(length > 0.0)) continue;
            for (const uint32_t v : t)
                for (int k = 0; k < 3; ++k) m_normals[v][k] += n[k];  // area-weighted: n is not yet unit
            for (double& c : n) c /= length;
            Quadric plane;
            plane.addPlane(n, -dot(n, m_positions[t[0]]));
            for (const uint32_t v : t) m_quadrics[v].add(plane);
        }
    }

    void run(int64_t target, const Progress& progress)
    {
        m_start = m_alive_count;
        while (m_alive_count > target) {
            progress.report(kStage, doneFraction(target));
            if (runPass(target, progress) == 0) break;
        }
    }

    int64_t aliveCount() const { return m_alive_count; }
    double doneFraction(int64_t target) const
    {
        return std::min(1.0, double(m_start - m_alive_count) / double(std::max<int64_t>(1, m_start - target)));
    }
    double worstCost() const { return m_worst_cost; }

    TriangleMesh result() const
    {
        TriangleMesh out;
        std::vector<uint32_t> remap(m_positions.size(), UINT32_MAX);
        for (size_t t = 0; t < m_triangles.size(); ++t)
            if (m_alive[t])
                for (const uint32_t v : m_triangles[t]) remap[v] = 0;
        for (size_t v = 0; v < remap.size(); ++v) {
            if (remap[v] == UINT32_MAX) continue;
            remap[v] = static_cast<uint32_t>(out.vertices.size());
            const Vec3& p = m_positions[v];
            out.vertices.push_back({static_cast<float>(p[0]), static_cast<float>(p[1]), static_cast<float>(p[2])});
        }
        out.triangles.reserve(static_cast<size_t>(m_alive_count));
        for (size_t t = 0; t < m_triangles.size(); ++t)
            if (m_alive[t]) {
                const auto& tri = m_triangles[t];
                out.triangles.push_back({remap[tri[0]], remap[tri[1]], remap[tri[2]]});
            }
        return out;
    }

private:
    void buildFans()
    {
        m_fan_start.assign(m_positions.size() + 1, 0);
        for (size_t t = 0; t < m_triangles.size(); ++t)
            if (m_alive[t])
                for (const uint32_t v : m_triangles[t]) ++m_fan_start[v + 1];
        std::partial_sum(m_fan_start.begin(), m_fan_start.end(), m_fan_start.begin());
        m_fans.resize(m_fan_start.back());
        std::vector<uint32_t> fill(m_fan_start.begin(), m_fan_start.end() - 1);
        for (size_t t = 0; t < m_triangles.size(); ++t)
            if (m_alive[t])
                for (const uint32_t v : m_triangles[t]) m_fans[fill[v]++] = static_cast<uint32_t>(t);
    }

    bool cost(uint32_t a, uint32_t b, Candidate& candidate) const
    {
        Quadric q = m_quadrics[a];
        q.add(m_quadrics[b]);
        const Vec3& pa = m_positions[a];
        const Vec3& pb = m_positions[b];
        const Vec3 mid = lerp(pa, pb, 0.5);
        const double edge2 = dot(sub(pb, pa), sub(pb, pa));
        Vec3 best = mid;
        double best_cost = q.evaluate(mid);
        Vec3 v{};
        // The minimiser counts only when it lies near the edge: far away means an ill-posed, nearly flat quadric.
        if (q.minimiser(v) && dot(sub(v, mid), sub(v, mid)) <= edge2) {
            const double c = q.evaluate(v);
            if (c < best_cost) best = v, best_cost = c;
        }
        for (const Vec3* end : {&pa, &pb}) {
            const double c = q.evaluate(*end);
            if (c < best_cost) best = *end, best_cost = c;
        }
        best_cost = std::max(0.0, best_cost);
        if (!(best_cost <= m_max_cost)) return false;
        candidate = {best_cost, a, b, best};
        return true;
    }

    bool linkConditionHolds(uint32_t a, uint32_t b) const
    {
        std::array<uint32_t, 64> ring_a{};
        size_t na = 0;
        for (uint32_t i = m_fan_start[a]; i < m_fan_start[a + 1]; ++i)
            for (const uint32_t v : m_triangles[m_fans[i]])
                if (v != a) {
                    if (na == ring_a.size()) return false;  // a vertex of valence > 32: leave it alone
                    ring_a[na++] = v;
                }
        std::sort(ring_a.begin(), ring_a.begin() + na);
        na = static_cast<size_t>(std::unique(ring_a.begin(), ring_a.begin() + na) - ring_a.begin());
        std::array<uint32_t, 2> opposite{};
        int shared = 0;
        for (uint32_t i = m_fan_start[b]; i < m_fan_start[b + 1]; ++i) {
            const auto& t = m_triangles[m_fans[i]];
            const bool has_a = t[0] == a || t[1] == a || t[2] == a;
            if (has_a) {
                if (shared == 2) return false;
                opposite[shared++] = t[0] != a && t[0] != b ? t[0] : t[1] != a && t[1] != b ? t[1] : t[2];
            }
        }
        if (shared != 2) return false;
        // Common neighbours of a and b must be exactly the two vertices opposite the edge.
        for (uint32_t i = m_fan_start[b]; i < m_fan_start[b + 1]; ++i)
            for (const uint32_t v : m_triangles[m_fans[i]]) {
                if (v == b || v == a || v == opposite[0] || v == opposite[1]) continue;
                if (std::binary_search(ring_a.begin(), ring_a.begin() + na, v)) return false;
            }
        // And the edge between them must not lie in both links (a tetrahedron would fold flat).
        const auto hasTriangleWith = [&](uint32_t centre, uint32_t x, uint32_t y) {
            for (uint32_t i = m_fan_start[centre]; i < m_fan_start[centre + 1]; ++i) {
                const auto& t = m_triangles[m_fans[i]];
                const bool hx = t[0] == x || t[1] == x || t[2] == x;
                const bool hy = t[0] == y || t[1] == y || t[2] == y;
                if (hx && hy) return true;
            }
            return false;
        };
        return !(hasTriangleWith(a, opposite[0], opposite[1]) && hasTriangleWith(b, opposite[0], opposite[1]));
    }

    // No surviving triangle around a or b may flip, degenerate or turn into a sliver when both move to p.
    bool shapesHold(uint32_t a, uint32_t b, const Vec3& p) const
    {
        const Vec3 merged{m_normals[a][0] + m_normals[b][0], m_normals[a][1] + m_normals[b][1],
                          m_normals[a][2] + m_normals[b][2]};
        for (const uint32_t centre : {a, b}) {
            for (uint32_t i = m_fan_start[centre]; i < m_fan_start[centre + 1]; ++i) {
                const auto& t = m_triangles[m_fans[i]];
                const bool has_a = t[0] == a || t[1] == a || t[2] == a;
                const bool has_b = t[0] == b || t[1] == b || t[2] == b;
                if (has_a && has_b) continue;  // removed by the collapse
                std::array<Vec3, 3> before{}, after{};
                for (int k = 0; k < 3; ++k) {
                    before[k] = m_positions[t[k]];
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
                    const Vec3& original = t[k] == centre ? merged : m_normals[t[k]];
                    if (!(dot(n1, original) > kMinNormalCosine * area1 * std::sqrt(dot(original, original)))) return false;
                }
            }
        }
        return true;
    }

    void collapse(const Candidate& c, std::vector<uint32_t>& touched_stamp, uint32_t stamp)
    {
        for (const uint32_t centre : {c.a, c.b})
            for (uint32_t i = m_fan_start[centre]; i < m_fan_start[centre + 1]; ++i)
                for (const uint32_t v : m_triangles[m_fans[i]]) touched_stamp[v] = stamp;
        for (uint32_t i = m_fan_start[c.b]; i < m_fan_start[c.b + 1]; ++i) {
            const uint32_t t = m_fans[i];
            auto& tri = m_triangles[t];
            if (tri[0] == c.a || tri[1] == c.a || tri[2] == c.a) {
                m_alive[t] = 0;
                --m_alive_count;
            } else {
                for (uint32_t& v : tri)
                    if (v == c.b) v = c.a;
            }
        }
        m_positions[c.a] = c.position;
        m_changed[c.a] = stamp;
        m_quadrics[c.a].add(m_quadrics[c.b]);
        for (int k = 0; k < 3; ++k) m_normals[c.a][k] += m_normals[c.b][k];
        m_worst_cost = std::max(m_worst_cost, c.cost);
    }

    int64_t runPass(int64_t target, const Progress& progress)
    {
        buildFans();
        // An edge costs the same as last pass when neither end changed since; it need not be costed again when
        // one end had only edges over the bound then. Costing runs in parallel; the sort by (cost, a, b) makes
        // the order independent of the thread count.
        const uint32_t previous = m_stamp;
        const auto count = static_cast<int64_t>(m_triangles.size());
        const int64_t hardware = std::max<int64_t>(1, std::thread::hardware_concurrency());
        const int64_t chunk = std::max<int64_t>(65536, (count + hardware - 1) / hardware);
        std::vector<std::vector<EdgeKey>> found(static_cast<size_t>((count + chunk - 1) / chunk));
        parallelFor(static_cast<int64_t>(found.size()), [&](int64_t first, int64_t last) {
            for (int64_t part = first; part < last; ++part) {
                std::vector<EdgeKey>& out = found[static_cast<size_t>(part)];
                out.reserve(static_cast<size_t>(chunk));
                for (int64_t t = part * chunk; t < std::min(count, (part + 1) * chunk); ++t) {
                    if ((t & 0xFFFF) == 0 && progress.cancelled()) return;  // report() below throws
                    if (!m_alive[static_cast<size_t>(t)]) continue;
                    const auto& tri = m_triangles[static_cast<size_t>(t)];
                    for (int k = 0; k < 3; ++k) {
                        const uint32_t a = tri[k], b = tri[(k + 1) % 3];
                        if (a > b) continue;
                        const bool unchanged = m_changed[a] != previous && m_changed[b] != previous;
                        if (previous > 0 && unchanged && (m_expensive[a] || m_expensive[b])) continue;
                        Candidate c{};
                        if (cost(a, b, c)) out.push_back({c.cost, a, b});
                    }
                }
            }
        }, 1);
        progress.report(kStage, doneFraction(target));
        m_candidates.clear();
        size_t total = 0;
        for (const auto& part : found) total += part.size();
        m_candidates.reserve(total);
        for (const auto& part : found) m_candidates.insert(m_candidates.end(), part.begin(), part.end());
        m_expensive.assign(m_positions.size(), 1);
        for (const EdgeKey& c : m_candidates) m_expensive[c.a] = m_expensive[c.b] = 0;
        std::sort(m_candidates.begin(), m_candidates.end(), [](const EdgeKey& x, const EdgeKey& y) {
            return x.cost != y.cost ? x.cost < y.cost : x.a != y.a ? x.a < y.a : x.b < y.b;
        });
        const std::vector<EdgeKey>& candidates = m_candidates;
        ++m_stamp;
        int64_t collapsed = 0;
        for (size_t i = 0; i < candidates.size() && m_alive_count > target; ++i) {
            if ((i & 0xFFFF) == 0 && progress.cancelled()) progress.report(kStage, 0.0);
            const EdgeKey& key = candidates[i];
            if (m_touched[key.a] == m_stamp || m_touched[key.b] == m_stamp) continue;
            if (m_alive_count <= 4 || !linkConditionHolds(key.a, key.b)) continue;
            Candidate c{};
            cost(key.a, key.b, c);  // the position again: the same arithmetic gives the same answer
            if (!shapesHold(c.a, c.b, c.position)) continue;
            collapse(c, m_touched, m_stamp);
            ++collapsed;
        }
        return collapsed;
    }

    std::vector<Vec3> m_positions;
    std::vector<Quadric> m_quadrics;
    std::vector<Vec3> m_normals;  ///< sum of the original area-weighted normals of the vertices merged into each
    std::vector<std::array<uint32_t, 3>> m_triangles;
    std::vector<uint8_t> m_alive;
    int64_t m_alive_count;
    double m_max_cost;
    double m_worst_cost = 0.0;
    std::vector<uint32_t> m_fan_start;
    std::vector<uint32_t> m_fans;
    std::vector<uint32_t> m_touched;  ///< pass stamp: in the one-ring of a collapse of that pass
    std::vector<uint32_t> m_changed;  ///< pass stamp: moved and merged in that pass
    std::vector<uint8_t> m_expensive; ///< every edge of the vertex was over the bound when last costed
    std::vector<EdgeKey> m_candidates;
    int64_t m_start = 0;
    uint32_t m_stamp = 0;
};

// Drops vertices no triangle uses, keeping the order of the rest.
TriangleMesh compact(const std::vector<std::array<float, 3>>& vertices, const std::vector<unsigned int>& indices)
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
        QuadricCollapser collapser(mesh, options.max_error);
        collapser.run(options.target_triangles, progress);
        out = collapser.result();
        report.output_triangles = collapser.aliveCount();
        report.error_estimate = std::sqrt(collapser.worstCost());
        progress.report(kStage, 1.0);
        // The invariants keep the mesh printable; this guard keeps a bug from ever costing the user the print.
        const MeshCheck check = checkMesh(out);
        if (!check.printable()) {
            report.output_triangles = report.input_triangles;
            report.error_estimate = 0.0;
            report.reason = "decimation broke the mesh (" + check.problems() + "); the mesh was kept as it was";
            return mesh;
        }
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
