#pragma once
// Choosing the surface extractor for a front end without its own GL context (the command line): the compute
// shader on a headless context, or the CPU reference, with the CPU as the fallback whenever GL fails.
#include <functional>
#include <optional>
#include <string>
#include <string_view>

#include "core/pipeline.h"
#include "gl/extractor_policy.h"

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

struct GpuExtractor {
    SurfaceExtractor extract;  ///< wrapped by withCpuFallback() (gl/extractor_policy.h); keeps its context alive
    std::string name;          ///< the renderer, e.g. "gpu (NVIDIA H100 ..., OpenGL 4.6 ... via EGL device 0)"
};

/// The GPU extractor for backend, or nullopt when the CPU reference should run; *notice then holds one line
/// saying why (empty for Backend::Cpu). The extractor must be called on this thread.
/// Never throws: every GL failure (no context, a shader that fails to compile) becomes nullopt and a notice.
std::optional<GpuExtractor> makeGpuExtractor(Backend backend, std::string* notice,
                                             FallbackNotice on_fallback = {});

}  // namespace fp
