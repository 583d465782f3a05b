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

    /// An extractor for the pipeline's surface stage, to run on one worker thread, under the one GPU policy of
    /// gl/extractor_policy.h (it reports what ran in the stage's fp::SurfaceReport). On a software renderer
    /// (llvmpipe) it passes over the GPU, the CPU reference being several times faster there, unless
    /// $FETALPRINT_EXTRACTOR=gpu asks for the compute shaders anyway.
    /// Empty (the CPU reference) when !gpuAvailable(). The factory must outlive the call.
    fp::SurfaceExtractor make() const;

private:
    std::unique_ptr<QOffscreenSurface> m_surface;
    QString m_unavailable_reason;
};

}  // namespace fp::app
