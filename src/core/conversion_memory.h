#pragma once
// How much memory a conversion (read → segmentation → surface → mesh stages → STL) needs, from the volume's
// size alone, so front ends can say so before they start (`fetalprint-cli info`).
#include <array>
#include <cstdint>

namespace fp {

/// The peak memory of one conversion as `fetalprint-cli convert` runs it, by what holds it. Bytes; estimates, not
/// bounds. The stages hold different things: reading the samples; segmentation the volume, the mask and its runs;
/// the surface the mask and the mesh (the volume is freed once the mask is made); the mesh stages the mesh and
/// their working memory (smoothing's, or decimation's when the mesh is over the target).
struct ConversionMemory {
    int64_t expected_triangles = 0;  ///< the mesh size the estimate assumes
    int64_t decimated_to = 0;        ///< the triangles decimation leaves; 0 when the mesh is within the target
    int64_t process_bytes = 0;       ///< the program, its libraries and small allocations
    int64_t read_bytes = 0;          ///< reading: the file's samples and, for other than uint8, the converted volume
    int64_t volume_bytes = 0;        ///< the uint8 volume, held until the mask is made
    int64_t mask_bytes = 0;          ///< the print mask, held until the surface is made
    int64_t segmentation_bytes = 0;  ///< segmentation working memory: x-runs and their labels
    int64_t surface_bytes = 0;       ///< surface extraction's working memory beside the mask and the mesh
    int64_t mesh_bytes = 0;          ///< the indexed mesh (float32 vertices, uint32 triangles)
    int64_t mesh_stage_bytes = 0;    ///< the mesh stages' working memory at their peak (smoothing or decimation)

    /// The largest of the stages' footprints: what the process needs at its peak.
    int64_t peakBytes() const;
    /// The stage that needs peakBytes(): "reading", "segmentation", "surface", "smoothing" or "decimation".
    const char* peakStage() const;
};

/// Estimates the memory converting a volume of `dims` voxels of `sample_bytes` bytes each will need.
/// expected_triangles < 0: assume a fetus-sized object (14 triangles per voxel of the volume's mean cross-section,
/// 1.26 M for 300³, where the phantom gives 1.23 M); the mesh terms scale linearly with the triangle count.
/// decimation_target: the most triangles the conversion keeps (the default, 999 998: a 50 MB STL); 0 = no
/// decimation. Precondition: dims[a] >= 1, sample_bytes in {1, 2, 4, 8}, decimation_target >= 0.
ConversionMemory estimateConversionMemory(std::array<int64_t, 3> dims, int64_t sample_bytes = 1,
                                          int64_t expected_triangles = -1, int64_t decimation_target = -1);

}  // namespace fp
