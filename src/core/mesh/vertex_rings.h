#pragma once
// Vertex → corner incidence (CSR) of an indexed triangle mesh, built once and shared by smoothing and checks.
#include <cstdint>
#include <vector>

#include "core/huge_page_allocator.h"
#include "core/mesh/triangle_mesh.h"

namespace fp {

/// For each vertex v, the corners (3 * triangle + slot) where it occurs, in ascending triangle order:
/// corners[start[v]] .. corners[start[v + 1] - 1]. A triangle that repeats a vertex lists it once per slot.
struct VertexRings {
    LargeVector<uint32_t> start;    ///< vertex count + 1 offsets
    LargeVector<uint32_t> corners;  ///< 3 * triangle count entries
    /// Where each thread's range of vertices has its corners, as buildRingStarts() split the vertices: filling the
    /// rings of a range then reads only that part of the triangles (a surface numbered layer by layer has a
    /// range's corners in about its share of them). Empty when unknown.
    struct CornerSpan {
        uint32_t first_vertex, end_vertex;  ///< the range
        uint32_t first_corner, end_corner;  ///< every corner of its vertices lies in [first_corner, end_corner)
    };
    std::vector<CornerSpan> spans;
};

/// Builds the rings in two passes (count, prefix sum, fill), both over all cores; the result does not depend
/// on the thread count. Preconditions: every index < mesh.vertices.size(); 3 * triangle count < 2^32.
VertexRings buildVertexRings(const TriangleMesh& mesh);

/// True when rings has the shape of mesh's own (a start per vertex and one more, a corner per triangle corner):
/// what a stage checks before it takes rings handed to it instead of building them.
bool ringsFitMesh(const VertexRings& rings, const TriangleMesh& mesh);

/// The most corners any one vertex has (its triangles, a repeated vertex once per slot); 0 for no vertices.
uint32_t largestValence(const VertexRings& rings);

/// buildVertexRings()' start alone (rings.corners empty), for fillRingCorners() or fillRingSuccessors().
VertexRings buildRingStarts(const TriangleMesh& mesh);

/// For each vertex v, the vertex w that follows it in each of its corners' triangles, in the rings' order, as
/// map[w], at out[first[v]] on (first: where each vertex's go, e.g. rings.start). Smoothing's sweeps read their
/// neighbours so, in an order of their own, without going through the triangles. out holds 3 · triangle count.
/// rings: the spans of buildRingStarts() for this mesh (or none).
void fillRingSuccessors(const TriangleMesh& mesh, const LargeVector<uint32_t>& first, const LargeVector<uint32_t>& map,
                        LargeVector<uint32_t>& out, const VertexRings& rings);

/// Fills rings.corners again from rings.start, for a caller that freed the corners while it did not need them
/// (smoothing's sweeps); the result equals buildVertexRings()'s. Precondition: start was built for this mesh.
void fillRingCorners(const TriangleMesh& mesh, VertexRings& rings);

}  // namespace fp
