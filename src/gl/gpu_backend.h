#pragma once
// Choosing the surface extractor for a front end without its own GL context (the command line): the compute
// shader on a headless context, or the CPU reference, with the CPU as the fallback whenever GL fails.
#include <functional>
#include <optional>
#include <string>
#include <string_view>

#include "core/pipeline.h"

namespace fp {

enum class Backend {
    Auto,  ///< the GPU only when EGL finds a hardware renderer; else the CPU reference
    Cpu,   ///< the CPU reference
    Gpu,   ///< a hardware EGL context if there is one, else OSMesa (llvmpipe); the CPU only if both fail
};

/// Parses "auto", "cpu" or "gpu"; false for anything else.
bool parseBackend(std::string_view text, Backend& backend);
/// "auto", "cpu" or "gpu".
const char* backendName(Backend backend);

/// Receives one line saying why the GPU was not used for an extraction and the CPU reference was used instead.
using FallbackNotice = std::function<void(const std::string& line)>;

/// Wraps a GPU extractor: when it throws GlError or std::bad_alloc, tells notice why and returns
/// extractMarchingTetrahedra() instead, so the caller never sees a partial mesh. CancelledError passes through.
SurfaceExtractor withCpuFallback(SurfaceExtractor gpu, FallbackNotice notice);

struct GpuExtractor {
    SurfaceExtractor extract;  ///< already wrapped by withCpuFallback(); keeps its context alive
    std::string name;          ///< for PrintMesh::extractor, e.g. "gpu (NVIDIA H100 ..., OpenGL 4.6 ... via EGL device 0)"
};

/// The GPU extractor for backend, or nullopt when the CPU reference should run; *notice then holds one line
/// saying why (empty for Backend::Cpu). The extractor must be called on this thread.
/// Never throws: every GL failure (no context, a shader that fails to compile) becomes nullopt and a notice.
std::optional<GpuExtractor> makeGpuExtractor(Backend backend, std::string* notice,
                                             FallbackNotice on_fallback = {});

}  // namespace fp
