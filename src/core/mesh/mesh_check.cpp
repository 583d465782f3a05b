#include "core/mesh/mesh_check.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <numeric>
#include <vector>

namespace fp {
namespace {

struct DirectedEdge {
    uint64_t key;  // (min << 32) | max
    bool forward;  // traversed min → max
};

int64_t countNonManifoldVertices(const TriangleMesh& mesh, int64_t vertex_count)
{
    // Vertex → triangles (CSR). A manifold vertex's triangles, linked through their shared edges, form one fan.
    std::vector<uint32_t> start(static_cast<size_t>(vertex_count) + 1, 0);
    for (const auto& t : mesh.triangles)
        for (uint32_t v : t) ++start[v + 1];
    std::partial_sum(start.begin(), start.end(), start.begin());
    std::vector<uint32_t> fill(start.begin(), start.end() - 1);
    std::vector<uint32_t> incident(start.back());
    for (uint32_t f = 0; f < mesh.triangles.size(); ++f)
        for (uint32_t v : mesh.triangles[f]) incident[fill[v]++] = f;

    int64_t bad = 0;
    std::vector<std::pair<uint32_t, uint32_t>> link;  // (next, prev) around v, one per incident triangle
    std::vector<char> used;
    for (int64_t v = 0; v < vertex_count; ++v) {
        const uint32_t begin = start[v];
        const uint32_t end = start[v + 1];
        if (begin == end) continue;
        link.clear();
        for (uint32_t k = begin; k < end; ++k) {
            const auto& t = mesh.triangles[incident[k]];
            const int i = t[0] == v ? 0 : t[1] == v ? 1 : 2;
            link.emplace_back(t[(i + 1) % 3], t[(i + 2) % 3]);
        }
        // Walk the fan from the first triangle: follow next → the triangle whose prev equals it.
        used.assign(link.size(), 0);
        size_t visited = 1;
        used[0] = 1;
        uint32_t current = link[0].first;
        for (;;) {
            size_t found = link.size();
            for (size_t j = 0; j < link.size(); ++j)
                if (!used[j] && link[j].second == current) {
                    found = j;
                    break;
                }
            if (found == link.size()) break;
            used[found] = 1;
            ++visited;
            current = link[found].first;
        }
        if (visited != link.size()) ++bad;
    }
    return bad;
}

uint32_t findRoot(std::vector<uint32_t>& parent, uint32_t v)
{
    while (parent[v] != v) {
        parent[v] = parent[parent[v]];
        v = parent[v];
    }
    return v;
}

}  // namespace

bool MeshCheck::printable() const { return problems().empty(); }

std::string MeshCheck::problems() const
{
    std::string text;
    auto add = [&](int64_t n, const char* what) {
        if (n == 0) return;
        if (!text.empty()) text += "; ";
        text += std::to_string(n) + " " + what;
    };
    if (triangle_count == 0) return "the mesh is empty";
    add(boundary_edges, "boundary edges (holes)");
    add(nonmanifold_edges, "non-manifold edges");
    add(nonmanifold_vertices, "non-manifold vertices");
    add(misoriented_edges, "inconsistently oriented edges");
    add(degenerate_triangles, "degenerate triangles");
    if (shell_count > 1) add(shell_count, "separate shells (expected 1)");
    if (misoriented_edges == 0 && volume_mm3 <= 0.0) {
        if (!text.empty()) text += "; ";
        text += "normals point inward (negative volume)";
    }
    return text;
}

std::string MeshCheck::summary() const
{
    char buffer[256];
    std::snprintf(buffer, sizeof buffer, "%s, %s, %s, %lld shell%s, Euler %lld, %.1f cm3, %.1f x %.1f x %.1f mm",
                  watertight() ? "watertight" : "NOT watertight", manifold() ? "2-manifold" : "NOT manifold",
                  oriented() ? "outward-oriented" : "NOT oriented", static_cast<long long>(shell_count),
                  shell_count == 1 ? "" : "s", static_cast<long long>(euler_characteristic), volume_mm3 / 1000.0,
                  static_cast<double>(max[0] - min[0]), static_cast<double>(max[1] - min[1]),
                  static_cast<double>(max[2] - min[2]));
    std::string text = buffer;
    if (degenerate_triangles > 0) text += ", " + std::to_string(degenerate_triangles) + " degenerate triangles";
    return text;
}

MeshCheck checkMesh(const TriangleMesh& mesh)
{
    MeshCheck check;
    check.triangle_count = static_cast<int64_t>(mesh.triangles.size());
    if (mesh.triangles.empty()) return check;
    const auto vertex_total = static_cast<uint32_t>(mesh.vertices.size());

    std::vector<DirectedEdge> edges;
    edges.reserve(mesh.triangles.size() * 3);
    std::vector<char> referenced(vertex_total, 0);
    double volume6 = 0.0;
    for (const auto& t : mesh.triangles) {
        for (int i = 0; i < 3; ++i) {
            const uint32_t a = t[i];
            const uint32_t b = t[(i + 1) % 3];
            referenced[a] = 1;
            const uint32_t lo = std::min(a, b);
            const uint32_t hi = std::max(a, b);
            edges.push_back({(uint64_t{lo} << 32) | hi, a < b});
        }
        const auto& p = mesh.vertices[t[0]];
        const auto& q = mesh.vertices[t[1]];
        const auto& r = mesh.vertices[t[2]];
        const double u[3] = {double(q[0]) - p[0], double(q[1]) - p[1], double(q[2]) - p[2]};
        const double w[3] = {double(r[0]) - p[0], double(r[1]) - p[1], double(r[2]) - p[2]};
        const double n[3] = {u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]};
        const double twice_area = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
        check.area_mm2 += 0.5 * twice_area;
        if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2] || twice_area == 0.0) ++check.degenerate_triangles;
        volume6 += double(p[0]) * (double(q[1]) * r[2] - double(q[2]) * r[1]) -
                   double(p[1]) * (double(q[0]) * r[2] - double(q[2]) * r[0]) +
                   double(p[2]) * (double(q[0]) * r[1] - double(q[1]) * r[0]);
    }
    check.volume_mm3 = volume6 / 6.0;

    std::sort(edges.begin(), edges.end(), [](const DirectedEdge& a, const DirectedEdge& b) { return a.key < b.key; });
    for (size_t i = 0; i < edges.size();) {
        size_t j = i;
        int forward = 0;
        while (j < edges.size() && edges[j].key == edges[i].key) forward += edges[j++].forward;
        const size_t uses = j - i;
        ++check.edge_count;
        if (uses == 1) ++check.boundary_edges;
        else if (uses > 2) ++check.nonmanifold_edges;
        else if (forward != 1) ++check.misoriented_edges;
        i = j;
    }

    std::vector<uint32_t> parent(vertex_total);
    std::iota(parent.begin(), parent.end(), 0u);
    for (const auto& t : mesh.triangles)
        for (int i = 1; i < 3; ++i) {
            const uint32_t a = findRoot(parent, t[0]);
            const uint32_t b = findRoot(parent, t[i]);
            if (a != b) parent[std::max(a, b)] = std::min(a, b);
        }
    bool first = true;
    for (uint32_t v = 0; v < vertex_total; ++v) {
        if (!referenced[v]) continue;
        ++check.vertex_count;
        if (findRoot(parent, v) == v) ++check.shell_count;
        for (int a = 0; a < 3; ++a) {
            const float c = mesh.vertices[v][a];
            check.min[a] = first ? c : std::min(check.min[a], c);
            check.max[a] = first ? c : std::max(check.max[a], c);
        }
        first = false;
    }
    check.euler_characteristic = check.vertex_count - check.edge_count + check.triangle_count;
    check.nonmanifold_vertices = countNonManifoldVertices(mesh, vertex_total);
    return check;
}

TriangleMesh weldByPosition(const TriangleMesh& mesh)
{
    std::vector<uint32_t> order(mesh.vertices.size());
    std::iota(order.begin(), order.end(), 0u);
    auto bits = [&](uint32_t i) {
        std::array<uint32_t, 3> b{};
        std::memcpy(b.data(), mesh.vertices[i].data(), sizeof b);
        return b;
    };
    std::sort(order.begin(), order.end(), [&](uint32_t a, uint32_t b) { return bits(a) < bits(b); });
    TriangleMesh welded;
    std::vector<uint32_t> remap(mesh.vertices.size());
    for (size_t k = 0; k < order.size(); ++k) {
        if (k == 0 || bits(order[k]) != bits(order[k - 1])) welded.vertices.push_back(mesh.vertices[order[k]]);
        remap[order[k]] = static_cast<uint32_t>(welded.vertices.size() - 1);
    }
    welded.triangles.reserve(mesh.triangles.size());
    for (const auto& t : mesh.triangles) welded.triangles.push_back({remap[t[0]], remap[t[1]], remap[t[2]]});
    return welded;
}

}  // namespace fp
