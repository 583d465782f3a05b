#pragma once
// Run-length labelling of binary masks, the engine under connected_components.h: a mask is held as its x-runs
// (maximal intervals of set voxels along a row), labelled by union-find over the runs of neighbouring rows in
// two passes, split over z slabs on all cores. Memory is 12 bytes per run plus 4 per row, never per voxel.
// Internal to src/core/segmentation (the public functions are in connected_components.h and threshold.h).
#include <array>
#include <cstdint>
#include <vector>

#include "core/binary_mask.h"
#include "core/progress.h"
#include "core/segmentation/connected_components.h"

namespace fp::runs {

/// Voxels [begin, end) of one row.
struct Run {
    uint32_t begin;
    uint32_t end;
    uint32_t length() const { return end - begin; }
};

/// The runs of a grid of rows (row = z * dims[1] + y), in row order and, within a row, in x order; so run order
/// is the x-fastest order of the runs' first voxels.
struct MaskRuns {
    std::array<int64_t, 3> dims{0, 0, 0};
    std::vector<uint32_t> row_start;  ///< rows + 1 entries: the runs of row r are [row_start[r], row_start[r + 1])
    std::vector<Run> runs;

    int64_t rowCount() const { return dims[1] * dims[2]; }
};

/// Runs with a dense component label each, labels numbered in the order of their first run.
struct LabelledRuns {
    MaskRuns runs;
    std::vector<uint32_t> label;  ///< per run
    std::vector<uint32_t> sizes;  ///< voxels per label
};

/// Bit i of the result is set when p[i] >= threshold, for i in 0..63 (reads 64 bytes).
uint64_t atLeastBits64(const uint8_t* p, uint8_t threshold);
/// The same without SIMD intrinsics (the fallback on targets without SSE2; tested against the former).
uint64_t atLeastBits64Portable(const uint8_t* p, uint8_t threshold);

/// Labels the runs of the voxels >= threshold of a grid of uint8 values (x fastest) under the connectivity.
/// Precondition: voxels holds dims[0] * dims[1] * dims[2] values, fewer than 2^32.
/// Stops early when progress is cancelled (the caller then reports, which throws).
LabelledRuns labelThreshold(const uint8_t* voxels, std::array<int64_t, 3> dims, uint8_t threshold,
                            Connectivity connectivity, const Progress& progress);

/// Labels given runs under the connectivity (for runs that are already a selection, e.g. one component).
/// Stops early when progress is cancelled.
LabelledRuns labelRuns(const MaskRuns& runs, Connectivity connectivity, const Progress& progress);

/// The first label (in label order) of the largest size; labelled must have at least one label.
uint32_t largestLabel(const LabelledRuns& labelled);

/// The report of selecting `kept` among the labels.
ComponentReport reportSelection(const LabelledRuns& labelled, uint32_t kept);

/// The runs that carry the given label, as a grid of the same dims.
MaskRuns selectLabel(const LabelledRuns& labelled, uint32_t kept);

/// The background runs enclosed by the set runs (not 6-connected to the grid border), in the same grid.
/// Precondition: solid has at least one run. Stops early when progress is cancelled.
MaskRuns enclosedBackground(const MaskRuns& solid, const Progress& progress);

/// Sets the voxels of every given run set to 1 (with clear, every other voxel to 0), on all cores.
/// Precondition: each set's dims equal mask.dims.
void writeMask(const std::vector<const MaskRuns*>& sets, BinaryMask& mask, bool clear);

/// The voxels covered by the runs.
int64_t voxelCount(const MaskRuns& runs);

}  // namespace fp::runs
