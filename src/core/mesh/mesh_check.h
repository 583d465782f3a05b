#pragma once
// Print-readiness checks of a triangle mesh: what a slicer needs to print it on the first try.
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "core/mesh/triangle_mesh.h"
#include "core/mesh/vertex_rings.h"
#include "core/progress.h"

namespace fp {

struct MeshCheck {
    int64_t vertex_count = 0;         ///< vertices referenced by at least one triangle
    int64_t triangle_count = 0;
    int64_t edge_count = 0;           ///< undirected edges
    int64_t boundary_edges = 0;       ///< edges with one triangle (holes)
    int64_t nonmanifold_edges = 0;    ///< edges with more than two triangles
    int64_t misoriented_edges = 0;    ///< edges whose two triangles traverse it in the same direction
    int64_t nonmanifold_vertices = 0; ///< vertices whose triangles do not form one fan
    int64_t degenerate_triangles = 0; ///< repeated vertex or zero area
    int64_t shell_count = 0;          ///< connected pieces
    int64_t euler_characteristic = 0; ///< V - E + F; 2 per sphere-like shell
    double volume_mm3 = 0.0;          ///< enclosed (signed) volume; positive when normals point outward
    double area_mm2 = 0.0;
    std::array<float, 3> min{0, 0, 0};  ///< bounding box
    std::array<float, 3> max{0, 0, 0};
    uint64_t mesh_fingerprint = 0;      ///< meshFingerprint() of the mesh checked: tells whether the check still applies

    bool watertight() const { return boundary_edges == 0 && triangle_count > 0; }
    bool manifold() const { return nonmanifold_edges == 0 && nonmanifold_vertices == 0; }
    bool oriented() const { return misoriented_edges == 0 && volume_mm3 > 0.0; }
    /// Closed, 2-manifold, outward-oriented, one shell, no degenerate triangles.
    bool printable() const;
    /// Empty when printable(), else why not, e.g. "12 boundary edges (holes); 2 shells".
    std::string problems() const;
    /// One line: "watertight, 2-manifold, oriented, 1 shell, Euler 2, 123.4 cm³".
    std::string summary() const;
};

/// Checks topology (by vertex index) and geometry of the mesh on all cores. Never throws; an empty mesh is not
/// printable. The result is the same for any thread count (area and volume are summed in fixed blocks of
/// triangles, in order). Precondition: every index < mesh.vertices.size(); 3 * triangle count < 2^32.
/// Reports no progress (it runs inside the check and verify stages) but throws CancelledError between its
/// phases, each a few tens of ms for a million triangles, once progress is cancelled. rings, when given, must be
/// buildVertexRings(mesh) (smoothing's, kept for this); otherwise they are built here.
MeshCheck checkMesh(const TriangleMesh& mesh, const Progress& progress = {}, const VertexRings* rings = nullptr);

/// A 64-bit hash of the mesh's vertex coordinates (bits) and triangle indices, in order, on all cores (~2 ms
/// for 1 M triangles): equal for meshes that are equal, and the same for any thread count.
uint64_t meshFingerprint(const TriangleMesh& mesh);

/// Sets marked[v] to 1 for every vertex whose float32 position equals another vertex's bit for bit (with -0
/// read as +0, as the STL writer writes it), else 0; returns how many are marked. Runs on all cores; the
/// result does not depend on the thread count.
int64_t markCoincidentVertices(std::span<const std::array<float, 3>> positions, std::vector<char>& marked);

/// Merges vertices with bit-identical float coordinates, as every slicer does with an STL. Triangle order kept.
TriangleMesh weldByPosition(const TriangleMesh& mesh);

}  // namespace fp
