#include "core/mesh/polygon_triangulation.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace fp {
namespace {

struct Node {
    Point2 p;
    uint32_t index = 0;  // vertex number through the rings
    int prev = -1;
    int next = -1;
};

// Twice the signed area of (o, a, b): positive when the turn o → a → b is counter-clockwise.
double cross(const Point2& o, const Point2& a, const Point2& b)
{
    return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
}

bool samePoint(const Point2& a, const Point2& b) { return a.x == b.x && a.y == b.y; }

bool insideClosed(const Point2& r, const Point2& a, const Point2& b, const Point2& c)
{
    return cross(a, b, r) >= 0.0 && cross(b, c, r) >= 0.0 && cross(c, a, r) >= 0.0;
}

class EarClipper {
public:
    // Links the ring as a circular list; returns its first node.
    int addRing(const std::vector<Point2>& ring, uint32_t first_index)
    {
        const int first = static_cast<int>(m_nodes.size());
        const int n = static_cast<int>(ring.size());
        for (int i = 0; i < n; ++i)
            m_nodes.push_back({ring[i], first_index + static_cast<uint32_t>(i), first + (i + n - 1) % n, first + (i + 1) % n});
        return first;
    }

    // Splices the hole ring (starting at hole_first) into the merged ring that outer_node is on. False when no
    // bridge is found (the hole is not inside, or touches the boundary).
    bool bridgeHole(int outer_node, int hole_first)
    {
        int m = hole_first;
        for (int v = m_nodes[hole_first].next; v != hole_first; v = m_nodes[v].next)
            if (m_nodes[v].p.x > m_nodes[m].p.x || (m_nodes[v].p.x == m_nodes[m].p.x && m_nodes[v].p.y < m_nodes[m].p.y))
                m = v;
        const int target = findBridgeTarget(outer_node, m_nodes[m].p);
        if (target < 0) return false;
        splice(target, m);
        return true;
    }

    // Clips ears until one triangle is left. False when it gets stuck (a degenerate ring).
    bool clip(int start, std::vector<std::array<uint32_t, 3>>& triangles)
    {
        int count = 1;
        for (int v = m_nodes[start].next; v != start; v = m_nodes[v].next) ++count;
        int ear = start;
        int tried = 0;
        while (count > 3) {
            const int a = m_nodes[ear].prev;
            const int c = m_nodes[ear].next;
            if (isEar(a, ear, c)) {
                triangles.push_back({m_nodes[a].index, m_nodes[ear].index, m_nodes[c].index});
                m_nodes[a].next = c;
                m_nodes[c].prev = a;
                --count;
                ear = c;
                tried = 0;
                continue;
            }
            ear = c;
            if (++tried > count) return false;
        }
        const int a = m_nodes[ear].prev;
        const int c = m_nodes[ear].next;
        if (!(cross(m_nodes[a].p, m_nodes[ear].p, m_nodes[c].p) > 0.0)) return false;
        triangles.push_back({m_nodes[a].index, m_nodes[ear].index, m_nodes[c].index});
        return true;
    }

private:
    bool isEar(int a, int b, int c) const
    {
        const Point2& pa = m_nodes[a].p;
        const Point2& pb = m_nodes[b].p;
        const Point2& pc = m_nodes[c].p;
        if (!(cross(pa, pb, pc) > 0.0)) return false;
        const double x0 = std::min({pa.x, pb.x, pc.x});
        const double x1 = std::max({pa.x, pb.x, pc.x});
        const double y0 = std::min({pa.y, pb.y, pc.y});
        const double y1 = std::max({pa.y, pb.y, pc.y});
        for (int v = m_nodes[c].next; v != a; v = m_nodes[v].next) {
            const Point2& r = m_nodes[v].p;
            if (r.x < x0 || r.x > x1 || r.y < y0 || r.y > y1) continue;
            // Bridge ends appear twice; the copy at a corner is the corner itself, not a point inside.
            if (samePoint(r, pa) || samePoint(r, pb) || samePoint(r, pc)) continue;
            if (insideClosed(r, pa, pb, pc)) return false;
        }
        return true;
    }

    // Whether direction d from node v points into the polygon's interior (left of the boundary) at v.
    bool wedgeContains(int v, const Point2& d) const
    {
        const Point2& o = m_nodes[v].p;
        const Point2& a = m_nodes[m_nodes[v].prev].p;
        const Point2& b = m_nodes[m_nodes[v].next].p;
        const Point2 target{o.x + d.x, o.y + d.y};
        const bool after_next = cross(o, b, target) > 0.0;  // counter-clockwise of the outgoing edge
        const bool before_prev = cross(o, target, a) > 0.0; // clockwise of the incoming edge (reversed)
        if (cross(a, o, b) >= 0.0) return after_next && before_prev;  // convex corner
        return after_next || before_prev;                              // reflex corner
    }

    // The node M bridges to: cast a ray along +x from m to the nearest boundary edge that has the interior on
    // its -x side, then take the visible vertex closest in angle to the ray (Eberly's method).
    int findBridgeTarget(int outer_node, const Point2& m) const
    {
        double best_x = INFINITY;
        int edge = -1;
        int v = outer_node;
        do {
            const int w = m_nodes[v].next;
            const Point2& p = m_nodes[v].p;
            const Point2& q = m_nodes[w].p;
            if (p.y < q.y && p.y <= m.y && m.y <= q.y) {
                const double x = p.x + (m.y - p.y) * (q.x - p.x) / (q.y - p.y);
                if (x > m.x && x < best_x) {
                    best_x = x;
                    edge = v;
                }
            }
            v = w;
        } while (v != outer_node);
        if (edge < 0) return -1;
        const int q_node = m_nodes[edge].next;
        const Point2 hit{best_x, m.y};
        int candidate = m_nodes[edge].p.x >= m_nodes[q_node].p.x ? edge : q_node;
        if (samePoint(m_nodes[q_node].p, hit)) candidate = q_node;
        if (samePoint(m_nodes[edge].p, hit)) candidate = edge;
        if (!samePoint(m_nodes[candidate].p, hit)) {
            // Vertices inside the triangle (m, hit, candidate) hide the candidate; the one nearest the ray is visible.
            const Point2 c = m_nodes[candidate].p;
            const bool below = c.y < m.y;
            const Point2& t1 = below ? c : hit;
            const Point2& t2 = below ? hit : c;
            double best_tan = INFINITY;
            double best_dist = INFINITY;
            v = outer_node;
            do {
                const Point2& r = m_nodes[v].p;
                if (!samePoint(r, c) && r.x > m.x && insideClosed(r, m, t1, t2)) {
                    const double tan = std::abs(r.y - m.y) / (r.x - m.x);
                    const double dist = (r.x - m.x) * (r.x - m.x) + (r.y - m.y) * (r.y - m.y);
                    if (tan < best_tan || (tan == best_tan && dist < best_dist)) {
                        best_tan = tan;
                        best_dist = dist;
                        candidate = v;
                    }
                }
                v = m_nodes[v].next;
            } while (v != outer_node);
        }
        // A position may hold two nodes (an earlier bridge's ends): take the one whose interior faces m.
        const Point2 target = m_nodes[candidate].p;
        const Point2 d{m.x - target.x, m.y - target.y};
        v = outer_node;
        do {
            if (samePoint(m_nodes[v].p, target) && wedgeContains(v, d)) return v;
            v = m_nodes[v].next;
        } while (v != outer_node);
        return candidate;
    }

    // outer: … P → Pn …; hole: … Mp → M → Mn …  becomes  P → M → Mn … Mp → M' → P' → Pn.
    void splice(int p, int m)
    {
        const int p_next = m_nodes[p].next;
        const int m_prev = m_nodes[m].prev;
        const int m2 = static_cast<int>(m_nodes.size());
        const int p2 = m2 + 1;
        m_nodes.push_back({m_nodes[m].p, m_nodes[m].index, m_prev, p2});
        m_nodes.push_back({m_nodes[p].p, m_nodes[p].index, m2, p_next});
        m_nodes[p].next = m;
        m_nodes[m].prev = p;
        m_nodes[m_prev].next = m2;
        m_nodes[p_next].prev = p2;
    }

    std::vector<Node> m_nodes;
};

double triangleArea2(const std::vector<Point2>& points, const std::array<uint32_t, 3>& t)
{
    return cross(points[t[0]], points[t[1]], points[t[2]]);
}

}  // namespace

double ringArea2(const std::vector<Point2>& ring)
{
    double sum = 0.0;
    for (size_t i = 0, n = ring.size(); i < n; ++i) {
        const Point2& a = ring[i];
        const Point2& b = ring[(i + 1) % n];
        sum += a.x * b.y - a.y * b.x;
    }
    return sum;
}

std::vector<std::array<uint32_t, 3>> triangulatePolygon(const std::vector<std::vector<Point2>>& rings)
{
    std::vector<std::array<uint32_t, 3>> triangles;
    if (rings.empty() || ringArea2(rings[0]) <= 0.0) return triangles;
    EarClipper clipper;
    std::vector<Point2> points;
    std::vector<int> firsts;
    std::vector<double> max_x;
    for (const auto& ring : rings) {
        if (ring.size() < 3) return triangles;
        firsts.push_back(clipper.addRing(ring, static_cast<uint32_t>(points.size())));
        points.insert(points.end(), ring.begin(), ring.end());
        double x = -INFINITY;
        for (const Point2& p : ring) x = std::max(x, p.x);
        max_x.push_back(x);
    }
    // Holes from right to left, so a bridge never crosses a hole not yet merged (it runs to the right).
    std::vector<size_t> holes(rings.size() - 1);
    std::iota(holes.begin(), holes.end(), size_t{1});
    std::stable_sort(holes.begin(), holes.end(), [&](size_t a, size_t b) { return max_x[a] > max_x[b]; });
    for (const size_t h : holes) {
        if (ringArea2(rings[h]) >= 0.0) return triangles;
        if (!clipper.bridgeHole(firsts[0], firsts[h])) return triangles;
    }
    if (!clipper.clip(firsts[0], triangles)) {
        triangles.clear();
        return triangles;
    }
    // The triangles must tile the polygon exactly: positive, and their areas summing to the rings' (no overlap).
    double expected = 0.0;
    double scale = 0.0;
    for (const auto& ring : rings) {
        expected += ringArea2(ring);
        scale += std::abs(ringArea2(ring));
    }
    double sum = 0.0;
    for (const auto& t : triangles) {
        const double a = triangleArea2(points, t);
        if (!(a > 0.0)) {
            triangles.clear();
            return triangles;
        }
        sum += a;
    }
    if (!(std::abs(sum - expected) <= 1e-9 * scale)) triangles.clear();
    return triangles;
}

}  // namespace fp
