#include "gl/gpu_backend.h"

#include <memory>
#include <new>

#include "gl/extractor_policy.h"
#include "gl/gl_error.h"
#include "gl/gpu_marching_tetrahedra.h"
#ifdef FETALPRINT_HAVE_OSMESA
#include "gl/osmesa_context.h"
#endif
#ifdef FETALPRINT_HAVE_EGL
#include "gl/egl_context.h"
#endif

namespace fp {
namespace {

// A context, its function table and the extractor, destroyed in reverse order (the context last).
struct GpuState {
#ifdef FETALPRINT_HAVE_EGL
    std::unique_ptr<EglContext> egl;
#endif
#ifdef FETALPRINT_HAVE_OSMESA
    std::unique_ptr<OsMesaContext> osmesa;
#endif
    GlFunctions gl;
    std::unique_ptr<GpuMarchingTetrahedra> extractor;
    std::string description;

    ~GpuState()
    {
        if (!extractor) return;
        try {
            makeCurrent();  // the extractor deletes its GL objects in its own context
        } catch (const GlError&) {
        }
        extractor.reset();
    }
    void makeCurrent()
    {
#ifdef FETALPRINT_HAVE_EGL
        if (egl) egl->makeCurrent();
#endif
#ifdef FETALPRINT_HAVE_OSMESA
        if (osmesa) osmesa->makeCurrent();
#endif
    }
    GlLoader loader() const
    {
#ifdef FETALPRINT_HAVE_EGL
        if (egl) return EglContext::loader();
#endif
#ifdef FETALPRINT_HAVE_OSMESA
        if (osmesa) return OsMesaContext::loader();
#endif
        return {};
    }
};

// A hardware EGL context, or (allow_osmesa) OSMesa; null with *why_not filled when neither can be made.
std::shared_ptr<GpuState> makeContext(bool allow_osmesa, std::string& why_not)
{
    auto state = std::make_shared<GpuState>();
#ifdef FETALPRINT_HAVE_EGL
    state->egl = EglContext::create(EglContext::Renderer::HardwareOnly, &why_not);
    if (state->egl) {
        state->description = state->egl->description();
        return state;
    }
#else
    why_not = "built without EGL";
#endif
    if (!allow_osmesa) return nullptr;
#ifdef FETALPRINT_HAVE_OSMESA
    try {
        state->osmesa = std::make_unique<OsMesaContext>();
        state->description = state->osmesa->description() + " via OSMesa";
        return state;
    } catch (const GlError& error) {
        why_not += std::string("; ") + error.what();
    }
#else
    why_not += "; built without OSMesa";
#endif
    return nullptr;
}

}  // namespace

bool parseBackend(std::string_view text, Backend& backend)
{
    if (text == "auto") backend = Backend::Auto;
    else if (text == "cpu") backend = Backend::Cpu;
    else if (text == "gpu") backend = Backend::Gpu;
    else return false;
    return true;
}

const char* backendName(Backend backend)
{
    switch (backend) {
    case Backend::Auto: return "auto";
    case Backend::Cpu: return "cpu";
    case Backend::Gpu: return "gpu";
    }
    return "?";
}

std::optional<GpuExtractor> makeGpuExtractor(Backend backend, std::string* notice, FallbackNotice on_fallback)
{
    std::string unused;
    std::string& line = notice != nullptr ? *notice : unused;
    line.clear();
    if (backend == Backend::Cpu) return std::nullopt;
    std::string why_not;
    std::shared_ptr<GpuState> state = makeContext(backend == Backend::Gpu, why_not);
    if (!state) {
        line = backend == Backend::Auto ? "no GPU renderer found (" + why_not + "); using the CPU reference"
                                        : "no OpenGL 4.3 context (" + why_not + "); using the CPU reference";
        return std::nullopt;
    }
    try {
        state->gl = GlFunctions::load(state->loader());
        state->extractor = std::make_unique<GpuMarchingTetrahedra>(state->gl);
    } catch (const GlError& error) {
        line = std::string("the GPU extractor failed to start (") + error.what() + "); using the CPU reference";
        return std::nullopt;
    }
    GpuAttempt gpu = [state](const BinaryMask& mask, const Progress& progress, SurfaceReport& report) {
        report.renderer = state->description;
        state->makeCurrent();
        return std::optional<TriangleMesh>(state->extractor->extract(mask, progress));
    };
    return GpuExtractor{withCpuFallback(std::move(gpu), std::move(on_fallback)), "gpu (" + state->description + ")"};
}

}  // namespace fp
