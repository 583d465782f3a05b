#pragma once
// Breadth-first connected-component selection and cavity filling on binary masks. Linear in the voxel count
// however many components there are (each voxel is queued at most twice).
#include <cstdint>
#include <vector>

#include "core/binary_mask.h"
#include "core/progress.h"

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

}  // namespace fp
