#pragma once
// The printer's frame: the model rotated so that its flat base faces down on z = 0, centred on x = y = 0 and
// scaled to the print size; and what a slicer would still have to support in that frame.
#include <array>
#include <cstdint>
#include <optional>

#include "core/mesh/plane_cut.h"
#include "core/mesh/triangle_mesh.h"

namespace fp {

struct PrintFrameOptions {
    std::optional<CutPlane> base;          ///< the plane of the flat base (PlaneCutResult::plane); its normal becomes +z
    std::optional<double> size_mm;         ///< longest side of the model's bounding box at print size
    std::optional<double> scale_percent;   ///< instead of size_mm: 100 = scan size
};

/// A similarity transform p' = scale * R p + translation, and the model's size after it.
struct PrintFrame {
    std::array<double, 9> rotation{1, 0, 0, 0, 1, 0, 0, 0, 1};  ///< row-major
    std::array<double, 3> translation{0, 0, 0};
    double scale = 1.0;
    bool printer_frame = false;             ///< false: the identity (no base, no size): the scan's mm frame
    std::array<double, 3> size_mm{0, 0, 0};  ///< bounding-box extents after the transform

    std::array<double, 3> apply(const std::array<double, 3>& p) const;
    /// The inverse: a point of the printer's frame back in the scan's frame.
    std::array<double, 3> unapply(const std::array<double, 3>& p) const;
};

/// Computes the frame: with a base, R turns its normal to +z and the base plane goes to z = 0; with a base or a
/// size, the model is centred on x = y = 0 and (without a base) its lowest point goes to z = 0; the scale makes
/// the longest side size_mm (or scale_percent / 100). With neither, the identity. Cheap: one pass, no copy.
/// Throws Error (field "print size") for a size or scale that is not a positive finite number or both given.
PrintFrame computePrintFrame(const TriangleMesh& mesh, const PrintFrameOptions& options);

/// Moves the mesh into the frame; vertices that land a float step below z = 0 (the base) are set to 0.
void applyPrintFrame(TriangleMesh& mesh, const PrintFrame& frame);

/// Down-facing surface a slicer would support: faces whose normal points down more steeply than the overhang
/// angle from the horizontal (45°: the usual limit), other than the base lying on z = 0.
struct OverhangReport {
    double area_mm2 = 0.0;
    int64_t triangles = 0;
    std::array<double, 3> centroid_mm{0, 0, 0};  ///< area-weighted, in the mesh's frame
};

/// Measures the overhang of a mesh in the printer's frame (z up). Faces with every vertex within 0.05 mm of
/// z = 0 are the base and do not count. Never throws.
OverhangReport measureOverhang(const TriangleMesh& mesh, double overhang_angle_deg = 45.0);

}  // namespace fp
