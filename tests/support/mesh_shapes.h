#pragma once
// Analytic closed meshes (outward-oriented, welded) for the mesh tests: exact sections are known in closed form.
#include <array>

#include "core/mesh/triangle_mesh.h"

namespace fp::test {

/// Latitude-longitude sphere: two poles, rings - 1 rings of segments vertices. Precondition: rings >= 2, segments >= 3.
TriangleMesh uvSphere(double radius, std::array<double, 3> centre, int rings, int segments);
/// Torus around the z axis through centre: major radius R, minor radius r, nu × nv quads (u around z, v around the tube).
TriangleMesh uvTorus(double major_radius, double minor_radius, std::array<double, 3> centre, int nu, int nv);
/// Axis-aligned box from lo to hi: 8 vertices, 12 triangles.
TriangleMesh box(std::array<double, 3> lo, std::array<double, 3> hi);
/// Appends b's vertices and triangles to a (two shells).
void appendMesh(TriangleMesh& a, const TriangleMesh& b);

}  // namespace fp::test
