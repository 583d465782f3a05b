#include "core/mesh/print_summary.h"

#include <algorithm>
#include <cmath>

namespace fp {

PrintSummary summarizePrint(const TriangleMesh& mesh, const FilamentModel& model)
{
    PrintSummary summary;
    summary.triangles = static_cast<int64_t>(mesh.triangles.size());
    summary.stl_bytes = 84 + 50 * summary.triangles;
    if (mesh.triangles.empty()) return summary;
    std::array<double, 3> lo{INFINITY, INFINITY, INFINITY};
    std::array<double, 3> hi{-INFINITY, -INFINITY, -INFINITY};
    for (const auto& t : mesh.triangles)
        for (const uint32_t v : t)
            for (int k = 0; k < 3; ++k) {
                lo[k] = std::min(lo[k], double(mesh.vertices[v][k]));
                hi[k] = std::max(hi[k], double(mesh.vertices[v][k]));
            }
    for (int k = 0; k < 3; ++k) summary.size_mm[k] = hi[k] - lo[k];
    const double wall = model.perimeters * model.line_width_mm;
    const double cap = model.top_bottom_layers * model.layer_height_mm;
    double volume6 = 0.0, area = 0.0, shell = 0.0;
    for (size_t f = 0; f < mesh.triangles.size(); ++f) {
        const TriangleGeometry g = triangleGeometry(mesh, f);
        const auto& n = g.normal;
        const double twice = g.twice_area;
        volume6 += g.volume6;
        if (!(twice > 0.0)) continue;
        const double nz = std::abs(n[2]) / twice;
        area += 0.5 * twice;
        shell += 0.5 * twice * std::max(wall * std::sqrt(std::max(0.0, 1.0 - nz * nz)), cap * nz);
    }
    const double volume_mm3 = std::max(0.0, volume6 / 6.0);
    const double shell_mm3 = std::min(shell, volume_mm3);
    summary.volume_cm3 = volume_mm3 / 1000.0;
    summary.surface_area_cm2 = area / 100.0;
    summary.shell_volume_cm3 = shell_mm3 / 1000.0;
    summary.filament_solid_g = summary.volume_cm3 * model.density_g_per_cm3;
    const double printed_mm3 = shell_mm3 + (volume_mm3 - shell_mm3) * model.infill;
    summary.filament_infill_g = printed_mm3 / 1000.0 * model.density_g_per_cm3;
    const double filament_area_mm2 = 3.14159265358979323846 * 0.875 * 0.875;
    summary.filament_length_m = printed_mm3 / filament_area_mm2 / 1000.0;
    return summary;
}

}  // namespace fp
