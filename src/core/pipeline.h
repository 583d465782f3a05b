#pragma once
// The pipeline that chains the stages: threshold → largest component → cavity fill → surface → smoothing →
// check → STL. Front ends (CLI, GUI) call these; each stage reports progress and can be cancelled.
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/binary_mask.h"
#include "core/segmentation/connected_components.h"
#include "core/segmentation/crop_mask.h"
#include "core/mesh/mesh_check.h"
#include "core/progress.h"
#include "core/mesh/smoothing.h"
#include "core/mesh/triangle_mesh.h"
#include "core/volume.h"

namespace fp {

struct PipelineOptions {
    std::optional<int> threshold;  ///< 0..255; empty = suggest from the histogram (Otsu)
    Connectivity connectivity = Connectivity::Six;
    bool fill_cavities = true;
    SmoothingOptions smoothing = defaultSmoothing(SmoothingMethod::Laplacian);
    std::optional<CropBox> crop;        ///< voxels outside it never print; empty = the whole volume
    std::vector<ScissorsCut> scissors;  ///< applied with the crop, before the connected components
};

/// Extracts a surface from a mask in voxel-index coordinates with the contract of extractMarchingTetrahedra().
/// The GPU extractor plugs in here; it may throw to ask for the CPU fallback.
using SurfaceExtractor = std::function<TriangleMesh(const BinaryMask&, const Progress&)>;

struct StageTiming {
    std::string stage;
    double seconds = 0.0;
};

struct SegmentationResult {
    BinaryMask mask;  ///< what will print: one component, cavities filled
    uint8_t threshold = 0;
    bool threshold_was_suggested = false;
    ComponentReport components;
    int64_t surface_split_voxels = 0;  ///< voxels dropped because 18/26-connected pieces touch only diagonally
    int64_t cavity_voxels_filled = 0;
    int64_t region_removed_voxels = 0;  ///< voxels at or above the threshold removed by the crop box and scissors
    std::vector<StageTiming> timings;
};

struct PrintMesh {
    SegmentationResult segmentation;
    TriangleMesh mesh;  ///< millimetres, outward normals
    SmoothingReport smoothing;
    MeshCheck check;    ///< of the in-memory indexed mesh
    std::string extractor = "cpu";
    std::vector<StageTiming> timings;  ///< all stages, segmentation included
};

/// Threshold, clear what the crop box and scissors cuts remove, keep the largest component, fill cavities. For 18/26 connectivity the kept component is further
/// reduced to its largest piece under the surface's own connectivity, so the surface is exactly one shell.
/// Throws Error (one line naming the field; see docs/bad_inputs.md) for a volume under 2 voxels along an axis,
/// a blank, all-NaN or constant volume, a threshold above every voxel, and a threshold whose print would be the
/// whole volume, a crop box or scissors cut that validateCropBox() or validateScissorsCut() refuses, and a crop and
/// cuts that leave nothing at or above the threshold; CancelledError if cancelled.
SegmentationResult segmentPrintMask(const Volume& volume, const PipelineOptions& options, const Progress& progress = {});

/// Runs every stage up to the checked mesh. extractor empty = the CPU reference; extractor_name is reported.
/// Throws Error as segmentPrintMask() does, and for geometry a float32 STL cannot hold (a spacing that is not
/// positive, coordinates beyond 1e6 mm, voxels too fine to keep apart where they lie); CancelledError if cancelled.
PrintMesh buildPrintMesh(const Volume& volume, const PipelineOptions& options, const Progress& progress = {},
                         const SurfaceExtractor& extractor = {}, const std::string& extractor_name = "cpu");

/// Writes the STL atomically, then reads the temporary file back, welds it by exact float32 position as a
/// slicer does, and checks it; only a printable file is renamed into place. Returns the check of the file.
/// Throws MeshCheckError (nothing written, existing file untouched), OutputError, CancelledError.
MeshCheck exportPrintableStl(const std::filesystem::path& path, const TriangleMesh& mesh,
                             const std::string& description, const Progress& progress = {});

}  // namespace fp
