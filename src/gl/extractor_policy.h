#pragma once
// The one policy for the surface stage on a GPU, shared by every front end (CLI through gpu_backend, app through
// its Qt context): try the compute shader; when GL fails, run the CPU reference and say why; never a partial mesh.
#include <functional>
#include <optional>
#include <string>

#include "core/binary_mask.h"
#include "core/pipeline.h"
#include "core/progress.h"
#include "core/mesh/triangle_mesh.h"

namespace fp {

/// One GPU extraction: the mesh, or nullopt to leave it to the CPU reference (the attempt sets
/// report.skip_reason, e.g. on a software renderer). May throw GlError or std::bad_alloc.
using GpuAttempt = std::function<std::optional<TriangleMesh>(const BinaryMask&, const Progress&, SurfaceReport&)>;

/// Receives one line saying why the GPU was not used for an extraction and the CPU reference was used instead.
using FallbackNotice = std::function<void(const std::string& line)>;

/// Wraps gpu as a SurfaceExtractor: when it throws GlError or std::bad_alloc, report.fallback_reason says why,
/// notice (if any) gets one line, and extractMarchingTetrahedra() runs instead; when it returns nullopt the CPU
/// reference runs too. report.extractor is "gpu" only when the compute shader produced the mesh.
/// CancelledError passes through.
SurfaceExtractor withCpuFallback(GpuAttempt gpu, FallbackNotice notice = {});

}  // namespace fp
