#pragma once
// What the print will be, before it is written: size, volume, filament, file size.
#include <array>
#include <cstdint>

#include "core/mesh/triangle_mesh.h"

namespace fp {

/// The slicer settings the filament estimate assumes (PrusaSlicer's 0.2 mm PLA profile, roughly).
struct FilamentModel {
    double density_g_per_cm3 = 1.24;  ///< PLA
    double infill = 0.15;             ///< sparse infill fraction
    int perimeters = 2;
    double line_width_mm = 0.45;
    int top_bottom_layers = 4;        ///< solid layers on top and on the bottom, each layer_height_mm
    double layer_height_mm = 0.2;
};

struct PrintSummary {
    std::array<double, 3> size_mm{0, 0, 0};  ///< bounding-box extents
    double volume_cm3 = 0.0;
    double surface_area_cm2 = 0.0;
    double shell_volume_cm3 = 0.0;    ///< the solid skin (perimeters, top and bottom layers), at most the volume
    double filament_solid_g = 0.0;    ///< printed 100 % solid
    double filament_infill_g = 0.0;   ///< solid skin, the inside at model.infill
    double filament_length_m = 0.0;   ///< of 1.75 mm filament, for the infill estimate
    int64_t triangles = 0;
    int64_t stl_bytes = 0;            ///< binary STL: 84 + 50 per triangle
};

/// Summarises a mesh in the frame it will be written in (mm). The skin of each face is as thick, along its normal,
/// as the larger of the perimeters' width (for its vertical part) and the top/bottom layers' height (for its
/// horizontal part); skin volume = Σ area × thickness, capped at the volume. An estimate within some 10 % of a
/// slicer's. Never throws; an empty mesh gives zeros.
PrintSummary summarizePrint(const TriangleMesh& mesh, const FilamentModel& model = {});

}  // namespace fp
