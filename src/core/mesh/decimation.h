#pragma once
// Decimation: fewer triangles for a smaller file, with the mesh kept printable and its shape within a stated
// error. Quadric edge collapse (Garland & Heckbert 1997) guarded by the link condition, a flip check and an
// error bound; meshoptimizer's simplifier is the alternative it was measured against (DecimationMethod).
#include <cstdint>
#include <string>

#include "core/progress.h"
#include "core/mesh/mesh_check.h"
#include "core/mesh/triangle_mesh.h"

namespace fp {

/// Binary STL size: an 80-byte header, a 4-byte count and 50 bytes per triangle.
constexpr int64_t stlFileBytes(int64_t triangles) { return 84 + 50 * triangles; }
/// The most triangles a binary STL of at most max_bytes can hold (0 when not even the header fits).
constexpr int64_t stlTrianglesForBytes(int64_t max_bytes) { return max_bytes < 84 ? 0 : (max_bytes - 84) / 50; }

/// Default for the written file: an STL over 50 MB is decimated to fit unless the user says otherwise.
constexpr int64_t kDefaultMaxStlBytes = 50'000'000;
/// Default geometric error bound at print scale, in millimetres.
constexpr double kDefaultDecimationErrorMm = 0.05;

enum class DecimationMethod {
    Quadric,        ///< own quadric edge collapse with link-condition and flip checks (the default)
    Meshoptimizer,  ///< meshopt_simplify (meshoptimizer 0.18) wrapped in the same safety checks
};

struct DecimationOptions {
    int64_t target_triangles = 0;  ///< stop at or below this many triangles; must be >= 4
    double max_error = 0.0;        ///< bound on the distance between the meshes, in the mesh's units; > 0
    DecimationMethod method = DecimationMethod::Quadric;
};

struct DecimationReport {
    int64_t input_triangles = 0;
    int64_t output_triangles = 0;
    bool target_reached = false;
    /// Bound on how far the result's vertices lie from the original triangles' planes, in the mesh's units
    /// (the simplifier's own estimate; tests measure the true distance independently).
    double error_estimate = 0.0;
    /// Quadric: how many partitions of the mesh were collapsed in parallel before the serial walk (1: none).
    int partitions = 1;
    /// Empty when the target was reached; else why not, e.g. "the 0.05 mm error bound stops at 212000 triangles".
    std::string reason;
    /// checkMesh() of the returned mesh when decimation changed it (its mesh_fingerprint says which mesh), so a
    /// caller need not check it again; default (no triangles) when the input was returned.
    MeshCheck check;
};

/// Collapses edges until the mesh has at most options.target_triangles triangles or no further collapse keeps
/// the error within options.max_error. The result stays a closed, oriented 2-manifold with the input's shell
/// count and genus; no triangle turns against its normal before the collapse; no triangle degenerates.
/// Quadric: the set-up (quadrics, every edge's cost) runs on all cores; the collapses go in a fixed order (cost
/// buckets, then mesh order), first in a fixed number of partitions of a large mesh's vertices on all cores (each
/// away from the others and up to its share), then on one core over the whole mesh until the target is reached.
/// The result is the same for any thread count and on every run. A mesh already at or below the target is
/// returned unchanged.
/// Preconditions: mesh passes checkMesh().printable(); target_triangles >= 4; max_error > 0.
/// On failure (the meshoptimizer result failing the safety checks, or a quadric result failing checkMesh(), which
/// the invariants rule out) the input is returned unchanged and the report says why. Throws CancelledError if
/// progress is cancelled (reports as stage "decimate").
/// rings: the mesh's own (buildVertexRings(), e.g. smoothing's), when the caller has them: the quadric collapse
/// takes them for its triangle fans instead of building its own (ignored when they do not fit the mesh).
/// mesh is taken by value: a caller that needs it no more moves it in, and the collapses then work on it in place
/// instead of on a copy (the stage's peak memory).
TriangleMesh decimateMesh(TriangleMesh mesh, const DecimationOptions& options, DecimationReport& report,
                          const Progress& progress = {}, VertexRings rings = {});

const char* decimationMethodName(DecimationMethod method);

}  // namespace fp
