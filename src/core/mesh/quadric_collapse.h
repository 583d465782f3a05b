#pragma once
// Quadric edge collapse (Garland & Heckbert 1997), decimation's own simplifier; decimation.h is the public face
// (targets, the meshoptimizer alternative, the check of the result, the report).
#include <array>
#include <cstdint>
#include <vector>

#include "core/mesh/triangle_mesh.h"
#include "core/mesh/vertex_rings.h"
#include "core/progress.h"

namespace fp {

/// What one walk's collapses changed in the mesh they worked on, oldest first: enough to put it back.
struct alignas(64) CollapseLog {  // a cache line of its own: walks on other threads write theirs
    struct Collapse {
        uint32_t a = 0, b = 0;             ///< b merged into a
        std::array<float, 3> position{};   ///< a's position before
        uint32_t corners_end = 0;          ///< this collapse's corners end here in `corners` (the last one's begin)
    };
    std::vector<Collapse> collapses;
    std::vector<uint32_t> corners;  ///< 3 · triangle + k of each corner that held b and now holds a
};

struct QuadricCollapse {
    TriangleMesh mesh;         ///< the collapsed mesh, unused vertices dropped, order kept
    double worst_error = 0.0;  ///< square root of the largest quadric error of a collapse taken, in mesh units
    int partitions = 1;        ///< how many partitions were collapsed in parallel before the serial walk (1: none)
    /// Edges the serial walk costed again because it went on past where a partition left edges waiting (those are
    /// dropped when a partition is done); 0 when it ended before.
    int64_t recosted_edges = 0;
    std::vector<CollapseLog> logs;  ///< the walks' changes to the input: the partitions', then the serial walk's
};

/// The most triangles a vertex of collapseQuadrics()' input may be in (its fans' sizes are kept in 16 bits).
constexpr uint32_t kMaxCollapseValence = UINT16_MAX;

/// Collapses edges until the mesh has at most target triangles or no further collapse keeps the quadric error
/// within max_error; never breaks the link condition, flips or degenerates a triangle (see decimateMesh()). The
/// result is the same for any thread count. The collapses work on `mesh` itself (no copy of it is made): on return
/// it holds its positions and triangle corners as the collapses left them (every triangle, removed ones too), and
/// restoreCollapsedInput() puts it back bit for bit; if this throws, `mesh` is put back before. Preconditions: mesh
/// is a welded, closed, oriented 2-manifold with more than target triangles; target >= 4; max_error > 0. Throws
/// std::invalid_argument, having changed nothing, when a vertex is in more than kMaxCollapseValence triangles. rings:
/// the mesh's own (buildVertexRings()) when the caller has them, for the triangle fans (freed once those are
/// made); else built here. Throws CancelledError if progress is cancelled.
QuadricCollapse collapseQuadrics(TriangleMesh& mesh, int64_t target, double max_error, const Progress& progress,
                                 VertexRings rings = {});

/// Undoes the collapses in `collapse.logs` on the mesh collapseQuadrics() left them in, newest first.
void restoreCollapsedInput(TriangleMesh& mesh, const QuadricCollapse& collapse);

}  // namespace fp
