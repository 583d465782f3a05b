#pragma once
// Connected-component selection and cavity filling on binary masks, by union-find over x-runs (see
// mask_runs.h): linear in the voxel count, on all cores, with memory per run rather than per voxel.
#include <cstdint>
#include <vector>

#include "core/binary_mask.h"
#include "core/progress.h"
#include "core/volume.h"

namespace fp {

/// Which voxels count as neighbours. Tetrahedral14 is the connectivity of the marching-tetrahedra surface
/// (the 6 face neighbours plus the 8 cube-split diagonals ±(1,1,0), ±(1,0,1), ±(0,1,1), ±(1,1,1)).
enum class Connectivity { Six = 6, Tetrahedral14 = 14, Eighteen = 18, TwentySix = 26 };

struct ComponentReport {
    int64_t component_count = 0;   ///< components found before selection
    std::vector<int64_t> largest_sizes;  ///< voxel counts of the largest components, descending (at most 10)
    int64_t kept_voxels = 0;       ///< voxels of the kept component
    int64_t discarded_voxels = 0;  ///< voxels of all other components
};

/// Keeps only the largest connected component of the mask (ties: the first in x-fastest order).
/// Precondition: (dims[0] + 2) * (dims[1] + 2) * (dims[2] + 2) < 2^32. An empty mask stays empty (component_count 0).
/// Throws CancelledError if progress is cancelled.
ComponentReport keepLargestComponent(BinaryMask& mask, Connectivity connectivity, const Progress& progress = {});

/// Sets every background voxel that is not 6-connected to the volume border, so the solid has no enclosed
/// cavities (one closed shell). Returns the number of voxels filled. Throws CancelledError if cancelled.
/// Precondition: as for keepLargestComponent().
int64_t fillCavities(BinaryMask& mask, const Progress& progress = {});

/// What segmentLargestComponent() produces.
struct LargestComponentMask {
    BinaryMask mask;               ///< the kept component, cavities filled when asked
    ComponentReport components;    ///< the selection under the connectivity; kept_voxels after the split
    int64_t surface_split_voxels = 0;  ///< voxels dropped because 18/26-connected pieces touch only diagonally
    int64_t cavity_voxels_filled = 0;
    double threshold_seconds = 0.0;   ///< reading the volume into labelled runs (threshold and first pass)
    double components_seconds = 0.0;  ///< merging, selecting, the split, writing the mask
    double cavities_seconds = 0.0;
};

/// thresholdVolume(), keepLargestComponent() and fillCavities() fused: the same mask as those calls in
/// sequence, in one read of the volume, without a mask-sized intermediate. For Eighteen and TwentySix the kept
/// component is further reduced to its largest Tetrahedral14 piece (so its surface is exactly one shell), as
/// a second keepLargestComponent(..., Tetrahedral14) would. Reports stages "threshold", "components", "cavities".
/// Precondition: as for keepLargestComponent(). An all-background result is empty (component_count 0).
/// release_voxels (the volume's own, or null): freed once the volume is read into runs, so that the mask takes
/// their memory (a LargeBlockReuse alive keeps it for the mask) rather than fresh memory, which the kernel must
/// clear and, on a VM, often the host fault in (the 300³ phantom's components stage: 11 ms → 2 ms).
/// Throws CancelledError if progress is cancelled.
LargestComponentMask segmentLargestComponent(const Volume& volume, uint8_t threshold, Connectivity connectivity,
                                             bool fill_cavities, const Progress& progress = {},
                                             LargeVector<uint8_t>* release_voxels = nullptr);

}  // namespace fp
