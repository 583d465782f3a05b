#include "core/pipeline.h"

#include <chrono>

#include "core/error.h"
#include "core/marching_tetrahedra.h"
#include "core/stl.h"
#include "core/threshold.h"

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

}  // namespace

SegmentationResult segmentPrintMask(const Volume& volume, const PipelineOptions& options, const Progress& progress)
{
    SegmentationResult result;
    StageTimer timer(result.timings);
    if (volume.voxelCount() == 0) throw Error("", "volume", "the volume is empty");
    if ((volume.dims[0] + 2) * (volume.dims[1] + 2) * (volume.dims[2] + 2) > int64_t{UINT32_MAX})
        throw Error("", "volume", "more than 4 billion voxels; crop or downsample the volume first");
    if (options.threshold) {
        if (*options.threshold < 0 || *options.threshold > 255)
            throw Error("", "threshold", "must be 0..255, got " + std::to_string(*options.threshold));
        result.threshold = static_cast<uint8_t>(*options.threshold);
    } else {
        result.threshold = suggestThreshold(computeHistogram(volume));
        result.threshold_was_suggested = true;
    }
    result.mask = thresholdVolume(volume, result.threshold, progress);
    timer.finish("threshold");

    result.components = keepLargestComponent(result.mask, options.connectivity, progress);
    if (result.components.kept_voxels == 0)
        throw Error("", "threshold",
                    "no voxel is at or above the threshold " + std::to_string(result.threshold) +
                        "; choose a lower threshold");
    if (options.connectivity != Connectivity::Six) {
        const ComponentReport split = keepLargestComponent(result.mask, Connectivity::Tetrahedral14, progress);
        result.surface_split_voxels = split.discarded_voxels;
        result.components.kept_voxels = split.kept_voxels;
    }
    timer.finish("components");

    if (options.fill_cavities) result.cavity_voxels_filled = fillCavities(result.mask, progress);
    timer.finish("cavities");
    return result;
}

PrintMesh buildPrintMesh(const Volume& volume, const PipelineOptions& options, const Progress& progress,
                         const SurfaceExtractor& extractor, const std::string& extractor_name)
{
    PrintMesh result;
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
    progress.report("verify", 0.0);
    const MeshCheck check = checkMesh(weldByPosition(readStl(file.tempPath())));
    progress.report("verify", 1.0);
    if (!check.printable())
        throw MeshCheckError(path.string(), "mesh check", "refusing to write a mesh a slicer cannot print: " +
                                                              check.problems());
    file.commit();
    return check;
}

}  // namespace fp
