#include "support/mesh_distance.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace fp::test {
namespace {

Point sub(const Point& a, const Point& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
double dot(const Point& a, const Point& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
Point cross(const Point& a, const Point& b)
{
    return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
Point at(const TriangleMesh& mesh, uint32_t v) { return {mesh.vertices[v][0], mesh.vertices[v][1], mesh.vertices[v][2]}; }
Point combine(const Point& a, const Point& ab, double s, const Point& ac, double t)
{
    return {a[0] + s * ab[0] + t * ac[0], a[1] + s * ab[1] + t * ac[1], a[2] + s * ab[2] + t * ac[2]};
}

// Closest point on triangle abc to p, by the Voronoi regions of its vertices, edges and face.
Point closestPoint(const Point& p, const Point& a, const Point& b, const Point& c)
{
    const Point ab = sub(b, a), ac = sub(c, a), ap = sub(p, a);
    const double d1 = dot(ab, ap), d2 = dot(ac, ap);
    if (d1 <= 0 && d2 <= 0) return a;
    const Point bp = sub(p, b);
    const double d3 = dot(ab, bp), d4 = dot(ac, bp);
    if (d3 >= 0 && d4 <= d3) return b;
    const double vc = d1 * d4 - d3 * d2;
    if (vc <= 0 && d1 >= 0 && d3 <= 0) return combine(a, ab, d1 / (d1 - d3), ac, 0.0);
    const Point cp = sub(p, c);
    const double d5 = dot(ab, cp), d6 = dot(ac, cp);
    if (d6 >= 0 && d5 <= d6) return c;
    const double vb = d5 * d2 - d1 * d6;
    if (vb <= 0 && d2 >= 0 && d6 <= 0) return combine(a, ab, 0.0, ac, d2 / (d2 - d6));
    const double va = d3 * d6 - d5 * d4;
    if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {
        const double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
        return {b[0] + w * (c[0] - b[0]), b[1] + w * (c[1] - b[1]), b[2] + w * (c[2] - b[2])};
    }
    const double denominator = 1.0 / (va + vb + vc);
    return combine(a, ab, vb * denominator, ac, vc * denominator);
}

}  // namespace

TriangleGrid::TriangleGrid(const TriangleMesh& mesh) : m_mesh(mesh)
{
    Point lo{1e300, 1e300, 1e300}, hi{-1e300, -1e300, -1e300};
    double edges = 0.0;
    for (const auto& t : mesh.triangles) {
        for (const uint32_t v : t)
            for (int k = 0; k < 3; ++k) {
                lo[k] = std::min(lo[k], double(mesh.vertices[v][k]));
                hi[k] = std::max(hi[k], double(mesh.vertices[v][k]));
            }
        const Point d = sub(at(mesh, t[1]), at(mesh, t[0]));
        edges += std::sqrt(dot(d, d));
    }
    m_cell = std::max(1e-9, 1.5 * edges / std::max<double>(1.0, double(mesh.triangles.size())));
    // Keep the grid within about 8 million cells.
    for (;;) {
        for (int k = 0; k < 3; ++k) m_dims[k] = static_cast<int64_t>((hi[k] - lo[k]) / m_cell) + 1;
        if (m_dims[0] * m_dims[1] * m_dims[2] <= 8'000'000) break;
        m_cell *= 1.5;
    }
    m_origin = lo;
    m_cells.resize(static_cast<size_t>(m_dims[0] * m_dims[1] * m_dims[2]));
    for (uint32_t t = 0; t < mesh.triangles.size(); ++t) {
        std::array<int64_t, 3> c0{}, c1{};
        for (int k = 0; k < 3; ++k) {
            double a = 1e300, b = -1e300;
            for (const uint32_t v : mesh.triangles[t]) {
                a = std::min(a, double(mesh.vertices[v][k]));
                b = std::max(b, double(mesh.vertices[v][k]));
            }
            c0[k] = std::clamp<int64_t>(static_cast<int64_t>((a - m_origin[k]) / m_cell), 0, m_dims[k] - 1);
            c1[k] = std::clamp<int64_t>(static_cast<int64_t>((b - m_origin[k]) / m_cell), 0, m_dims[k] - 1);
        }
        for (int64_t z = c0[2]; z <= c1[2]; ++z)
            for (int64_t y = c0[1]; y <= c1[1]; ++y)
                for (int64_t x = c0[0]; x <= c1[0]; ++x) m_cells[size_t((z * m_dims[1] + y) * m_dims[0] + x)].push_back(t);
    }
}

const std::vector<uint32_t>& TriangleGrid::cell(int64_t x, int64_t y, int64_t z) const
{
    return m_cells[size_t((z * m_dims[1] + y) * m_dims[0] + x)];
}

TriangleGrid::Hit TriangleGrid::nearest(const Point& p) const
{
    std::array<int64_t, 3> home{};
    for (int k = 0; k < 3; ++k)
        home[k] = std::clamp<int64_t>(static_cast<int64_t>(std::floor((p[k] - m_origin[k]) / m_cell)), 0, m_dims[k] - 1);
    Hit best{std::numeric_limits<double>::infinity(), 0};
    const int64_t max_r = std::max({m_dims[0], m_dims[1], m_dims[2]});
    for (int64_t r = 0; r <= max_r; ++r) {
        // Every triangle not yet seen lies outside the box of the shells searched so far.
        double clearance = std::numeric_limits<double>::infinity();
        for (int k = 0; k < 3; ++k) {
            const double lo = m_origin[k] + double(home[k] - r) * m_cell + m_cell;
            const double hi = m_origin[k] + double(home[k] + r) * m_cell;
            clearance = std::min({clearance, p[k] - lo, hi - p[k]});
        }
        if (r > 0 && best.distance <= clearance) break;
        for (int64_t z = home[2] - r; z <= home[2] + r; ++z) {
            if (z < 0 || z >= m_dims[2]) continue;
            for (int64_t y = home[1] - r; y <= home[1] + r; ++y) {
                if (y < 0 || y >= m_dims[1]) continue;
                for (int64_t x = home[0] - r; x <= home[0] + r; ++x) {
                    if (x < 0 || x >= m_dims[0]) continue;
                    if (std::max({std::abs(x - home[0]), std::abs(y - home[1]), std::abs(z - home[2])}) != r) continue;
                    for (const uint32_t t : cell(x, y, z)) {
                        const auto& tri = m_mesh.triangles[t];
                        const Point q = closestPoint(p, at(m_mesh, tri[0]), at(m_mesh, tri[1]), at(m_mesh, tri[2]));
                        const Point d = sub(p, q);
                        const double distance = std::sqrt(dot(d, d));
                        if (distance < best.distance) best = {distance, t};
                    }
                }
            }
        }
    }
    return best;
}

std::vector<Point> surfaceSamples(const TriangleMesh& mesh, int per_triangle, uint64_t seed)
{
    std::vector<Point> points;
    points.reserve(mesh.vertices.size() + mesh.triangles.size() * size_t(per_triangle));
    for (uint32_t v = 0; v < mesh.vertices.size(); ++v) points.push_back(at(mesh, v));
    uint64_t state = seed * 0x9E3779B97F4A7C15ull + 1;
    const auto uniform = [&state] {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        return static_cast<double>(state >> 11) * (1.0 / 9007199254740992.0);
    };
    for (const auto& t : mesh.triangles) {
        const Point a = at(mesh, t[0]), ab = sub(at(mesh, t[1]), a), ac = sub(at(mesh, t[2]), a);
        for (int i = 0; i < per_triangle; ++i) {
            double s = uniform(), u = uniform();
            if (s + u > 1.0) s = 1.0 - s, u = 1.0 - u;
            points.push_back(combine(a, ab, s, ac, u));
        }
    }
    return points;
}

double largestDistance(const std::vector<Point>& points, const TriangleGrid& to)
{
    double worst = 0.0;
    for (const Point& p : points) worst = std::max(worst, to.nearest(p).distance);
    return worst;
}

double hausdorffDistance(const TriangleMesh& a, const TriangleMesh& b, int per_triangle, uint64_t seed)
{
    const TriangleGrid grid_a(a), grid_b(b);
    return std::max(largestDistance(surfaceSamples(a, per_triangle, seed), grid_b),
                    largestDistance(surfaceSamples(b, per_triangle, seed + 1), grid_a));
}

Point triangleNormal(const TriangleMesh& mesh, uint32_t t)
{
    const auto& tri = mesh.triangles[t];
    const Point a = at(mesh, tri[0]);
    Point n = cross(sub(at(mesh, tri[1]), a), sub(at(mesh, tri[2]), a));
    const double length = std::sqrt(dot(n, n));
    if (length > 0.0)
        for (double& c : n) c /= length;
    return n;
}

}  // namespace fp::test
