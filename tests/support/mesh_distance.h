#pragma once
// Distances between triangle meshes measured independently of any simplifier: points sampled on one surface,
// nearest triangle on the other through a uniform grid.
#include <array>
#include <cstdint>
#include <vector>

#include "core/mesh/triangle_mesh.h"

namespace fp::test {

using Point = std::array<double, 3>;

/// Nearest-triangle queries on a fixed mesh: each triangle is filed in every grid cell its bounding box meets.
class TriangleGrid {
public:
    explicit TriangleGrid(const TriangleMesh& mesh);

    struct Hit {
        double distance = 0.0;
        uint32_t triangle = 0;
    };
    /// The nearest triangle to p and the distance to its closest point. Precondition: the mesh is not empty.
    Hit nearest(const Point& p) const;

private:
    const std::vector<uint32_t>& cell(int64_t x, int64_t y, int64_t z) const;

    const TriangleMesh& m_mesh;
    Point m_origin{};
    double m_cell = 1.0;
    std::array<int64_t, 3> m_dims{};
    std::vector<std::vector<uint32_t>> m_cells;
};

/// Every vertex plus per_triangle uniformly random points on each triangle, reproducible from the seed.
std::vector<Point> surfaceSamples(const TriangleMesh& mesh, int per_triangle, uint64_t seed);

/// Largest distance from any of the points to the surface the grid holds.
double largestDistance(const std::vector<Point>& points, const TriangleGrid& to);

/// Symmetric Hausdorff distance, estimated on surfaceSamples() of both meshes (a lower bound that tightens
/// with per_triangle).
double hausdorffDistance(const TriangleMesh& a, const TriangleMesh& b, int per_triangle = 3, uint64_t seed = 1);

/// Unit normal of triangle t (zero for a degenerate one).
Point triangleNormal(const TriangleMesh& mesh, uint32_t t);

}  // namespace fp::test
