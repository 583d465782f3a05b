#include "core/pipeline.h"

#include <algorithm>
#include <cassert>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "core/error.h"
#include "core/mesh/marching_tetrahedra.h"
#include "core/io/stl.h"
#include "core/segmentation/threshold.h"

namespace fp {
namespace {

class StageTimer {
public:
    explicit StageTimer(std::vector<StageTiming>& timings) : m_timings(timings) {}
    void finish(const char* stage)
    {
        const auto now = std::chrono::steady_clock::now();
        m_timings.push_back({stage, std::chrono::duration<double>(now - m_start).count()});
        m_start = now;
    }

private:
    std::vector<StageTiming>& m_timings;
    std::chrono::steady_clock::time_point m_start = std::chrono::steady_clock::now();
};

// A float32 STL cannot place vertices farther out than this (mm) with sub-voxel precision; 1 km is no scan.
constexpr double kMaxCoordinateMm = 1e6;
// A half-voxel step must be at least this fraction of the largest coordinate (2^-18, i.e. 32 float32 steps),
// or smoothing and the slicer's weld by position merge neighbouring vertices.
constexpr double kMinRelativeStep = 1.0 / 262144.0;

const char* axisName(size_t axis) { return axis == 0 ? "x" : axis == 1 ? "y" : "z"; }

std::string number(double value)
{
    char text[32];
    std::snprintf(text, sizeof text, "%.6g", value);
    return text;
}

std::string dimsText(const std::array<int64_t, 3>& dims)
{
    return std::to_string(dims[0]) + " x " + std::to_string(dims[1]) + " x " + std::to_string(dims[2]);
}

// A volume one voxel thick along an axis is a slice, not a scan (this also refuses 1 x 1 x 1).
void checkShape(const Volume& volume)
{
    if (volume.voxelCount() <= 0 || volume.voxels.size() != static_cast<size_t>(volume.voxelCount()))
        throw Error("", "volume", "the volume is empty");
    for (size_t axis = 0; axis < 3; ++axis) {
        if (volume.dims[axis] < 2)
            throw Error("", "dimensions",
                        dimsText(volume.dims) + " voxels is one voxel thick along " + axisName(axis) +
                            ": a single slice, not a 3-D volume; FetalPrint needs at least 2 voxels along each axis");
    }
}

// Spacing, direction and origin must give finite float32 vertex positions that stay apart (see the constants).
void checkGeometry(const Volume& volume)
{
    std::array<double, 3> step{};
    for (size_t axis = 0; axis < 3; ++axis) {
        if (!(std::isfinite(volume.spacing[axis]) && volume.spacing[axis] > 0.0))
            throw Error("", "spacing",
                        std::string("the ") + axisName(axis) + " spacing must be a positive number of mm, got " +
                            number(volume.spacing[axis]));
        const double* d = volume.direction.data();
        step[axis] = volume.spacing[axis] * std::hypot(d[axis], d[3 + axis], d[6 + axis]);
        if (!(std::isfinite(step[axis]) && step[axis] > 0.0))
            throw Error("", "direction", std::string("the ") + axisName(axis) + " axis direction is zero or not finite");
        const double extent = step[axis] * static_cast<double>(volume.dims[axis]);
        if (!(extent <= kMaxCoordinateMm))
            throw Error("", "spacing",
                        "the volume is " + number(extent) + " mm long along " + axisName(axis) +
                            "; FetalPrint prints objects up to " + number(kMaxCoordinateMm) + " mm");
    }
    double farthest = 0.0;
    for (int corner = 0; corner < 8; ++corner) {
        const auto at = [&](size_t axis) {
            return (corner >> axis) & 1 ? static_cast<double>(volume.dims[axis]) - 0.5 : -0.5;
        };
        for (const double c : volume.toPhysical(at(0), at(1), at(2))) farthest = std::max(farthest, std::abs(c));
    }
    if (!(farthest <= kMaxCoordinateMm))
        throw Error("", "origin",
                    "the volume lies " + number(farthest) + " mm from the origin; an STL needs coordinates within " +
                        number(kMaxCoordinateMm) + " mm");
    for (size_t axis = 0; axis < 3; ++axis) {
        if (0.5 * step[axis] < farthest * kMinRelativeStep)
            throw Error("", "spacing",
                        std::string("the ") + axisName(axis) + " spacing of " + number(volume.spacing[axis]) +
                            " mm is too fine to print " + number(farthest) +
                            " mm from the origin: float32 STL coordinates cannot keep the voxels apart");
    }
}

// The voxels must hold something to separate: refuses blank, all-NaN and constant volumes.
void checkContrast(const Volume& volume, int darkest, int brightest)
{
    if (darkest != brightest) return;
    const IntensityMapping& m = volume.mapping;
    if (m.non_finite_samples == volume.voxelCount())
        throw Error("", "volume", "every sample is NaN or infinite: the file holds no image data");
    if (m.identity() && brightest == 0) throw Error("", "volume", "every voxel is 0: the volume is blank");
    throw Error("", "volume",
                "every voxel has the same value (" + number(m.toSource(brightest)) +
                    "): without contrast nothing can be told apart from the background");
}

// The darkest and brightest intensity present. Precondition: the histogram counts at least one voxel.
std::pair<int, int> intensityRange(const Histogram& histogram)
{
    int darkest = 0;
    while (darkest < 255 && histogram[darkest] == 0) ++darkest;
    int brightest = 255;
    while (brightest > 0 && histogram[brightest] == 0) --brightest;
    return {darkest, brightest};
}

// Everything at or above the threshold (after_filling: with its cavities filled) is the whole volume.
[[noreturn]] void refuseWholeVolume(uint8_t threshold, int darkest, const Histogram& histogram, bool after_filling)
{
    const std::string t = std::to_string(threshold);
    const std::string what = after_filling ? "what is at or above the threshold " + t + " encloses all the rest"
                                           : "every voxel is at or above the threshold " + t;
    throw Error("", "threshold",
                what + ", so the print would be a solid block the size of the whole volume; raise the threshold "
                       "(the darkest voxel is " + std::to_string(darkest) + ", the suggested threshold " +
                    std::to_string(suggestThreshold(histogram)) + ")");
}

}  // namespace

SegmentationResult segmentPrintMask(const Volume& volume, const PipelineOptions& options, const Progress& progress)
{
    SegmentationResult result;
    StageTimer timer(result.timings);
    checkShape(volume);
    if (options.crop) validateCropBox(*options.crop, volume.dims);
    for (const ScissorsCut& cut : options.scissors) validateScissorsCut(cut);
    if ((volume.dims[0] + 2) * (volume.dims[1] + 2) * (volume.dims[2] + 2) > int64_t{UINT32_MAX})
        throw Error("", "volume", "more than 4 billion voxels; crop or downsample the volume first");
    progress.report("threshold", 0.0);
    const Histogram histogram = computeHistogram(volume);
    const auto [darkest, brightest] = intensityRange(histogram);
    checkContrast(volume, darkest, brightest);
    if (options.threshold) {
        if (*options.threshold < 0 || *options.threshold > 255)
            throw Error("", "threshold", "must be 0..255, got " + std::to_string(*options.threshold));
        result.threshold = static_cast<uint8_t>(*options.threshold);
    } else {
        result.threshold = suggestThreshold(histogram);
        result.threshold_was_suggested = true;
    }
    if (result.threshold > brightest)
        throw Error("", "threshold",
                    "no voxel is at or above the threshold " + std::to_string(result.threshold) +
                        "; choose a lower threshold (the brightest voxel is " + std::to_string(brightest) + ")");
    if (result.threshold <= darkest) refuseWholeVolume(result.threshold, darkest, histogram, false);
    result.mask = thresholdVolume(volume, result.threshold, progress);
    result.region_removed_voxels = applyCropMask(result.mask, options.crop, options.scissors, progress);
    if (result.region_removed_voxels > 0 && !std::any_of(result.mask.data.begin(), result.mask.data.end(),
                                                         [](uint8_t v) { return v != 0; }))
        throw Error("", "crop", "nothing at or above the threshold " + std::to_string(result.threshold) +
                                    " is left inside the crop box and scissors cuts; widen the box or undo a cut");
    timer.finish("threshold");

    result.components = keepLargestComponent(result.mask, options.connectivity, progress);
    assert(result.components.kept_voxels > 0);  // the threshold is at most the brightest voxel
    if (options.connectivity != Connectivity::Six) {
        const ComponentReport split = keepLargestComponent(result.mask, Connectivity::Tetrahedral14, progress);
        result.surface_split_voxels = split.discarded_voxels;
        result.components.kept_voxels = split.kept_voxels;
    }
    timer.finish("components");

    if (options.fill_cavities) result.cavity_voxels_filled = fillCavities(result.mask, progress);
    if (result.components.kept_voxels + result.cavity_voxels_filled == volume.voxelCount())
        refuseWholeVolume(result.threshold, darkest, histogram, true);
    timer.finish("cavities");
    return result;
}

PrintMesh buildPrintMesh(const Volume& volume, const PipelineOptions& options, const Progress& progress,
                         const SurfaceExtractor& extractor, const std::string& extractor_name)
{
    PrintMesh result;
    checkShape(volume);
    checkGeometry(volume);
    result.segmentation = segmentPrintMask(volume, options, progress);
    result.timings = result.segmentation.timings;
    StageTimer timer(result.timings);
    result.extractor = extractor ? extractor_name : "cpu";
    result.mesh = extractor ? extractor(result.segmentation.mask, progress)
                            : extractMarchingTetrahedra(result.segmentation.mask, progress);
    transformToPhysical(result.mesh, volume);
    timer.finish("surface");
    result.smoothing = smoothMesh(result.mesh, options.smoothing, progress);
    timer.finish("smoothing");
    progress.report("check", 0.0);
    result.check = checkMesh(result.mesh);
    progress.report("check", 1.0);
    timer.finish("check");
    return result;
}

MeshCheck exportPrintableStl(const std::filesystem::path& path, const TriangleMesh& mesh,
                             const std::string& description, const Progress& progress)
{
    if (mesh.empty()) throw MeshCheckError(path.string(), "mesh check", "the mesh is empty; nothing to print");
    AtomicFile file(path);
    writeStl(file, mesh, stlHeader(description), progress);
    file.finishWriting();
    // Reports between the steps: on a large mesh each takes a good fraction of a second.
    progress.report("verify", 0.0);
    const TriangleMesh written = readStl(file.tempPath());
    progress.report("verify", 0.25);
    const TriangleMesh welded = weldByPosition(written);
    progress.report("verify", 0.5);
    const MeshCheck check = checkMesh(welded);
    progress.report("verify", 1.0);
    if (!check.printable())
        throw MeshCheckError(path.string(), "mesh check", "refusing to write a mesh a slicer cannot print: " +
                                                              check.problems());
    file.commit();
    return check;
}

}  // namespace fp
