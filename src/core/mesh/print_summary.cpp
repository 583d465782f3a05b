#include "core/mesh/print_summary.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/parallel_for.h"

namespace fp {

namespace {

// One block's share of the summary: its corners' bounding box and its triangles' sums, in triangle order.
struct BlockSums {
    std::array<double, 3> lo{INFINITY, INFINITY, INFINITY};
    std::array<double, 3> hi{-INFINITY, -INFINITY, -INFINITY};
    double volume6 = 0.0, area = 0.0, shell = 0.0;
};

BlockSums sumBlock(const TriangleMesh& mesh, const FilamentModel& model, size_t begin, size_t end)
{
    const double wall = model.perimeters * model.line_width_mm;
    const double cap = model.top_bottom_layers * model.layer_height_mm;
    BlockSums sums;
    // The box in float, as the corners are (the same comparisons as in double), widened once at the end.
    std::array<float, 3> lo{INFINITY, INFINITY, INFINITY}, hi{-INFINITY, -INFINITY, -INFINITY};
    for (size_t f = begin; f < end; ++f) {
        for (const uint32_t v : mesh.triangles[f])
            for (int k = 0; k < 3; ++k) {
                lo[k] = std::min(lo[k], mesh.vertices[v][k]);
                hi[k] = std::max(hi[k], mesh.vertices[v][k]);
            }
        const TriangleGeometry g = triangleGeometry(mesh, f);
        const auto& n = g.normal;
        const double twice = g.twice_area;
        sums.volume6 += g.volume6;
        if (!(twice > 0.0)) continue;
        sums.area += 0.5 * twice;
        // A wall's share grows with the normal's horizontal part, a cap's with its vertical one: the triangle's area
        // times sin and cos of its tilt, without dividing by the area.
        sums.shell += 0.5 * std::max(wall * std::sqrt(n[0] * n[0] + n[1] * n[1]), cap * std::abs(n[2]));
    }
    for (int k = 0; k < 3; ++k) {
        sums.lo[k] = lo[k];
        sums.hi[k] = hi[k];
    }
    return sums;
}

}  // namespace

PrintSummary summarizePrint(const TriangleMesh& mesh, const FilamentModel& model)
{
    PrintSummary summary;
    summary.triangles = static_cast<int64_t>(mesh.triangles.size());
    summary.stl_bytes = 84 + 50 * summary.triangles;
    if (mesh.triangles.empty()) return summary;
    // Fixed blocks on all cores, their sums added in block order: the same numbers for any thread count.
    constexpr size_t kBlock = size_t{1} << 15;
    std::vector<BlockSums> blocks((mesh.triangles.size() + kBlock - 1) / kBlock);
    parallelFor(static_cast<int64_t>(blocks.size()), [&](int64_t first, int64_t last) {
        for (auto b = static_cast<size_t>(first); b < static_cast<size_t>(last); ++b)
            blocks[b] = sumBlock(mesh, model, b * kBlock, std::min(mesh.triangles.size(), (b + 1) * kBlock));
    }, 1);
    std::array<double, 3> lo{INFINITY, INFINITY, INFINITY};
    std::array<double, 3> hi{-INFINITY, -INFINITY, -INFINITY};
    double volume6 = 0.0, area = 0.0, shell = 0.0;
    for (const BlockSums& b : blocks) {
        for (int k = 0; k < 3; ++k) {
            lo[k] = std::min(lo[k], b.lo[k]);
            hi[k] = std::max(hi[k], b.hi[k]);
        }
        volume6 += b.volume6;
        area += b.area;
        shell += b.shell;
    }
    for (int k = 0; k < 3; ++k) summary.size_mm[k] = hi[k] - lo[k];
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
