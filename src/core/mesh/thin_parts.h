#pragma once
// Thin parts: where a print will be thinner than a nozzle can lay down and hold (fingers, ears at a small size).
//
// Thickness here is the inward ray thickness: from each triangle's centroid, straight into the model along the
// inward normal, the distance to where the ray leaves the model again (a bounding-volume hierarchy answers the
// ray casts). A finger 0.6 mm across reads about 0.6 mm on its sides. Triangles thinner than the limit are
// grouped into regions through shared edges; each region is one warning, with where it is and how big.
#include <array>
#include <cstdint>
#include <vector>

#include "core/mesh/triangle_mesh.h"
#include "core/progress.h"

namespace fp {

struct ThinPartOptions {
    double min_thickness_mm = 0.8;  ///< thinner than this is reported (two 0.4 mm perimeters)
    double min_region_area_mm2 = 0.5;  ///< smaller regions are noise, not parts
    bool ignore_base = false;       ///< rays that reach the base on z = 0 do not count (a wedge on the bed prints)
};

struct ThinPart {
    std::array<double, 3> centroid_mm{0, 0, 0};  ///< area-weighted centre of the thin surface, in the mesh's frame
    std::array<double, 3> size_mm{0, 0, 0};      ///< bounding-box extents of the thin surface
    double area_mm2 = 0.0;                       ///< thin surface area
    double min_thickness_mm = 0.0;               ///< the thinnest ray thickness in the region (grazing rays read low)
    double median_thickness_mm = 0.0;            ///< the typical thickness: median over the region's triangles
    int64_t triangles = 0;
};

/// Finds the regions thinner than options.min_thickness_mm, largest area first. Measure at print scale (after
/// applyPrintFrame), since the limit is in printed millimetres. Precondition: a closed, outward-oriented mesh.
/// Throws CancelledError if cancelled (reports stage "frame").
std::vector<ThinPart> findThinParts(const TriangleMesh& mesh, const ThinPartOptions& options = {},
                                    const Progress& progress = {});

/// Each triangle's inward ray thickness where it is under options.min_thickness_mm, else infinity (also for a
/// degenerate triangle and, with ignore_base, one on the base): what findThinParts() groups into regions. Reports
/// stage "frame" from 0.2 to 0.9 (findThinParts() reports 0 before it); throws CancelledError if cancelled.
std::vector<double> inwardThickness(const TriangleMesh& mesh, const ThinPartOptions& options = {},
                                    const Progress& progress = {});

}  // namespace fp
