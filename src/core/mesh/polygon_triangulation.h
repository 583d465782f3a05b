#pragma once
// Triangulation of a planar polygon with holes, for the flat cap of a plane cut: holes are bridged into the
// outer ring (each at its rightmost vertex, to the nearest visible outer vertex along +x), then the one merged
// ring is ear-clipped. No Steiner points: every triangle corner is a ring vertex.
#include <array>
#include <cstdint>
#include <vector>

namespace fp {

struct Point2 {
    double x = 0.0;
    double y = 0.0;
};

/// Triangulates rings[0] (the outer ring, counter-clockwise) minus rings[1..] (holes, clockwise, inside the outer
/// ring, disjoint). Vertices are numbered through the rings in order (rings[0] first). Returns counter-clockwise
/// triangles of positive area whose areas sum to the polygon's, or an empty vector when the rings are not such a
/// polygon (self-touching, crossing, degenerate) and no clean triangulation was found. Never throws.
/// Precondition: each ring has at least 3 vertices.
std::vector<std::array<uint32_t, 3>> triangulatePolygon(const std::vector<std::vector<Point2>>& rings);

/// Twice the signed area of a ring (positive when counter-clockwise).
double ringArea2(const std::vector<Point2>& ring);

}  // namespace fp
