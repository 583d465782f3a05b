#pragma once
// Chooses the surface extractor for an export. With the compute-shader extractor built in (src/gl) and a GL
// that can run it on a worker thread, the export's worker makes its own context (shared with the views) on an
// offscreen surface made here, on the GUI thread, and extracts there; any GL failure falls back to the CPU
// reference. Without it, exports use the CPU reference. $FETALPRINT_EXTRACTOR=cpu forces the CPU path.
#include <QString>

#include <memory>
#include <string>

#include "core/pipeline.h"

class QOffscreenSurface;

namespace fp::app {

/// Which extractor an export actually used, filled in on the worker thread.
struct ExtractorRun {
    std::string name = "cpu";     ///< "gpu" or "cpu"
    std::string renderer;         ///< GL_RENDERER when the GPU ran
    std::string fallback_reason;  ///< why the GPU was not used after all, when it was tried
    std::string skip_reason;      ///< why the GPU was passed over (a software renderer is slower than the CPU)
};

class SurfaceExtractorFactory {
public:
    /// Call on the GUI thread after the application's GL has been checked.
    SurfaceExtractorFactory();
    ~SurfaceExtractorFactory();
    SurfaceExtractorFactory(const SurfaceExtractorFactory&) = delete;
    SurfaceExtractorFactory& operator=(const SurfaceExtractorFactory&) = delete;

    /// True when exports will try the compute-shader extractor.
    bool gpuAvailable() const { return m_surface != nullptr; }
    /// Why not, when !gpuAvailable() (e.g. "not built with the GPU extractor").
    const QString& unavailableReason() const { return m_unavailable_reason; }

    /// An extractor for fp::buildPrintMesh, to run on one worker thread; it records what ran in *run.
    /// On a software renderer (llvmpipe) it uses the CPU reference, which is several times faster there, unless
    /// $FETALPRINT_EXTRACTOR=gpu asks for the compute shaders anyway.
    /// Empty (the CPU reference) when !gpuAvailable(). The factory must outlive the call.
    fp::SurfaceExtractor make(std::shared_ptr<ExtractorRun> run) const;

private:
    std::unique_ptr<QOffscreenSurface> m_surface;
    QString m_unavailable_reason;
};

}  // namespace fp::app
