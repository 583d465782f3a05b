#include "core/segmentation/connected_components.h"

#include <cassert>
#include <chrono>

#include "core/segmentation/mask_runs.h"

namespace fp {
namespace {

double secondsSince(std::chrono::steady_clock::time_point& start)
{
    const auto now = std::chrono::steady_clock::now();
    const double seconds = std::chrono::duration<double>(now - start).count();
    start = now;
    return seconds;
}

}  // namespace

ComponentReport keepLargestComponent(BinaryMask& mask, Connectivity connectivity, const Progress& progress)
{
    assert(mask.data.size() == static_cast<size_t>(mask.voxelCount()));
    progress.report("components", 0.0);
    const runs::LabelledRuns labelled = runs::labelThreshold(mask.data.data(), mask.dims, 1, connectivity, progress);
    progress.report("components", 0.5);
    if (labelled.sizes.empty()) return {};
    const uint32_t kept = runs::largestLabel(labelled);
    const runs::MaskRuns selection = runs::selectLabel(labelled, kept);
    runs::writeMask({&selection}, mask, true);
    progress.report("components", 1.0);
    return runs::reportSelection(labelled, kept);
}

int64_t fillCavities(BinaryMask& mask, const Progress& progress)
{
    assert(mask.data.size() == static_cast<size_t>(mask.voxelCount()));
    progress.report("cavities", 0.0);
    const runs::LabelledRuns solid = runs::labelThreshold(mask.data.data(), mask.dims, 1, Connectivity::Six, progress);
    progress.report("cavities", 0.5);
    if (solid.runs.runs.empty()) return 0;
    const runs::MaskRuns enclosed = runs::enclosedBackground(solid.runs, progress);
    progress.report("cavities", 0.9);
    runs::writeMask({&enclosed}, mask, false);
    progress.report("cavities", 1.0);
    return runs::voxelCount(enclosed);
}

LargestComponentMask segmentLargestComponent(const Volume& volume, uint8_t threshold, Connectivity connectivity,
                                             bool fill_cavities, const Progress& progress,
                                             LargeVector<uint8_t>* release_voxels)
{
    assert(volume.voxels.size() == static_cast<size_t>(volume.voxelCount()));
    LargestComponentMask result;
    auto clock = std::chrono::steady_clock::now();
    progress.report("threshold", 0.0);
    runs::LabelledRuns labelled = runs::labelThreshold(volume.voxels.data(), volume.dims, threshold, connectivity, progress);
    if (release_voxels != nullptr) LargeVector<uint8_t>().swap(*release_voxels);  // the mask below takes their place
    progress.report("threshold", 1.0);
    result.threshold_seconds = secondsSince(clock);

    progress.report("components", 0.0);
    result.mask = BinaryMask(volume.dims);
    if (labelled.sizes.empty()) return result;
    uint32_t kept = runs::largestLabel(labelled);
    result.components = runs::reportSelection(labelled, kept);
    runs::MaskRuns selection = runs::selectLabel(labelled, kept);
    labelled = {};
    if (connectivity == Connectivity::Eighteen || connectivity == Connectivity::TwentySix) {
        progress.report("components", 0.5);
        const runs::LabelledRuns pieces = runs::labelRuns(selection, Connectivity::Tetrahedral14, progress);
        progress.report("components", 0.8);
        kept = runs::largestLabel(pieces);
        const ComponentReport split = runs::reportSelection(pieces, kept);
        result.surface_split_voxels = split.discarded_voxels;
        result.components.kept_voxels = split.kept_voxels;
        selection = runs::selectLabel(pieces, kept);
    }
    runs::writeMask({&selection}, result.mask, false);
    progress.report("components", 1.0);
    result.components_seconds = secondsSince(clock);

    if (fill_cavities) {
        progress.report("cavities", 0.0);
        const runs::MaskRuns enclosed = runs::enclosedBackground(selection, progress);
        progress.report("cavities", 0.9);
        runs::writeMask({&enclosed}, result.mask, false);
        result.cavity_voxels_filled = runs::voxelCount(enclosed);
        progress.report("cavities", 1.0);
    }
    result.cavities_seconds = secondsSince(clock);
    return result;
}

}  // namespace fp
