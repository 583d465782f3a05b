#pragma once
// Quadric edge collapse (Garland & Heckbert 1997), decimation's own simplifier; decimation.h is the public face
// (targets, the meshoptimizer alternative, the check of the result, the report).
#include <cstdint>

#include "core/mesh/triangle_mesh.h"
#include "core/mesh/vertex_rings.h"
#include "core/progress.h"

namespace fp {

struct QuadricCollapse {
    TriangleMesh mesh;         ///< the collapsed mesh, unused vertices dropped, order kept
    double worst_error = 0.0;  ///< square root of the largest quadric error of a collapse taken, in mesh units
    int partitions = 1;        ///< how many partitions were collapsed in parallel before the serial walk (1: none)
};

/// Collapses edges until the mesh has at most target triangles or no further collapse keeps the quadric error
/// within max_error; never breaks the link condition, flips or degenerates a triangle (see decimateMesh()). The
/// result is the same for any thread count. Preconditions: mesh is a welded, closed, oriented 2-manifold with more
/// than target triangles; target >= 4; max_error > 0. rings: the mesh's own (buildVertexRings()) when the caller has
/// them, for the triangle fans (freed once those are made); else built here. Throws CancelledError if progress is
/// cancelled.
QuadricCollapse collapseQuadrics(const TriangleMesh& mesh, int64_t target, double max_error, const Progress& progress,
                                 VertexRings rings = {});

}  // namespace fp
