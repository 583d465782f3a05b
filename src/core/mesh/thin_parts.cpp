#include "core/mesh/thin_parts.h"

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <cstddef>
#include <numeric>
#include <utility>
#include <vector>

#include "core/parallel_for.h"
#include "core/mesh/vec3.h"

namespace fp {
namespace {

constexpr Stage kStage = Stage::Frame;
constexpr double kBaseToleranceMm = 0.05;
constexpr int kLeafSize = 4;

struct BvhNode {
    std::array<float, 3> lo, hi;
    uint32_t first = 0;  // leaf: first index into order; inner: the right child (left child follows this node)
    uint32_t count = 0;  // triangles in a leaf; 0 for an inner node
};

// A closed box in double.
struct Box {
    Vec3 lo, hi;

    static Box empty() { return {{INFINITY, INFINITY, INFINITY}, {-INFINITY, -INFINITY, -INFINITY}}; }
    void add(const Box& other)
    {
        for (int a = 0; a < 3; ++a) {
            lo[a] = std::min(lo[a], other.lo[a]);
            hi[a] = std::max(hi[a], other.hi[a]);
        }
    }
    bool meets(const BvhNode& node) const
    {
        return node.lo[0] <= hi[0] && node.hi[0] >= lo[0] && node.lo[1] <= hi[1] && node.hi[1] >= lo[1] &&
               node.lo[2] <= hi[2] && node.hi[2] >= lo[2];
    }
};

// The box around a ray's segment origin + t dir, t in [0, reach], widened by far more than rounding.
Box segmentBox(const Vec3& origin, const Vec3& dir, double reach)
{
    Box box{};
    for (int a = 0; a < 3; ++a) {
        const double end = origin[a] + reach * dir[a];
        const double margin = 1e-9 * (1.0 + std::max(std::abs(origin[a]), std::abs(end)));
        box.lo[a] = std::min(origin[a], end) - margin;
        box.hi[a] = std::max(origin[a], end) + margin;
    }
    return box;
}

// A bounding-volume hierarchy over the triangles, split at the median centroid on the longest axis.
class Bvh {
public:
    explicit Bvh(const TriangleMesh& mesh) : m_mesh(mesh)
    {
        const size_t n = mesh.triangles.size();
        m_items.resize(n);
        parallelFor(static_cast<int64_t>(n), [&](int64_t begin, int64_t end) {
            for (int64_t f = begin; f < end; ++f) {
                Item& item = m_items[static_cast<size_t>(f)];
                item.triangle = static_cast<uint32_t>(f);
                const auto& t = mesh.triangles[static_cast<size_t>(f)];
                for (int k = 0; k < 3; ++k)
                    item.centroid[k] = (mesh.vertices[t[0]][k] + mesh.vertices[t[1]][k] + mesh.vertices[t[2]][k]) / 3.0f;
            }
        });
        m_nodes.resize(nodeCount(static_cast<uint32_t>(n)));
        // The tree's shape depends only on the triangle count, so every subtree's nodes have a known place: the
        // top levels are split here, the subtrees below them are built on all cores.
        std::vector<Subtree> subtrees;
        splitTop(0, static_cast<uint32_t>(n), 0, 0, subtrees);
        parallelFor(static_cast<int64_t>(subtrees.size()), [&](int64_t begin, int64_t end) {
            for (int64_t i = begin; i < end; ++i) build(subtrees[size_t(i)].begin, subtrees[size_t(i)].end, subtrees[size_t(i)].node);
        }, 1);
        for (auto it = m_top.rbegin(); it != m_top.rend(); ++it) joinChildren(*it);  // deepest first
    }

    /// The triangle at place k of the tree order (leaves left to right: triangles close together in space).
    uint32_t triangleInTreeOrder(size_t k) const { return m_items[k].triangle; }

    /// Appends the leaves whose boxes meet the closed box [lo, hi], in tree order (left to right).
    void leavesMeeting(const Box& box, std::vector<uint32_t>& leaves) const
    {
        thread_local std::vector<uint32_t> stack;
        stack.assign(1, 0);
        while (!stack.empty()) {
            const uint32_t index = stack.back();
            stack.pop_back();
            const BvhNode& node = m_nodes[index];
            if (!box.meets(node)) continue;
            if (node.count != 0) {
                leaves.push_back(index);
                continue;
            }
            stack.push_back(node.first);  // the right child, visited after the left one (which follows this node)
            stack.push_back(index + 1);
        }
    }

    // Nearest hit along origin + t dir, t in (0, t_max), among the triangles of the given leaves (in their order)
    // whose boxes meet `segment` (the segment's box), skipping triangle `skip` and those `ignored` flags.
    double nearestHitAmong(const std::vector<uint32_t>& leaves, const Box& segment, const Vec3& origin, const Vec3& dir,
                           double t_max, uint32_t skip, const std::vector<char>& ignored) const
    {
        const Vec3 inv{1.0 / dir[0], 1.0 / dir[1], 1.0 / dir[2]};
        double best = t_max;
        for (const uint32_t leaf : leaves) {
            const BvhNode& node = m_nodes[leaf];
            if (!segment.meets(node) || !boxHit(node, origin, inv, best)) continue;
            for (uint32_t k = node.first; k < node.first + node.count; ++k) {
                const uint32_t f = m_items[k].triangle;
                if (f == skip || (!ignored.empty() && ignored[f])) continue;
                const double t = hit(f, origin, dir);
                if (t > 0.0 && t < best) best = t;
            }
        }
        return best;
    }

private:
    struct Item {
        std::array<float, 3> centroid;
        uint32_t triangle;
    };
    struct Subtree {
        uint32_t begin, end, node;
    };

    // Nodes of the tree over m triangles: a leaf up to kLeafSize, else a node and its halves (left: m / 2), so
    // N(m) = 1 + N(m / 2) + N(m - m / 2); worked out for m and m + 1 together, in O(log m).
    static std::pair<uint32_t, uint32_t> nodeCounts(uint32_t m)
    {
        static_assert(kLeafSize == 4, "the base cases below");
        if (m + 1 <= kLeafSize) return {1, 1};
        if (m <= kLeafSize) return {1, 3};  // N(5) = 1 + N(2) + N(3)
        const auto [a, b] = nodeCounts(m / 2);  // N(h), N(h + 1) for h = m / 2
        return m % 2 == 0 ? std::pair{1 + 2 * a, 1 + a + b} : std::pair{1 + a + b, 1 + 2 * b};
    }
    static uint32_t nodeCount(uint32_t m) { return nodeCounts(m).first; }

    // Splits the top levels (until there are some 8 subtrees per thread) and lists the subtrees below them.
    void splitTop(uint32_t begin, uint32_t end, uint32_t node, int depth, std::vector<Subtree>& subtrees)
    {
        const int64_t wanted = 8 * threadLimit();
        if (end - begin <= uint32_t{kLeafSize} || (int64_t{1} << depth) >= wanted || end - begin < 4096) {
            subtrees.push_back({begin, end, node});
            return;
        }
        const uint32_t mid = split(begin, end);
        const uint32_t right = node + 1 + nodeCount(mid - begin);
        m_nodes[node].first = right;
        m_top.push_back(node);
        splitTop(begin, mid, node + 1, depth + 1, subtrees);
        splitTop(mid, end, right, depth + 1, subtrees);
    }

    // Orders items [begin, end) so that the half below mid lies below the median centroid on the longest axis
    // of the centroids' box (ties by triangle); returns mid.
    uint32_t split(uint32_t begin, uint32_t end)
    {
        std::array<float, 3> clo{INFINITY, INFINITY, INFINITY}, chi{-INFINITY, -INFINITY, -INFINITY};
        for (uint32_t k = begin; k < end; ++k)
            for (int a = 0; a < 3; ++a) {
                clo[a] = std::min(clo[a], m_items[k].centroid[a]);
                chi[a] = std::max(chi[a], m_items[k].centroid[a]);
            }
        int axis = 0;
        for (int a = 1; a < 3; ++a)
            if (chi[a] - clo[a] > chi[axis] - clo[axis]) axis = a;
        const uint32_t mid = begin + (end - begin) / 2;
        std::nth_element(m_items.begin() + begin, m_items.begin() + mid, m_items.begin() + end,
                         [axis](const Item& a, const Item& b) {
                             return a.centroid[axis] < b.centroid[axis] ||
                                    (a.centroid[axis] == b.centroid[axis] && a.triangle < b.triangle);
                         });
        return mid;
    }

    // Builds the subtree over items [begin, end) at m_nodes[node]: leaves box their triangles, inner nodes
    // their children's boxes (each triangle's vertices are read once, not once per level).
    void build(uint32_t begin, uint32_t end, uint32_t node)
    {
        assert(node + nodeCount(end - begin) <= m_nodes.size());
        if (end - begin <= uint32_t{kLeafSize}) {
            BvhNode leaf{{INFINITY, INFINITY, INFINITY}, {-INFINITY, -INFINITY, -INFINITY}, begin, end - begin};
            for (uint32_t k = begin; k < end; ++k)
                for (const uint32_t v : m_mesh.triangles[m_items[k].triangle])
                    for (int a = 0; a < 3; ++a) {
                        leaf.lo[a] = std::min(leaf.lo[a], m_mesh.vertices[v][a]);
                        leaf.hi[a] = std::max(leaf.hi[a], m_mesh.vertices[v][a]);
                    }
            m_nodes[node] = leaf;
            return;
        }
        const uint32_t mid = split(begin, end);
        build(begin, mid, node + 1);
        const uint32_t right = node + 1 + nodeCount(mid - begin);
        build(mid, end, right);
        m_nodes[node].first = right;
        joinChildren(node);
    }

    // An inner node's box: the union of its children's (its right child index already in first).
    void joinChildren(uint32_t node)
    {
        BvhNode& n = m_nodes[node];
        const BvhNode& left = m_nodes[node + 1];
        const BvhNode& right = m_nodes[n.first];
        for (int a = 0; a < 3; ++a) {
            n.lo[a] = std::min(left.lo[a], right.lo[a]);
            n.hi[a] = std::max(left.hi[a], right.hi[a]);
        }
        n.count = 0;
    }

    static bool boxHit(const BvhNode& node, const Vec3& o, const Vec3& inv, double t_max)
    {
        double t0 = 0.0, t1 = t_max;
        for (int a = 0; a < 3; ++a) {
            double near = (node.lo[a] - o[a]) * inv[a];
            double far = (node.hi[a] - o[a]) * inv[a];
            if (near > far) std::swap(near, far);
            t0 = std::max(t0, near);
            t1 = std::min(t1, far);
            if (t0 > t1) return false;
        }
        return true;
    }

    // Möller–Trumbore; the distance along dir, or -1.
    double hit(uint32_t f, const Vec3& o, const Vec3& dir) const
    {
        const auto& t = m_mesh.triangles[f];
        const Vec3 a{m_mesh.vertices[t[0]][0], m_mesh.vertices[t[0]][1], m_mesh.vertices[t[0]][2]};
        const Vec3 b{m_mesh.vertices[t[1]][0], m_mesh.vertices[t[1]][1], m_mesh.vertices[t[1]][2]};
        const Vec3 c{m_mesh.vertices[t[2]][0], m_mesh.vertices[t[2]][1], m_mesh.vertices[t[2]][2]};
        const Vec3 e1 = sub(b, a);
        const Vec3 e2 = sub(c, a);
        const Vec3 p = cross(dir, e2);
        const double det = dot(e1, p);
        if (std::abs(det) < 1e-18) return -1.0;
        const Vec3 s = sub(o, a);
        const double u = dot(s, p) / det;
        if (u < 0.0 || u > 1.0) return -1.0;
        const Vec3 q = cross(s, e1);
        const double v = dot(dir, q) / det;
        if (v < 0.0 || u + v > 1.0) return -1.0;
        return dot(e2, q) / det;
    }

    const TriangleMesh& m_mesh;
    std::vector<Item> m_items;     ///< triangles in tree order: a leaf holds m_items[first .. first + count)
    std::vector<BvhNode> m_nodes;  ///< depth first: an inner node's left child follows it
    std::vector<uint32_t> m_top;   ///< the inner nodes splitTop() made, parents before children
};

uint32_t findRoot(std::vector<uint32_t>& parent, uint32_t v)
{
    while (parent[v] != v) {
        parent[v] = parent[parent[v]];
        v = parent[v];
    }
    return v;
}

}  // namespace

std::vector<double> inwardThickness(const TriangleMesh& mesh, const ThinPartOptions& options, const Progress& progress)
{
    const size_t n = mesh.triangles.size();
    std::vector<char> on_base;
    if (options.ignore_base) {
        on_base.resize(n);
        for (size_t f = 0; f < n; ++f) {
            float top = 0.0f;
            for (const uint32_t v : mesh.triangles[f]) top = std::max(top, mesh.vertices[v][2]);
            on_base[f] = top <= kBaseToleranceMm;
        }
    }
    const Bvh bvh(mesh);
    progress.report(kStage, 0.2);
    // Rays go in batches of a leaf's worth of consecutive triangles in tree order (close together): one walk down
    // the tree per batch collects the leaves whose boxes meet the box around the batch's ray segments (each widened
    // by far more than rounding), and each ray tests only those, first against its own segment's box. A ray meets
    // a leaf's box only within its segment, so every leaf it meets is among them, tested in tree order: the same
    // hits as a walk from the root per ray, for any batch. On the 300³ phantom a walk per ray made ~48 box tests,
    // most of them cache misses, and took 1.7 times as long.
    std::vector<double> thickness(n, INFINITY);
    const double start = 1e-4;  // start just inside, clear of the triangle itself
    const double reach = options.min_thickness_mm;
    struct Ray {
        uint32_t triangle;
        Vec3 origin, inward;
    };
    const auto rayOf = [&](uint32_t f, Ray& ray) {
        if (options.ignore_base && on_base[f]) return false;
        const auto& t = mesh.triangles[f];
        Vec3 p[3];
        for (int k = 0; k < 3; ++k) p[k] = {mesh.vertices[t[k]][0], mesh.vertices[t[k]][1], mesh.vertices[t[k]][2]};
        const Vec3 normal = cross(sub(p[1], p[0]), sub(p[2], p[0]));
        const double length = std::sqrt(dot(normal, normal));
        if (!(length > 0.0)) return false;
        ray.triangle = f;
        ray.inward = {-normal[0] / length, -normal[1] / length, -normal[2] / length};
        for (int k = 0; k < 3; ++k) ray.origin[k] = (p[0][k] + p[1][k] + p[2][k]) / 3.0 + start * ray.inward[k];
        return true;
    };
    constexpr int64_t kBatch = kLeafSize;
    constexpr int64_t kBlock = int64_t{1} << 16;  // a multiple of kBatch: progress and cancellation between blocks
    for (int64_t block = 0; block < static_cast<int64_t>(n); block += kBlock) {
        const int64_t count = std::min<int64_t>(kBlock, static_cast<int64_t>(n) - block);
        parallelFor((count + kBatch - 1) / kBatch, [&](int64_t first_batch, int64_t last_batch) {
            std::array<Ray, kBatch> rays{};
            std::array<Box, kBatch> segments{};
            std::vector<uint32_t> leaves;
            for (int64_t batch = first_batch; batch < last_batch; ++batch) {
                size_t cast = 0;
                Box around = Box::empty();
                const int64_t begin = block + batch * kBatch;
                for (int64_t k = begin; k < std::min(block + count, begin + kBatch); ++k) {
                    if (!rayOf(bvh.triangleInTreeOrder(static_cast<size_t>(k)), rays[cast])) continue;
                    segments[cast] = segmentBox(rays[cast].origin, rays[cast].inward, reach);
                    around.add(segments[cast]);
                    ++cast;
                }
                if (cast == 0) continue;
                leaves.clear();
                bvh.leavesMeeting(around, leaves);
                for (size_t r = 0; r < cast; ++r) {
                    const Ray& ray = rays[r];
                    const double t_hit =
                        bvh.nearestHitAmong(leaves, segments[r], ray.origin, ray.inward, reach, ray.triangle, on_base);
                    if (t_hit < reach) thickness[ray.triangle] = t_hit + start;
                }
            }
        }, 64);
        progress.report(kStage, 0.2 + 0.7 * static_cast<double>(block + count) / static_cast<double>(n));
    }

    return thickness;
}

std::vector<ThinPart> findThinParts(const TriangleMesh& mesh, const ThinPartOptions& options, const Progress& progress)
{
    const size_t n = mesh.triangles.size();
    progress.report(kStage, 0.0);
    const std::vector<double> thickness = inwardThickness(mesh, options, progress);
    // Regions: thin triangles joined through shared edges.
    std::vector<uint32_t> parent(n);
    std::iota(parent.begin(), parent.end(), 0u);
    std::vector<std::pair<uint64_t, uint32_t>> edges;
    for (uint32_t f = 0; f < n; ++f) {
        if (!(thickness[f] < options.min_thickness_mm)) continue;
        const auto& t = mesh.triangles[f];
        for (int k = 0; k < 3; ++k) {
            const uint32_t a = std::min(t[k], t[(k + 1) % 3]);
            const uint32_t b = std::max(t[k], t[(k + 1) % 3]);
            edges.emplace_back((uint64_t{a} << 32) | b, f);
        }
    }
    std::sort(edges.begin(), edges.end());
    for (size_t k = 1; k < edges.size(); ++k)
        if (edges[k].first == edges[k - 1].first) {
            const uint32_t ra = findRoot(parent, edges[k].second);
            const uint32_t rb = findRoot(parent, edges[k - 1].second);
            if (ra != rb) parent[std::max(ra, rb)] = std::min(ra, rb);
        }
    std::vector<ThinPart> parts;
    std::vector<int64_t> part_of(n, -1);
    std::vector<std::array<double, 6>> bounds;
    std::vector<std::vector<double>> thicknesses;
    for (uint32_t f = 0; f < n; ++f) {
        if (!(thickness[f] < options.min_thickness_mm)) continue;
        const uint32_t root = findRoot(parent, f);
        if (part_of[root] < 0) {
            part_of[root] = static_cast<int64_t>(parts.size());
            parts.push_back({});
            parts.back().min_thickness_mm = INFINITY;
            bounds.push_back({INFINITY, INFINITY, INFINITY, -INFINITY, -INFINITY, -INFINITY});
            thicknesses.emplace_back();
        }
        thicknesses[static_cast<size_t>(part_of[root])].push_back(thickness[f]);
        ThinPart& part = parts[static_cast<size_t>(part_of[root])];
        auto& box = bounds[static_cast<size_t>(part_of[root])];
        const auto& t = mesh.triangles[f];
        Vec3 p[3];
        for (int k = 0; k < 3; ++k) p[k] = {mesh.vertices[t[k]][0], mesh.vertices[t[k]][1], mesh.vertices[t[k]][2]};
        const Vec3 c = cross(sub(p[1], p[0]), sub(p[2], p[0]));
        const double area = 0.5 * std::sqrt(dot(c, c));
        part.area_mm2 += area;
        ++part.triangles;
        part.min_thickness_mm = std::min(part.min_thickness_mm, thickness[f]);
        for (int k = 0; k < 3; ++k) {
            part.centroid_mm[k] += area * (p[0][k] + p[1][k] + p[2][k]) / 3.0;
            for (const Vec3& q : p) {
                box[k] = std::min(box[k], q[k]);
                box[3 + k] = std::max(box[3 + k], q[k]);
            }
        }
    }
    std::vector<ThinPart> kept;
    for (size_t i = 0; i < parts.size(); ++i) {
        ThinPart& part = parts[i];
        if (part.area_mm2 < options.min_region_area_mm2) continue;
        for (int k = 0; k < 3; ++k) {
            part.centroid_mm[k] /= part.area_mm2;
            part.size_mm[k] = bounds[i][3 + k] - bounds[i][k];
        }
        std::vector<double>& values = thicknesses[i];
        std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2), values.end());
        part.median_thickness_mm = values[values.size() / 2];
        kept.push_back(part);
    }
    std::stable_sort(kept.begin(), kept.end(), [](const ThinPart& a, const ThinPart& b) { return a.area_mm2 > b.area_mm2; });
    progress.report(kStage, 1.0);
    return kept;
}

}  // namespace fp
