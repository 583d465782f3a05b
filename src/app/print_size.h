#pragma once
// The size the model is printed at: the scan's own millimetres, a target length for the model's longest side,
// or a scale in percent; and the printed dimensions that follow from what will print. Pure math for the panel
// and the export.
#include <array>
#include <optional>

#include "core/binary_mask.h"
#include "core/segmentation/crop_mask.h"

namespace fp::app {

struct PrintSize {
    enum class Mode { ScanSize, LongestSideMm, Percent };
    Mode mode = Mode::ScanSize;
    double value = 100.0;  ///< mm for LongestSideMm, percent for Percent; unused for ScanSize

    bool operator==(const PrintSize&) const = default;
};

/// The smallest and largest value the panel offers for each mode (mm, percent).
constexpr double kMinLongestSideMm = 10.0;
constexpr double kMaxLongestSideMm = 400.0;
constexpr double kMinPercent = 1.0;
constexpr double kMaxPercent = 1000.0;

/// The model's extent in mm along the scan's axes: the print mask's bounding box (voxel boundaries, where the
/// surface lies before smoothing) times the spacing; empty when nothing will print.
std::optional<std::array<double, 3>> modelSizeMm(const fp::BinaryMask& mask, const std::array<double, 3>& spacing);

/// The uniform scale the export applies: 1 for ScanSize, value / 100 for Percent, value / the longest side of
/// model_mm for LongestSideMm. Precondition: model_mm is positive along every axis.
double printScale(const PrintSize& size, const std::array<double, 3>& model_mm);

}  // namespace fp::app
