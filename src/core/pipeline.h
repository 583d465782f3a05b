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
#include "core/mesh/decimation.h"
#include "core/segmentation/crop_mask.h"
#include "core/mesh/mesh_check.h"
#include "core/mesh/print_preparation.h"
#include "core/progress.h"
#include "core/segmentation/threshold.h"
#include "core/stage.h"
#include "core/mesh/smoothing.h"
#include "core/mesh/triangle_mesh.h"
#include "core/volume.h"

namespace fp {

struct PipelineOptions {
    std::optional<int> threshold;  ///< 0..255; empty = suggest from the histogram (Otsu)
    Connectivity connectivity = Connectivity::Six;
    bool fill_cavities = true;
    SmoothingOptions smoothing = defaultSmoothing(SmoothingMethod::Laplacian);
    /// Decimation target: -1 = fit an STL of kDefaultMaxStlBytes (50 MB), 0 = never decimate, N = at most N.
    int64_t max_triangles = -1;
    /// Decimation error bound in the mesh's units (mm at print scale).
    double max_decimation_error = kDefaultDecimationErrorMm;
    std::optional<CutPlane> cut_plane;    ///< flat base (scan mm frame; the normal's side is kept); empty = no cut
    std::optional<double> print_size_mm;  ///< longest side at print size; with it or a cut: the printer's frame
    std::optional<CropBox> crop;        ///< voxels outside it never print; empty = the whole volume
    std::vector<ScissorsCut> scissors;  ///< applied with the crop, before the connected components
};

/// True when a and b give the same print mask (threshold, connectivity, cavity fill, and every other option that
/// changes the mask), so a mask segmented for a can be meshed for b. Add each new mask-changing option here.
bool sameSegmentationInputs(const PipelineOptions& a, const PipelineOptions& b);

/// The triangle target PipelineOptions::max_triangles asks for: 0 when no decimation is wanted.
int64_t decimationTarget(int64_t max_triangles);

/// What the surface stage actually ran, filled in by the extractor (the GPU policy in src/gl says why not).
struct SurfaceReport {
    std::string extractor = "cpu";  ///< "gpu" or "cpu": what produced the mesh
    std::string renderer;           ///< GL_RENDERER (and context) when the GPU was used or tried
    std::string fallback_reason;    ///< why the GPU failed and the CPU reference ran instead
    std::string skip_reason;        ///< why the GPU was passed over (e.g. a software renderer is slower)
};

/// Extracts a surface from a mask in voxel-index coordinates with the contract of extractMarchingTetrahedra(),
/// saying in report what ran. The GPU policy (gl/extractor_policy.h) plugs in here; empty = the CPU reference.
using SurfaceExtractor = std::function<TriangleMesh(const BinaryMask&, const Progress&, SurfaceReport& report)>;

struct SegmentationResult {
    BinaryMask mask;  ///< what will print: one component, cavities filled
    uint8_t threshold = 0;
    bool threshold_was_suggested = false;
    ComponentReport components;
    int64_t surface_split_voxels = 0;  ///< voxels dropped because 18/26-connected pieces touch only diagonally
    int64_t cavity_voxels_filled = 0;
    int64_t region_removed_voxels = 0;  ///< voxels at or above the threshold removed by the crop box and scissors
    StageTimings timings;              ///< threshold, components, cavities
};

struct PrintMesh {
    SegmentationResult segmentation;  ///< the reports and timings; the mask is released once the surface exists
    TriangleMesh mesh;  ///< millimetres, outward normals
    SmoothingReport smoothing;
    DecimationReport decimation;  ///< input_triangles 0 when decimation did not run (under the target)
    MeshCheck check;    ///< of the in-memory indexed mesh
    PrintReport print;  ///< base, frame, overhang, thin parts, summary (frame identity without cut or size)
    SurfaceReport surface;
    StageTimings timings;  ///< every stage this run went through, segmentation included when it ran
};

/// Threshold, clear what the crop box and scissors cuts remove, keep the largest component, fill cavities
/// (stages threshold, components, cavities). For 18/26
/// connectivity the kept component is further reduced to its largest piece under the surface's own
/// connectivity, so the surface is exactly one shell. histogram: the volume's, when the caller has it already.
/// Throws Error (one line naming the field; see docs/bad_inputs.md) for a volume under 2 voxels along an axis,
/// a blank, all-NaN or constant volume, a threshold above every voxel, and a threshold whose print would be the
/// whole volume, a crop box or scissors cut that validateCropBox() or validateScissorsCut() refuses, and a crop
/// and cuts that leave nothing at or above the threshold; CancelledError if cancelled.
SegmentationResult segmentPrintMask(const Volume& volume, const PipelineOptions& options, const Progress& progress = {},
                                    const Histogram* histogram = nullptr);

/// The mesh stages (surface, smoothing, …, check) on a mask segmented earlier for volume with options that
/// sameSegmentationInputs() accepts; segmentation is not run again and its mask is not copied. The result's
/// segmentation holds segmentation's reports without the mask; its timings hold only the stages run here.
/// Throws Error for geometry a float32 STL cannot hold (see buildPrintMesh()), CancelledError if cancelled.
PrintMesh meshPrintMask(const Volume& volume, const SegmentationResult& segmentation, const PipelineOptions& options,
                        const Progress& progress = {}, const SurfaceExtractor& extractor = {});

/// Runs every stage from the volume to the checked mesh: segmentPrintMask(), then the mesh stages. With a cut
/// plane or a print size, the mesh is cut, capped and moved into the printer's frame after smoothing, and
/// decimated (at print scale) after that; a cut plane that misses the model or a print size that is not
/// positive throws Error.
/// Throws Error as segmentPrintMask() does, and for geometry a float32 STL cannot hold (a spacing that is not
/// positive, coordinates beyond 1e6 mm, voxels too fine to keep apart where they lie); CancelledError if cancelled.
PrintMesh buildPrintMesh(const Volume& volume, const PipelineOptions& options, const Progress& progress = {},
                         const SurfaceExtractor& extractor = {});

/// buildPrintMesh() for a caller that needs the voxels no more: they are freed once segmentation has read them
/// (the mask takes their memory), so the volume, the mask and the mesh are never all held at once. Afterwards (returned or thrown) volume keeps
/// its geometry, mapping and notes; its voxels are empty once segmentation has finished.
PrintMesh buildPrintMeshFreeingVoxels(Volume& volume, const PipelineOptions& options, const Progress& progress = {},
                                      const SurfaceExtractor& extractor = {});

/// What an export wrote: the check of the file as a slicer reads it, and the write and verify timings.
struct ExportReport {
    MeshCheck check;
    StageTimings timings;
};

/// Writes the STL atomically, then reads the temporary file back, welds it by exact float32 position as a
/// slicer does, and checks it; only a printable file is renamed into place (stages write, verify).
/// mesh_check, when given, is checkMesh(mesh) from an earlier stage: where the file proves to hold exactly the
/// mesh (facets equal bit for bit, no two vertices at one position) and the check's fingerprint is still the
/// mesh's, it is the file's check and is not computed again.
/// Throws MeshCheckError (nothing written, existing file untouched), OutputError, CancelledError.
ExportReport exportPrintableStl(const std::filesystem::path& path, const TriangleMesh& mesh,
                                const std::string& description, const Progress& progress = {},
                                const MeshCheck* mesh_check = nullptr);

/// Writes a 3MF (one object called name, millimetres) atomically, then reads the temporary file back and
/// checks the mesh it holds; only a printable file with the right unit is renamed into place. Returns the check
/// of the file and the write and verify timings. Throws MeshCheckError (nothing written, existing file untouched),
/// OutputError, CancelledError.
ExportReport exportPrintable3mf(const std::filesystem::path& path, const TriangleMesh& mesh, const std::string& name,
                             const Progress& progress = {});

}  // namespace fp
