#include "gl/extractor_policy.h"

#include <new>

#include "core/mesh/marching_tetrahedra.h"
#include "gl/gl_error.h"

namespace fp {

SurfaceExtractor withCpuFallback(GpuAttempt gpu, FallbackNotice notice)
{
    return [gpu = std::move(gpu), notice = std::move(notice)](const BinaryMask& mask, const Progress& progress,
                                                              SurfaceReport& report) {
        report.extractor = "cpu";
        try {
            std::optional<TriangleMesh> mesh = gpu(mask, progress, report);
            if (mesh) {
                report.extractor = "gpu";
                return std::move(*mesh);
            }
        } catch (const GlError& error) {
            report.fallback_reason = error.what();
        } catch (const std::bad_alloc&) {
            report.fallback_reason = "out of memory reading back the GPU mesh";
        }
        if (!report.fallback_reason.empty() && notice)
            notice("GPU surface extraction failed (" + report.fallback_reason + "); used the CPU reference instead");
        return extractMarchingTetrahedra(mask, progress);
    };
}

}  // namespace fp
