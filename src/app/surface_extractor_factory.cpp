#include "app/surface_extractor_factory.h"

#include <QOffscreenSurface>
#include <QOpenGLContext>

#include <optional>

#if FETALPRINT_HAVE_GL_EXTRACTOR
#include "gl/extractor_policy.h"
#include "gl/gl_error.h"
#include "gl/gl_functions.h"
#include "gl/gpu_marching_tetrahedra.h"
#endif

namespace fp::app {
namespace {

#if FETALPRINT_HAVE_GL_EXTRACTOR
// Runs on the worker thread: a context of its own, current on the offscreen surface for the whole extraction.
// Empty when the renderer is software and the GPU was not forced: the caller then uses the CPU reference.
std::optional<fp::TriangleMesh> extractOnGpu(QOffscreenSurface* surface, const fp::BinaryMask& mask,
                                             const fp::Progress& progress, fp::SurfaceReport& run)
{
    QOpenGLContext context;
    context.setFormat(surface->format());
    context.setShareContext(QOpenGLContext::globalShareContext());
    if (!context.create()) throw fp::GlError("context", "could not create an OpenGL context for the export");
    if (!context.makeCurrent(surface)) throw fp::GlError("context", "could not make the export's context current");
    struct DoneCurrent {
        QOpenGLContext& c;
        ~DoneCurrent() { c.doneCurrent(); }
    } done{context};
    const fp::GlFunctions gl = fp::GlFunctions::load(
        [&context](const char* name) { return reinterpret_cast<void*>(context.getProcAddress(name)); });
    run.renderer = gl.renderer();
    if (fp::isSoftwareRenderer(run.renderer) && qEnvironmentVariable("FETALPRINT_EXTRACTOR") != QLatin1String("gpu")) {
        run.skip_reason = "software renderer " + run.renderer + "; the CPU reference is faster there";
        return std::nullopt;
    }
    fp::GpuMarchingTetrahedra extractor(gl);
    return extractor.extract(mask, progress);
}
#endif

}  // namespace

SurfaceExtractorFactory::SurfaceExtractorFactory()
{
#if FETALPRINT_HAVE_GL_EXTRACTOR
    if (qEnvironmentVariable("FETALPRINT_EXTRACTOR") == QLatin1String("cpu")) {
        m_unavailable_reason = QObject::tr("the CPU extractor was chosen ($FETALPRINT_EXTRACTOR=cpu)");
        return;
    }
    if (!QOpenGLContext::supportsThreadedOpenGL()) {
        m_unavailable_reason = QObject::tr("this platform cannot use OpenGL on a worker thread");
        return;
    }
    m_surface = std::make_unique<QOffscreenSurface>();
    m_surface->setFormat(QSurfaceFormat::defaultFormat());
    m_surface->create();
    if (!m_surface->isValid()) {
        m_surface.reset();
        m_unavailable_reason = QObject::tr("no offscreen OpenGL surface");
    }
#else
    m_unavailable_reason = QObject::tr("this build has no GPU extractor");
#endif
}

SurfaceExtractorFactory::~SurfaceExtractorFactory() = default;

fp::SurfaceExtractor SurfaceExtractorFactory::make() const
{
    if (!m_surface) return {};
#if FETALPRINT_HAVE_GL_EXTRACTOR
    QOffscreenSurface* surface = m_surface.get();
    return fp::withCpuFallback(
        [surface](const fp::BinaryMask& mask, const fp::Progress& progress, fp::SurfaceReport& report) {
            return extractOnGpu(surface, mask, progress, report);
        });
#else
    return {};
#endif
}

}  // namespace fp::app
