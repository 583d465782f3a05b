#pragma once
// Flat base: cut a closed mesh by a plane, drop one side, and cap the cut with a flat face, so the model stands
// on its base. The result is always a strict closed 2-manifold with one shell, or the call throws.
//
// Passes: classify the vertices by signed distance (the plane is shifted by a hair where a vertex lies on it),
// split the crossing triangles, chain the cut edges into loops, nest the loops (outer rings and their holes),
// bridge each ring's holes into it and ear-clip it, keep the largest piece, check. A cut that fails the check
// is retried on a slightly moved and tilted plane; a bad mesh is never returned.
#include <array>
#include <cstdint>
#include <vector>

#include "core/mesh/triangle_mesh.h"
#include "core/progress.h"

namespace fp {

/// A plane in the mesh's frame (mm): a point on it and a normal; the side the normal points to is kept.
struct CutPlane {
    std::array<double, 3> point{0, 0, 0};
    std::array<double, 3> normal{0, 0, 1};  ///< any non-zero length

    bool operator==(const CutPlane&) const = default;
};

struct PlaneCutResult {
    TriangleMesh mesh;              ///< the kept side plus the cap: closed, 2-manifold, outward-oriented, one shell
    CutPlane plane;                 ///< the plane actually cut (unit normal); differs from the request on a retry
    double plane_shift_mm = 0.0;    ///< distance of the used plane's point from the requested plane
    double plane_tilt_deg = 0.0;    ///< angle between the used and the requested normal
    int attempts = 1;               ///< planes tried (1 = the requested one, up to a hair)
    double base_area_mm2 = 0.0;     ///< area of the cap (the flat base) of the kept piece
    int64_t base_loops = 0;         ///< boundary loops of the kept piece's base (outer rings and holes)
    int64_t base_holes = 0;         ///< of which holes (a ring's inner boundary)
    int64_t dropped_pieces = 0;     ///< pieces the cut separated from the largest one, removed
    double dropped_volume_mm3 = 0.0;
    int64_t removed_triangles = 0;  ///< input triangles wholly on the removed side
    std::vector<uint32_t> base_triangles;  ///< indices into mesh.triangles of the cap's triangles
};

/// Cuts the mesh by the plane, keeps the side the normal points to and caps the cut with a flat face (normal
/// opposite to the plane's). Where the cut leaves several pieces (a hand severed from the face), keeps the one of
/// largest volume and reports the others as dropped: a keepsake is one piece.
/// Preconditions: mesh is closed, 2-manifold and outward-oriented (checkMesh(mesh).printable() but for shells).
/// Throws Error (field "cut plane") for a zero or non-finite normal or point, a plane that misses the mesh (all
/// of it on one side), or a cut no nearby plane can cap cleanly; CancelledError if cancelled.
PlaneCutResult cutByPlane(const TriangleMesh& mesh, const CutPlane& plane, const Progress& progress = {});

}  // namespace fp
