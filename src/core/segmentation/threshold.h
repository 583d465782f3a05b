#pragma once
// Thresholding and histogram-based threshold suggestion.
#include <array>
#include <cstdint>
#include <utility>

#include "core/binary_mask.h"
#include "core/progress.h"
#include "core/volume.h"

namespace fp {

using Histogram = std::array<int64_t, 256>;

/// Counts voxels per intensity.
Histogram computeHistogram(const Volume& volume);

/// The darkest and brightest intensity present ({255, 0} for no voxels), on all cores: what the histogram's ends
/// say, in a pass that stops once it has seen 0 and 255.
std::pair<int, int> intensityRange(const Volume& volume);

/// Otsu's threshold over the voxels with intensity > 0 (zero is "outside the scan" in reconstructed ultrasound).
/// Returns the smallest T such that voxels >= T form the brighter class; 128 when the volume has no contrast.
uint8_t suggestThreshold(const Histogram& histogram);

/// The intensity below which the given fraction (0..1) of voxels lie.
uint8_t histogramPercentile(const Histogram& histogram, double fraction);

/// Mask of voxels with intensity >= threshold (candidate tissue), on all cores. Throws CancelledError if cancelled.
BinaryMask thresholdVolume(const Volume& volume, uint8_t threshold, const Progress& progress = {});

}  // namespace fp
