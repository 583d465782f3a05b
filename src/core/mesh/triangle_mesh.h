#pragma once
// The indexed triangle mesh every extractor (CPU reference, compute shader) produces and every later stage
// (smoothing, checks, STL) consumes.
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/huge_page_allocator.h"

namespace fp {

/// Welded triangle mesh: each vertex shared by all its triangles; triangles wound counter-clockwise seen from
/// outside (right-hand normal points out of the solid). Coordinates in millimetres. Both arrays live on huge
/// pages (LargeVector): a 300³ scan's mesh is 22 MB, which on 4 KiB pages took ~5,600 first-touch page faults
/// each time a stage built one (surface, decimation, a read-back).
struct TriangleMesh {
    LargeVector<std::array<float, 3>> vertices;
    LargeVector<std::array<uint32_t, 3>> triangles;

    bool empty() const { return triangles.empty(); }
};

/// One triangle's geometry in double precision.
struct TriangleGeometry {
    std::array<double, 3> normal{};  ///< (q − p) × (r − p): outward, its length twice the area
    double twice_area = 0.0;         ///< |normal|
    double volume6 = 0.0;            ///< p · (q × r): summed over a closed mesh, six times its volume
};

/// The geometry of triangle f. Precondition: f < mesh.triangles.size() and its indices are valid.
inline TriangleGeometry triangleGeometry(const TriangleMesh& mesh, size_t f)
{
    const auto& t = mesh.triangles[f];
    const auto& p = mesh.vertices[t[0]];
    const auto& q = mesh.vertices[t[1]];
    const auto& r = mesh.vertices[t[2]];
    const double u[3] = {double(q[0]) - p[0], double(q[1]) - p[1], double(q[2]) - p[2]};
    const double w[3] = {double(r[0]) - p[0], double(r[1]) - p[1], double(r[2]) - p[2]};
    TriangleGeometry g;
    g.normal = {u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]};
    g.twice_area = std::sqrt(g.normal[0] * g.normal[0] + g.normal[1] * g.normal[1] + g.normal[2] * g.normal[2]);
    g.volume6 = double(p[0]) * (double(q[1]) * r[2] - double(q[2]) * r[1]) -
                double(p[1]) * (double(q[0]) * r[2] - double(q[2]) * r[0]) +
                double(p[2]) * (double(q[0]) * r[1] - double(q[1]) * r[0]);
    return g;
}

}  // namespace fp
