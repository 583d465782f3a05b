#include "core/pipeline.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdio>
#include <future>
#include <optional>

#include "core/error.h"
#include "core/huge_page_allocator.h"
#include "core/mesh/marching_tetrahedra.h"
#include "core/io/stl.h"
#include "core/io/threemf_writer.h"
#include "core/segmentation/threshold.h"

namespace fp {
namespace {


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
std::pair<int, int> histogramRange(const Histogram& histogram)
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

bool sameSegmentationInputs(const PipelineOptions& a, const PipelineOptions& b)
{
    return a.threshold == b.threshold && a.connectivity == b.connectivity && a.fill_cavities == b.fill_cavities &&
           a.crop == b.crop && a.scissors == b.scissors;
}

namespace {

// The volume's histogram, worked out when first needed (or the caller's): with a threshold given, only the
// messages that refuse a whole-volume print need it, and the intensity range comes from a faster pass.
class LazyHistogram {
public:
    LazyHistogram(const Volume& volume, const Histogram* known) : m_volume(volume), m_known(known) {}
    const Histogram& get()
    {
        if (m_known != nullptr) return *m_known;
        if (!m_value) m_value = computeHistogram(m_volume);
        return *m_value;
    }

private:
    const Volume& m_volume;
    const Histogram* m_known;
    std::optional<Histogram> m_value;
};

// segmentPrintMask() on a volume whose shape has been checked.
// release_voxels: see segmentLargestComponent() (the crop path reads the voxels to the end).
SegmentationResult segmentCheckedVolume(const Volume& volume, const PipelineOptions& options, const Progress& progress,
                                        const Histogram* known_histogram, LargeVector<uint8_t>* release_voxels = nullptr)
{
    SegmentationResult result;
    StageClock clock(result.timings);
    if (options.crop) validateCropBox(*options.crop, volume.dims);
    for (const ScissorsCut& cut : options.scissors) validateScissorsCut(cut);
    if ((volume.dims[0] + 2) * (volume.dims[1] + 2) * (volume.dims[2] + 2) > int64_t{UINT32_MAX})
        throw Error("", "volume", "more than 4 billion voxels; crop or downsample the volume first");
    progress.report(Stage::Threshold, 0.0);
    LazyHistogram histogram(volume, known_histogram);
    const auto [darkest, brightest] = known_histogram != nullptr || !options.threshold ? histogramRange(histogram.get())
                                                                                      : intensityRange(volume);
    checkContrast(volume, darkest, brightest);
    if (options.threshold) {
        if (*options.threshold < 0 || *options.threshold > 255)
            throw Error("", "threshold", "must be 0..255, got " + std::to_string(*options.threshold));
        result.threshold = static_cast<uint8_t>(*options.threshold);
    } else {
        result.threshold = suggestThreshold(histogram.get());
        result.threshold_was_suggested = true;
    }
    if (result.threshold > brightest)
        throw Error("", "threshold",
                    "no voxel is at or above the threshold " + std::to_string(result.threshold) +
                        "; choose a lower threshold (the brightest voxel is " + std::to_string(brightest) + ")");
    if (result.threshold <= darkest) refuseWholeVolume(result.threshold, darkest, histogram.get(), false);
    if (options.crop || !options.scissors.empty()) {
        // A region to cut: the threshold mask is made whole first, cut, then labelled.
        result.mask = thresholdVolume(volume, result.threshold, progress);
        result.region_removed_voxels = applyCropMask(result.mask, options.crop, options.scissors, progress);
        if (result.region_removed_voxels > 0 && !std::any_of(result.mask.data.begin(), result.mask.data.end(),
                                                             [](uint8_t v) { return v != 0; }))
            throw Error("", "crop", "nothing at or above the threshold " + std::to_string(result.threshold) +
                                        " is left inside the crop box and scissors cuts; widen the box or undo a cut");
        clock.finish(Stage::Threshold);
        result.components = keepLargestComponent(result.mask, options.connectivity, progress);
        if (options.connectivity != Connectivity::Six) {
            const ComponentReport split = keepLargestComponent(result.mask, Connectivity::Tetrahedral14, progress);
            result.surface_split_voxels = split.discarded_voxels;
            result.components.kept_voxels = split.kept_voxels;
        }
        clock.finish(Stage::Components);
        if (options.fill_cavities) result.cavity_voxels_filled = fillCavities(result.mask, progress);
        clock.finish(Stage::Cavities);
        if (result.components.kept_voxels + result.cavity_voxels_filled == volume.voxelCount())
            refuseWholeVolume(result.threshold, darkest, histogram.get(), true);
        return result;
    }
    LargestComponentMask segmented = segmentLargestComponent(volume, result.threshold, options.connectivity,
                                                             options.fill_cavities, progress, release_voxels);
    result.mask = std::move(segmented.mask);
    result.components = std::move(segmented.components);
    result.surface_split_voxels = segmented.surface_split_voxels;
    result.cavity_voxels_filled = segmented.cavity_voxels_filled;
    assert(result.components.kept_voxels > 0);  // the threshold is at most the brightest voxel
    clock.finish(Stage::Threshold);
    // The fused call times its own phases; the histogram and checks before it count as threshold.
    result.timings.back().seconds -= segmented.components_seconds + segmented.cavities_seconds;
    result.timings.push_back({Stage::Components, segmented.components_seconds});
    result.timings.push_back({Stage::Cavities, segmented.cavities_seconds});
    if (result.components.kept_voxels + result.cavity_voxels_filled == volume.voxelCount())
        refuseWholeVolume(result.threshold, darkest, histogram.get(), true);
    return result;
}

}  // namespace

SegmentationResult segmentPrintMask(const Volume& volume, const PipelineOptions& options, const Progress& progress,
                                    const Histogram* histogram)
{
    checkShape(volume);
    return segmentCheckedVolume(volume, options, progress, histogram);
}

namespace {

// The reports of a segmentation without its voxels.
SegmentationResult segmentationReports(const SegmentationResult& segmentation)
{
    SegmentationResult reports;
    reports.threshold = segmentation.threshold;
    reports.threshold_was_suggested = segmentation.threshold_was_suggested;
    reports.components = segmentation.components;
    reports.surface_split_voxels = segmentation.surface_split_voxels;
    reports.cavity_voxels_filled = segmentation.cavity_voxels_filled;
    reports.region_removed_voxels = segmentation.region_removed_voxels;
    reports.timings = segmentation.timings;
    return reports;
}

// Stage surface: the mask's surface in millimetres, by the extractor (or the CPU reference).
void extractSurface(const Volume& volume, const BinaryMask& mask, const Progress& progress,
                    const SurfaceExtractor& extractor, PrintMesh& result)
{
    StageClock clock(result.timings);
    result.surface = SurfaceReport{};
    result.mesh = extractor ? extractor(mask, progress, result.surface) : extractMarchingTetrahedra(mask, progress);
    transformToPhysical(result.mesh, volume);
    clock.finish(Stage::Surface);
}

// The stages after the surface: smoothing, then the in-memory check.
void finishPrintMesh(const PipelineOptions& options, const Progress& progress, PrintMesh& result)
{
    StageClock clock(result.timings);
    VertexRings rings;  // smoothing's, for the check while the topology stays as it is
    result.smoothing = smoothMesh(result.mesh, options.smoothing, progress, &rings);
    clock.finish(Stage::Smoothing);
    PrintOptions print_options;
    print_options.cut_plane = options.cut_plane;
    print_options.size_mm = options.print_size_mm;
    if (print_options.cut_plane) rings = VertexRings();  // the cut changes the topology; frees the memory too
    const std::optional<BaseReport> base = cutBase(result.mesh, print_options, progress);
    if (base) clock.finish(Stage::Cut);
    result.print = framePrint(result.mesh, print_options, base, progress);
    if (result.print.frame.printer_frame) clock.finish(Stage::Frame);
    const int64_t target = decimationTarget(options.max_triangles);
    if (target > 0 && static_cast<int64_t>(result.mesh.triangles.size()) > target) {
        const DecimationOptions decimation{target, options.max_decimation_error, DecimationMethod::Quadric};
        // Smoothing's rings become decimation's triangle fans (freed there before the collapses, its peak).
        result.mesh = decimateMesh(std::move(result.mesh), decimation, result.decimation, progress, std::move(rings));
        rings = VertexRings();
        result.print.summary.triangles = static_cast<int64_t>(result.mesh.triangles.size());
        result.print.summary.stl_bytes = stlFileBytes(result.print.summary.triangles);
        clock.finish(Stage::Decimate);
    }
    progress.report(Stage::Check, 0.0);
    // Decimation checked the mesh it returned; the fingerprint proves that it is this mesh.
    const MeshCheck& decimated = result.decimation.check;
    const bool reuse = decimated.triangle_count > 0 && decimated.mesh_fingerprint == meshFingerprint(result.mesh);
    const bool rings_apply = ringsFitMesh(rings, result.mesh);
    result.check = reuse ? decimated : checkMesh(result.mesh, progress, rings_apply ? &rings : nullptr);
    progress.report(Stage::Check, 1.0);
    clock.finish(Stage::Check);
}

}  // namespace

PrintMesh meshPrintMask(const Volume& volume, const SegmentationResult& segmentation, const PipelineOptions& options,
                        const Progress& progress, const SurfaceExtractor& extractor)
{
    const LargeBlockReuse reuse;  // a stage's large arrays, once freed, serve the next stage's
    assert(segmentation.mask.dims == volume.dims);
    PrintMesh result;
    checkGeometry(volume);
    result.segmentation = segmentationReports(segmentation);
    extractSurface(volume, segmentation.mask, progress, extractor, result);
    finishPrintMesh(options, progress, result);
    return result;
}

namespace {

// buildPrintMesh(); with release_voxels (the volume's own), those are freed as soon as the mask is made.
PrintMesh buildPrintMeshFrom(const Volume& volume, LargeVector<uint8_t>* release_voxels, const PipelineOptions& options,
                             const Progress& progress, const SurfaceExtractor& extractor)
{
    const LargeBlockReuse reuse;  // a stage's large arrays, once freed, serve the next stage's
    checkShape(volume);
    checkGeometry(volume);  // before segmenting: a bad spacing is refused at once
    PrintMesh result;
    // Freed voxels serve the mask's memory (the fused segmentation frees them once read) or else the surface's
    // arrays (LargeBlockReuse); only geometry is read from here on.
    result.segmentation = segmentCheckedVolume(volume, options, progress, nullptr, release_voxels);
    result.timings = result.segmentation.timings;
    if (release_voxels != nullptr) LargeVector<uint8_t>().swap(*release_voxels);
    extractSurface(volume, result.segmentation.mask, progress, extractor, result);
    result.segmentation.mask = {};  // released before smoothing: the peak is the mask or the mesh, not both
    finishPrintMesh(options, progress, result);
    return result;
}

}  // namespace

PrintMesh buildPrintMesh(const Volume& volume, const PipelineOptions& options, const Progress& progress,
                         const SurfaceExtractor& extractor)
{
    return buildPrintMeshFrom(volume, nullptr, options, progress, extractor);
}

PrintMesh buildPrintMeshFreeingVoxels(Volume& volume, const PipelineOptions& options, const Progress& progress,
                                      const SurfaceExtractor& extractor)
{
    return buildPrintMeshFrom(volume, &volume.voxels, options, progress, extractor);
}

ExportReport exportPrintableStl(const std::filesystem::path& path, const TriangleMesh& mesh,
                                const std::string& description, const Progress& progress, const MeshCheck* mesh_check)
{
    const LargeBlockReuse reuse;  // the write's buffer serves the read-back's
    if (mesh.empty()) throw MeshCheckError(path.string(), "mesh check", "the mesh is empty; nothing to print");
    ExportReport report;
    StageClock clock(report.timings);
    AtomicFile file(path);
    writeStl(file, mesh, stlHeader(description), progress);
    file.finishWriting();
    clock.finish(Stage::Write);
    // The fsync (waiting on the disk, ~50 ms for 60 MB here) runs while the file is verified from the page
    // cache; the file is renamed into place only after both. The future joins on every path out of here.
    std::future<void> synced = std::async(std::launch::async, [&file] { file.sync(); });
    // The file as written is checked as a slicer reads it: welded by float32 position. When its facets are the
    // mesh's triangles vertex for vertex and no two mesh vertices share a position, that weld is the mesh
    // itself, so the mesh is checked without a second copy; otherwise the file is read back and welded.
    progress.report(Stage::Verify, 0.0);
    std::vector<char> coincident;
    const bool weld_is_the_mesh =
        stlMatchesMesh(file.tempPath(), mesh, progress) && markCoincidentVertices(mesh.vertices, coincident) == 0;
    coincident = std::vector<char>();  // freed before the check
    progress.report(Stage::Verify, 0.5);
    if (!weld_is_the_mesh) report.check = checkMesh(weldByPosition(readStl(file.tempPath())), progress);
    else if (mesh_check != nullptr && mesh_check->mesh_fingerprint == meshFingerprint(mesh)) report.check = *mesh_check;
    else report.check = checkMesh(mesh, progress);
    progress.report(Stage::Verify, 1.0);
    if (!report.check.printable())
        throw MeshCheckError(path.string(), "mesh check", "refusing to write a mesh a slicer cannot print: " +
                                                              report.check.problems());
    synced.get();  // rethrows the fsync's OutputError
    file.commit();
    clock.finish(Stage::Verify);
    return report;
}

int64_t decimationTarget(int64_t max_triangles)
{
    if (max_triangles < 0) return stlTrianglesForBytes(kDefaultMaxStlBytes);
    return max_triangles == 0 ? 0 : std::max<int64_t>(max_triangles, 4);
}

ExportReport exportPrintable3mf(const std::filesystem::path& path, const TriangleMesh& mesh, const std::string& name,
                                const Progress& progress)
{
    const LargeBlockReuse reuse;
    if (mesh.empty()) throw MeshCheckError(path.string(), "mesh check", "the mesh is empty; nothing to print");
    ExportReport report;
    StageClock clock(report.timings);
    AtomicFile file(path);
    writeThreemf(file, mesh, name, progress);
    file.finishWriting();
    clock.finish(Stage::Write);
    std::future<void> synced = std::async(std::launch::async, [&file] { file.sync(); });  // as for the STL
    progress.report(Stage::Verify, 0.0);
    const ThreemfModel written = readThreemf(file.tempPath());
    progress.report(Stage::Verify, 0.5);
    report.check = checkMesh(written.mesh, progress);
    progress.report(Stage::Verify, 1.0);
    if (written.unit != "millimeter")
        throw MeshCheckError(path.string(), "unit", "the written 3MF says unit \"" + written.unit + "\"");
    if (!report.check.printable())
        throw MeshCheckError(path.string(), "mesh check", "refusing to write a mesh a slicer cannot print: " +
                                                              report.check.problems());
    synced.get();
    file.commit();
    clock.finish(Stage::Verify);
    return report;
}

}  // namespace fp
