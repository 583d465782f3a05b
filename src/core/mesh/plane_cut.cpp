#include "core/mesh/plane_cut.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <cstdio>
#include <optional>
#include <string>
#include <unordered_map>

#include "core/error.h"
#include "core/mesh/mesh_check.h"
#include "core/mesh/polygon_triangulation.h"
#include "core/mesh/vec3.h"

namespace fp {
namespace {

constexpr Stage kStage = Stage::Cut;
constexpr const char* kField = "cut plane";
constexpr double kPi = 3.14159265358979323846;

Vec3 add(const Vec3& a, const Vec3& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
Vec3 mul(const Vec3& a, double s) { return {a[0] * s, a[1] * s, a[2] * s}; }
Vec3 normalized(const Vec3& a) { return mul(a, 1.0 / std::sqrt(dot(a, a))); }
Vec3 toVec(const std::array<float, 3>& v) { return {v[0], v[1], v[2]}; }

// The plane with a right-handed in-plane basis: e1 × e2 = n, so a loop is counter-clockwise seen from +n.
struct PlaneFrame {
    Vec3 origin;
    Vec3 n, e1, e2;
};

PlaneFrame makeFrame(const Vec3& origin, const Vec3& normal)
{
    PlaneFrame f{origin, normalized(normal), {}, {}};
    const size_t least = std::abs(f.n[0]) <= std::abs(f.n[1]) && std::abs(f.n[0]) <= std::abs(f.n[2]) ? 0
                         : std::abs(f.n[1]) <= std::abs(f.n[2])                                        ? 1
                                                                                                       : 2;
    Vec3 axis{0, 0, 0};
    axis[least] = 1.0;
    f.e1 = normalized(cross(axis, f.n));
    f.e2 = cross(f.n, f.e1);
    return f;
}

// The mesh cut by one plane, before it is accepted.
struct Attempt {
    TriangleMesh mesh;
    std::vector<char> is_base;  // per triangle
    std::vector<std::pair<uint32_t, int64_t>> caps;  // per outer ring: its first cap triangle, its hole count
    int64_t removed_triangles = 0;
};

enum class Miss { None, KeepsNothing, CutsNothing };

// Union-find over vertices, joined through triangles: the pieces of a mesh.
uint32_t findRoot(std::vector<uint32_t>& parent, uint32_t v)
{
    while (parent[v] != v) {
        parent[v] = parent[parent[v]];
        v = parent[v];
    }
    return v;
}

class Cutter {
public:
    Cutter(const TriangleMesh& mesh, const PlaneFrame& frame, double eps) : m_mesh(mesh), m_frame(frame), m_eps(eps) {}

    // Classifies the vertices against the plane shifted (along +n, by whole steps of 2 eps) until none lies
    // within eps of it, so every crossing edge has one end clearly on each side.
    Miss classify()
    {
        m_distance.resize(m_mesh.vertices.size());
        for (size_t i = 0; i < m_mesh.vertices.size(); ++i)
            m_distance[i] = dot(sub(toVec(m_mesh.vertices[i]), m_frame.origin), m_frame.n);
        for (int step = 0; step < 64; ++step) {
            const double shift = 2.0 * m_eps * step;
            bool clear = true;
            for (const double d : m_distance)
                if (std::abs(d - shift) < m_eps) {
                    clear = false;
                    break;
                }
            if (clear) {
                m_shift = shift;
                break;
            }
        }
        bool any_kept = false;
        bool any_removed = false;
        for (auto& d : m_distance) {
            d -= m_shift;
            (d > 0.0 ? any_kept : any_removed) = true;
        }
        m_frame.origin = add(m_frame.origin, mul(m_frame.n, m_shift));
        if (!any_kept) return Miss::KeepsNothing;
        if (!any_removed) return Miss::CutsNothing;
        return Miss::None;
    }

    double shift() const { return m_shift; }
    const PlaneFrame& frame() const { return m_frame; }

    // Splits the crossing triangles, caps the loops and keeps the largest piece; nullopt when capping fails.
    std::optional<Attempt> cut(const Progress& progress)
    {
        Attempt out;
        std::vector<uint32_t> remap(m_mesh.vertices.size(), UINT32_MAX);
        for (size_t i = 0; i < m_mesh.vertices.size(); ++i)
            if (m_distance[i] > 0.0) {
                remap[i] = static_cast<uint32_t>(out.mesh.vertices.size());
                out.mesh.vertices.push_back(m_mesh.vertices[i]);
            }
        const uint32_t first_cut_vertex = static_cast<uint32_t>(out.mesh.vertices.size());
        std::vector<uint32_t> loop_next;  // per cut vertex (minus first_cut_vertex): the next one along the cut
        bool broken = false;
        auto link = [&](uint32_t from, uint32_t to) {
            const uint32_t k = from - first_cut_vertex;
            if (loop_next.size() <= k) loop_next.resize(k + 1, UINT32_MAX);
            if (loop_next[k] != UINT32_MAX) broken = true;  // two cut edges leave one point: not a manifold input
            loop_next[k] = to;
        };
        const size_t report_every = std::max<size_t>(1, m_mesh.triangles.size() / 8);
        for (size_t f = 0; f < m_mesh.triangles.size(); ++f) {
            if (f % report_every == 0) progress.report(kStage, 0.6 * static_cast<double>(f) / m_mesh.triangles.size());
            const auto& t = m_mesh.triangles[f];
            const int kept = (m_distance[t[0]] > 0.0) + (m_distance[t[1]] > 0.0) + (m_distance[t[2]] > 0.0);
            if (kept == 0) {
                ++out.removed_triangles;
                continue;
            }
            if (kept == 3) {
                out.mesh.triangles.push_back({remap[t[0]], remap[t[1]], remap[t[2]]});
                continue;
            }
            // a is the lone vertex on its side; a, b, c in winding order.
            int i = 0;
            while ((m_distance[t[i]] > 0.0) != (kept == 1)) ++i;
            const uint32_t a = t[i];
            const uint32_t b = t[(i + 1) % 3];
            const uint32_t c = t[(i + 2) % 3];
            const uint32_t pab = cutPoint(a, b, out.mesh);
            const uint32_t pca = cutPoint(c, a, out.mesh);
            if (kept == 1) {  // a kept: triangle a, pab, pca; the cut runs pab → pca
                out.mesh.triangles.push_back({remap[a], pab, pca});
                link(pab, pca);
            } else {  // b, c kept: quad b, c, pca, pab; the cut runs pca → pab
                out.mesh.triangles.push_back({remap[b], remap[c], pca});
                out.mesh.triangles.push_back({remap[b], pca, pab});
                link(pca, pab);
            }
        }
        out.is_base.assign(out.mesh.triangles.size(), 0);
        if (broken || loop_next.size() != out.mesh.vertices.size() - first_cut_vertex) return std::nullopt;
        progress.report(kStage, 0.6);
        if (!cap(loop_next, first_cut_vertex, out)) return std::nullopt;
        progress.report(kStage, 0.8);
        return out;
    }

private:
    // The point where edge (u, v) crosses the plane, shared by both triangles of the edge.
    uint32_t cutPoint(uint32_t u, uint32_t v, TriangleMesh& out)
    {
        const uint64_t key = (uint64_t{std::min(u, v)} << 32) | std::max(u, v);
        const auto [it, inserted] = m_cut_points.try_emplace(key, static_cast<uint32_t>(out.vertices.size()));
        if (!inserted) return it->second;
        const uint32_t lo = std::min(u, v);
        const uint32_t hi = std::max(u, v);
        const double dl = m_distance[lo];
        const double dh = m_distance[hi];
        const Vec3 pl = toVec(m_mesh.vertices[lo]);
        const Vec3 ph = toVec(m_mesh.vertices[hi]);
        Vec3 p = add(pl, mul(sub(ph, pl), dl / (dl - dh)));
        p = sub(p, mul(m_frame.n, dot(sub(p, m_frame.origin), m_frame.n)));  // exactly onto the plane
        out.vertices.push_back({static_cast<float>(p[0]), static_cast<float>(p[1]), static_cast<float>(p[2])});
        const Vec3 q = sub(p, m_frame.origin);
        m_plane_points.push_back({dot(q, m_frame.e1), dot(q, m_frame.e2)});
        return it->second;
    }

    // Chains the cut into loops, nests holes in their rings, triangulates each ring and adds the cap.
    bool cap(const std::vector<uint32_t>& loop_next, uint32_t first, Attempt& out) const
    {
        std::vector<std::vector<uint32_t>> loops;
        std::vector<char> seen(loop_next.size(), 0);
        for (uint32_t s = 0; s < loop_next.size(); ++s) {
            if (seen[s]) continue;
            std::vector<uint32_t> loop;
            for (uint32_t v = s; !seen[v]; v = loop_next[v] - first) {
                if (loop_next[v] == UINT32_MAX) return false;
                seen[v] = 1;
                loop.push_back(v);
            }
            if (loop_next[loop.back()] - first != s || loop.size() < 3) return false;
            loops.push_back(std::move(loop));
        }
        std::vector<std::vector<Point2>> rings(loops.size());
        std::vector<double> area2(loops.size());
        for (size_t l = 0; l < loops.size(); ++l) {
            for (const uint32_t v : loops[l]) rings[l].push_back(m_plane_points[v]);
            area2[l] = ringArea2(rings[l]);
            if (area2[l] == 0.0) return false;
        }
        // Each hole belongs to the smallest outer ring around it.
        std::vector<std::vector<size_t>> holes_of(loops.size());
        for (size_t h = 0; h < loops.size(); ++h) {
            if (area2[h] > 0.0) continue;
            size_t owner = SIZE_MAX;
            for (size_t o = 0; o < loops.size(); ++o)
                if (area2[o] > 0.0 && contains(rings[o], rings[h][0]) && (owner == SIZE_MAX || area2[o] < area2[owner]))
                    owner = o;
            if (owner == SIZE_MAX) return false;
            holes_of[owner].push_back(h);
        }
        for (size_t o = 0; o < loops.size(); ++o) {
            if (area2[o] < 0.0) continue;
            std::vector<std::vector<Point2>> polygon{rings[o]};
            std::vector<uint32_t> vertex_of(loops[o].begin(), loops[o].end());
            for (const size_t h : holes_of[o]) {
                polygon.push_back(rings[h]);
                vertex_of.insert(vertex_of.end(), loops[h].begin(), loops[h].end());
            }
            const auto triangles = triangulatePolygon(polygon);
            if (triangles.empty()) return false;
            out.caps.emplace_back(static_cast<uint32_t>(out.mesh.triangles.size()),
                                  static_cast<int64_t>(holes_of[o].size()));
            for (const auto& t : triangles) {  // counter-clockwise seen from +n: reversed, the cap faces -n
                out.mesh.triangles.push_back({first + vertex_of[t[0]], first + vertex_of[t[2]], first + vertex_of[t[1]]});
                out.is_base.push_back(1);
            }
        }
        return true;
    }

    static bool contains(const std::vector<Point2>& ring, const Point2& p)
    {
        bool inside = false;
        for (size_t i = 0, j = ring.size() - 1; i < ring.size(); j = i++) {
            const Point2& a = ring[i];
            const Point2& b = ring[j];
            if ((a.y > p.y) != (b.y > p.y) && p.x < a.x + (p.y - a.y) * (b.x - a.x) / (b.y - a.y)) inside = !inside;
        }
        return inside;
    }

    const TriangleMesh& m_mesh;
    PlaneFrame m_frame;
    double m_eps;
    double m_shift = 0.0;
    std::vector<double> m_distance;  // signed, from the shifted plane
    std::unordered_map<uint64_t, uint32_t> m_cut_points;
    std::vector<Point2> m_plane_points;  // per cut vertex, in (e1, e2)
};

// Keeps the piece of largest volume; fills the result's counts. The mesh's unused vertices are dropped.
void keepLargestPiece(Attempt& attempt, PlaneCutResult& result)
{
    TriangleMesh& mesh = attempt.mesh;
    std::vector<uint32_t> parent(mesh.vertices.size());
    std::iota(parent.begin(), parent.end(), 0u);
    for (const auto& t : mesh.triangles) {
        const uint32_t r0 = findRoot(parent, t[0]);
        for (int k = 1; k < 3; ++k) {
            const uint32_t r = findRoot(parent, t[k]);
            if (r != r0) parent[std::max(r, r0)] = std::min(r, r0);
        }
    }
    std::unordered_map<uint32_t, double> volume6;
    std::vector<uint32_t> root_of(mesh.triangles.size());
    for (size_t f = 0; f < mesh.triangles.size(); ++f) {
        const auto& t = mesh.triangles[f];
        root_of[f] = findRoot(parent, t[0]);
        const Vec3 p = toVec(mesh.vertices[t[0]]);
        volume6[root_of[f]] += dot(p, cross(toVec(mesh.vertices[t[1]]), toVec(mesh.vertices[t[2]])));
    }
    uint32_t best = UINT32_MAX;
    for (const auto& [root, v] : volume6)
        if (best == UINT32_MAX || v > volume6[best] || (v == volume6[best] && root < best)) best = root;
    result.dropped_pieces = static_cast<int64_t>(volume6.size()) - 1;
    result.dropped_volume_mm3 = 0.0;
    for (const auto& [root, v] : volume6)
        if (root != best) result.dropped_volume_mm3 += v / 6.0;

    result.base_loops = 0;
    result.base_holes = 0;
    for (const auto& [first_triangle, holes] : attempt.caps)
        if (root_of[first_triangle] == best) {
            result.base_loops += 1 + holes;
            result.base_holes += holes;
        }
    std::vector<uint32_t> remap(mesh.vertices.size(), UINT32_MAX);
    TriangleMesh kept;
    result.base_triangles.clear();
    for (size_t f = 0; f < mesh.triangles.size(); ++f) {
        if (root_of[f] != best) continue;
        std::array<uint32_t, 3> t{};
        for (int k = 0; k < 3; ++k) {
            const uint32_t v = mesh.triangles[f][k];
            if (remap[v] == UINT32_MAX) {
                remap[v] = static_cast<uint32_t>(kept.vertices.size());
                kept.vertices.push_back(mesh.vertices[v]);
            }
            t[k] = remap[v];
        }
        if (attempt.is_base[f]) result.base_triangles.push_back(static_cast<uint32_t>(kept.triangles.size()));
        kept.triangles.push_back(t);
    }
    result.mesh = std::move(kept);
}

// The base's area: the sum of the kept cap triangles'.
void measureBase(PlaneCutResult& result)
{
    const TriangleMesh& mesh = result.mesh;
    double area = 0.0;
    for (const uint32_t f : result.base_triangles) {
        const auto& t = mesh.triangles[f];
        const Vec3 a = toVec(mesh.vertices[t[0]]);
        const Vec3 c = cross(sub(toVec(mesh.vertices[t[1]]), a), sub(toVec(mesh.vertices[t[2]]), a));
        area += 0.5 * std::sqrt(dot(c, c));
    }
    result.base_area_mm2 = area;
}

bool acceptable(const TriangleMesh& mesh)
{
    const MeshCheck check = checkMesh(mesh);
    if (!check.printable()) return false;
    // A slicer welds by float position: no two vertices may share one.
    return weldByPosition(mesh).vertices.size() == mesh.vertices.size();
}

std::string vecText(const Vec3& v)
{
    char text[96];
    std::snprintf(text, sizeof text, "(%.4g, %.4g, %.4g)", v[0], v[1], v[2]);
    return text;
}

}  // namespace

PlaneCutResult cutByPlane(const TriangleMesh& mesh, const CutPlane& plane, const Progress& progress)
{
    const Vec3 point = plane.point;
    const Vec3 normal = plane.normal;
    for (int k = 0; k < 3; ++k)
        if (!std::isfinite(point[k]) || !std::isfinite(normal[k]))
            throw Error("", kField, "the point and the normal must be finite numbers");
    if (!(dot(normal, normal) > 1e-24)) throw Error("", kField, "the normal is zero; give the direction to keep");
    if (mesh.empty()) throw Error("", kField, "the mesh is empty; nothing to cut");
    progress.report(kStage, 0.0);

    float lo[3] = {INFINITY, INFINITY, INFINITY};
    float hi[3] = {-INFINITY, -INFINITY, -INFINITY};
    double largest = 0.0;
    for (const auto& v : mesh.vertices)
        for (int k = 0; k < 3; ++k) {
            lo[k] = std::min(lo[k], v[k]);
            hi[k] = std::max(hi[k], v[k]);
            largest = std::max(largest, std::abs(static_cast<double>(v[k])));
        }
    const double extent = std::max({hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]});
    // Far above float32 resolution of the coordinates, far below anything printable.
    const double eps = std::max(1e-6 * extent, largest * 1e-6);
    const double step = std::max(0.01, 1e-4 * extent);

    const PlaneFrame requested = makeFrame(point, normal);
    // The requested plane, then slightly moved and tilted ones, in a fixed order (deterministic output).
    struct Variant {
        double shift;  // in steps, along n
        int axis;      // 0: none, 1: tilt about e1, 2: about e2
        double tilt_deg;
    };
    const Variant variants[] = {{0, 0, 0},     {1, 0, 0},      {-1, 0, 0},     {0, 1, 0.05},  {0, 2, 0.05},
                                {2, 1, -0.1},  {-2, 2, -0.1},  {3, 1, 0.2},    {-3, 2, 0.2},  {5, 1, -0.3}};
    int attempt_number = 0;
    for (const Variant& variant : variants) {
        ++attempt_number;
        Vec3 n = requested.n;
        if (variant.axis != 0) {  // tilting towards e2 turns n about e1, and the other way round
            const Vec3& towards = variant.axis == 1 ? requested.e2 : requested.e1;
            const double angle = variant.tilt_deg * kPi / 180.0;
            n = normalized(add(mul(n, std::cos(angle)), mul(towards, std::sin(angle))));
        }
        const Vec3 origin = add(requested.origin, mul(requested.n, variant.shift * step));
        Cutter cutter(mesh, makeFrame(origin, n), eps);
        const Miss miss = cutter.classify();
        if (miss != Miss::None) {
            if (attempt_number > 1) continue;
            if (miss == Miss::KeepsNothing)
                throw Error("", kField,
                            "the plane through " + vecText(point) + " keeps nothing: the whole model lies on the side "
                            "opposite the normal " + vecText(normal) + "; flip the normal or move the point");
            throw Error("", kField,
                        "the plane through " + vecText(point) + " with normal " + vecText(normal) +
                            " misses the model: all of it lies on the kept side, so there is nothing to cut");
        }
        std::optional<Attempt> cut = cutter.cut(progress);
        if (!cut) continue;
        PlaneCutResult result;
        result.removed_triangles = cut->removed_triangles;
        keepLargestPiece(*cut, result);
        if (result.base_triangles.empty() || !acceptable(result.mesh)) continue;
        measureBase(result);
        const PlaneFrame& used = cutter.frame();
        result.plane = {used.origin, used.n};
        result.plane_shift_mm = std::abs(dot(sub(used.origin, requested.origin), requested.n));
        result.plane_tilt_deg = std::acos(std::clamp(dot(used.n, requested.n), -1.0, 1.0)) * 180.0 / kPi;
        result.attempts = attempt_number;
        progress.report(kStage, 1.0);
        return result;
    }
    throw Error("", kField,
                "the cut through " + vecText(point) + " could not be capped cleanly, nor on planes moved by up to " +
                    std::to_string(5 * step) + " mm; move the plane a little");
}

}  // namespace fp
