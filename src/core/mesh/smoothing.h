#pragma once
// Laplacian and Taubin smoothing of a welded mesh, followed by a print-safety pass.
#include <cstdint>
#include <string>

#include "core/progress.h"
#include "core/mesh/triangle_mesh.h"
#include "core/mesh/vertex_rings.h"

namespace fp {

enum class SmoothingMethod { None, Laplacian, Taubin };

struct SmoothingOptions {
    SmoothingMethod method = SmoothingMethod::Laplacian;
    int iterations = 40;   ///< Laplacian: steps; Taubin: λ/μ step pairs
    double lambda = 0.5;   ///< step toward the neighbour average, in (0, 1]
    double mu = -0.53;     ///< Taubin's inflating step, negative with |mu| > lambda
};

/// The thesis defaults: Laplacian 40 iterations (λ 0.5), or Taubin λ 0.5, μ −0.53, 50 iterations.
SmoothingOptions defaultSmoothing(SmoothingMethod method);

/// Parses "laplacian", "taubin", "none". Returns false for anything else.
bool parseSmoothingMethod(const std::string& text, SmoothingMethod& method);
const char* smoothingMethodName(SmoothingMethod method);

struct SmoothingReport {
    int64_t vertices_restored = 0;  ///< vertices pulled back toward their unsmoothed position by the safety pass
    int safety_rounds = 0;
};

/// Smooths vertex positions in place with the umbrella operator (uniform neighbour average); topology unchanged.
/// Each iteration is a Jacobi sweep in float32 on all cores: every vertex moves toward the mean of its one-ring
/// (the vertex after it in each incident triangle, summed in triangle order) as it was after the previous
/// sweep, so the result is the same for any thread count. Then makes the result print-safe: wherever smoothing
/// made a triangle degenerate in float32 (zero area), flipped it against its unsmoothed normal, or made two
/// vertices coincide bit for bit (-0 as +0), the vertices involved are moved back toward their unsmoothed
/// positions until no such triangle remains (the unsmoothed mesh from marching tetrahedra has none, so this
/// always ends). After the first round only triangles near moved vertices
/// are re-examined, with the same arithmetic as a full pass.
/// Preconditions: mesh is welded and closed; options.iterations >= 0; 0 < lambda <= 1; mu < 0 for Taubin.
/// rings, when given, receives the mesh's vertex rings (buildVertexRings(); smoothing keeps the topology), which
/// smoothing builds anyway, for the check that follows; left empty when nothing was smoothed.
/// Throws CancelledError if progress is cancelled.
SmoothingReport smoothMesh(TriangleMesh& mesh, const SmoothingOptions& options, const Progress& progress = {},
                           VertexRings* rings = nullptr);

}  // namespace fp
