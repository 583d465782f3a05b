#include "core/mesh/print_preparation.h"

namespace fp {

std::optional<BaseReport> cutBase(TriangleMesh& mesh, const PrintOptions& options, const Progress& progress)
{
    if (!options.cut_plane) return std::nullopt;
    PlaneCutResult cut = cutByPlane(mesh, *options.cut_plane, progress);
    mesh = std::move(cut.mesh);
    return BaseReport{cut.plane,     cut.plane_shift_mm, cut.plane_tilt_deg,     cut.base_area_mm2,
                      cut.base_loops, cut.base_holes,     cut.dropped_pieces, cut.dropped_volume_mm3};
}

PrintReport framePrint(TriangleMesh& mesh, const PrintOptions& options, const std::optional<BaseReport>& base,
                       const Progress& progress)
{
    PrintReport report;
    report.base = base;
    progress.report(Stage::Frame, 0.0);
    PrintFrameOptions frame_options;
    if (base) frame_options.base = base->plane;
    frame_options.size_mm = options.size_mm;
    frame_options.scale_percent = options.scale_percent;
    report.frame = computePrintFrame(mesh, frame_options);
    applyPrintFrame(mesh, report.frame);
    if (report.frame.printer_frame) {
        report.overhang = measureOverhang(mesh);
        if (options.find_thin_parts) {
            ThinPartOptions thin = options.thin_parts;
            thin.ignore_base = thin.ignore_base || base.has_value();
            for (const ThinPart& part : findThinParts(mesh, thin, progress))
                report.thin_parts.push_back({part, report.frame.unapply(part.centroid_mm)});
            report.thin_parts_checked = true;
        }
    }
    report.summary = summarizePrint(mesh, options.filament);
    progress.report(Stage::Frame, 1.0);
    return report;
}

PrintReport preparePrint(TriangleMesh& mesh, const PrintOptions& options, const Progress& progress)
{
    const std::optional<BaseReport> base = cutBase(mesh, options, progress);
    return framePrint(mesh, options, base, progress);
}

}  // namespace fp
