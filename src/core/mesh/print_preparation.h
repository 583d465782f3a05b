#pragma once
// Print preparation in two stages a front end can run live on a mesh it already has: the flat base (cut), then
// the printer's frame with its checks (frame: scale, base on z = 0, overhang, thin parts) and the summary.
#include <optional>
#include <vector>

#include "core/mesh/plane_cut.h"
#include "core/mesh/print_frame.h"
#include "core/mesh/print_summary.h"
#include "core/mesh/thin_parts.h"
#include "core/mesh/triangle_mesh.h"
#include "core/progress.h"

namespace fp {

struct PrintOptions {
    std::optional<CutPlane> cut_plane;     ///< flat base: in the mesh's (scan's mm) frame, keep the normal's side
    std::optional<double> size_mm;         ///< longest side at print size
    std::optional<double> scale_percent;   ///< instead of size_mm
    bool find_thin_parts = true;           ///< the ray casts take a second on a million triangles; off for live drags
    ThinPartOptions thin_parts;
    FilamentModel filament;
};

/// What the cut did (PlaneCutResult without the mesh).
struct BaseReport {
    CutPlane plane;                 ///< the plane cut (unit normal), possibly moved a hair from the request
    double shift_mm = 0.0;
    double tilt_deg = 0.0;
    double area_mm2 = 0.0;          ///< of the flat base, at scan size
    int64_t loops = 0;
    int64_t holes = 0;
    int64_t dropped_pieces = 0;
    double dropped_volume_mm3 = 0.0;  ///< at scan size
};

/// A thin part, with where it is in the scan as well (to show it in the slice views).
struct ThinPartWarning {
    ThinPart part;                              ///< in the printer's frame, print mm
    std::array<double, 3> scan_centroid_mm{0, 0, 0};
};

struct PrintReport {
    std::optional<BaseReport> base;
    PrintFrame frame;                        ///< identity when neither a cut nor a size was asked for
    OverhangReport overhang;                 ///< in the printer's frame; only when frame.printer_frame
    bool thin_parts_checked = false;
    std::vector<ThinPartWarning> thin_parts;  ///< largest first
    PrintSummary summary;                    ///< of the mesh as it will be written
};

/// Stage "cut": cuts and caps the mesh in place when options.cut_plane is set (else leaves it and returns nullopt).
/// Throws Error as cutByPlane(); CancelledError.
std::optional<BaseReport> cutBase(TriangleMesh& mesh, const PrintOptions& options, const Progress& progress = {});

/// Stage "frame": moves the mesh into the printer's frame (when there is a base or a size), measures overhang and
/// thin parts there, and summarises the print. base: what cutBase() returned. Throws Error for a bad size;
/// CancelledError.
PrintReport framePrint(TriangleMesh& mesh, const PrintOptions& options, const std::optional<BaseReport>& base,
                       const Progress& progress = {});

/// Both stages. Throws as they do.
PrintReport preparePrint(TriangleMesh& mesh, const PrintOptions& options, const Progress& progress = {});

}  // namespace fp
