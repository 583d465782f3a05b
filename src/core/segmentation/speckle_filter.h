#pragma once
// Speckle filters for the grey volume, applied before the threshold: a 3×3×3 or 5×5×5 median, or a separable
// Gaussian with σ in millimetres (each axis' spacing honoured). Edges replicate the border voxel. Every filter
// uses all cores, and its output is identical for any thread count.
#include <optional>
#include <string>
#include <string_view>

#include "core/progress.h"
#include "core/volume.h"

namespace fp {

enum class SpeckleFilterKind { None, Median3, Median5, Gaussian };

/// A filter choice: the kind and, for the Gaussian, σ in mm.
struct SpeckleFilter {
    SpeckleFilterKind kind = SpeckleFilterKind::None;
    double sigma_mm = 1.0;  ///< Gaussian only: standard deviation in mm, in (0, kMaxGaussianSigmaMm]
};

/// The largest Gaussian σ parseSpeckleFilter() accepts, in mm.
inline constexpr double kMaxGaussianSigmaMm = 10.0;

/// The filter as the CLI writes it: "none", "median3", "median5", "gaussian:1.5".
std::string speckleFilterName(const SpeckleFilter& filter);

/// Parses "none", "median3", "median5" or "gaussian:SIGMA" (SIGMA in mm, 0 < SIGMA <= kMaxGaussianSigmaMm).
/// Returns nullopt for anything else.
std::optional<SpeckleFilter> parseSpeckleFilter(std::string_view text);

/// Each voxel becomes the median of its (2·radius + 1)³ neighbourhood, edges replicated.
/// radius must be 1 or 2; volume.voxels.size() must be volume.voxelCount().
/// Reports stage "filter" at least every ~100 ms; throws CancelledError when cancelled.
Volume medianFilter(const Volume& volume, int radius, const Progress& progress = {});

/// Gaussian smoothing with σ = sigma_mm / spacing[a] voxels along axis a, truncated at 3σ and normalised,
/// edges replicated, rounded to the nearest uint8. sigma_mm must be > 0 and finite.
/// Reports stage "filter" at least every ~100 ms; throws CancelledError when cancelled.
Volume gaussianFilter(const Volume& volume, double sigma_mm, const Progress& progress = {});

/// The filter chosen: medianFilter(), gaussianFilter(), or an unchanged copy for None.
Volume applySpeckleFilter(const Volume& volume, const SpeckleFilter& filter, const Progress& progress = {});

}  // namespace fp
