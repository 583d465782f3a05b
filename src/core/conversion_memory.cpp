#include "core/conversion_memory.h"

#include <algorithm>
#include <cassert>

namespace fp {
namespace {

// Calibration, on the 300³ phantom (threshold 91: 56 k x-runs; threshold 32, in the speckle: 805 k; 90 k rows).
constexpr int64_t kRunsPerRow = 9;       // a speckled scan's worst realistic case (at most one per two voxels)
constexpr int64_t kBytesPerRun = 24;     // Run (8) + label (4), twice while the slabs are joined
constexpr int64_t kBytesPerRow = 8;      // run offsets per row; the surface's row extents
constexpr int64_t kTrianglesPerCrossSectionVoxel = 14;
// A welded marching-tetrahedra mesh has about half as many vertices as triangles: 12 + 6 bytes per triangle.
constexpr int64_t kMeshBytesPerTriangle = 18;
// The mesh stages' working memory per triangle, as measured: peak RSS of `fetalprint-cli convert` on the 300³
// phantom (1.23 M triangles) minus the volume, mask and mesh. Update it with the mesh stages.
constexpr int64_t kMeshStageBytesPerTriangle = 185;

}  // namespace

int64_t ConversionMemory::peakBytes() const
{
    const int64_t reading = read_bytes;
    const int64_t segmenting = volume_bytes + mask_bytes + segmentation_bytes;
    const int64_t meshing = volume_bytes + mask_bytes + mesh_bytes + mesh_stage_bytes;
    return std::max({reading, segmenting, meshing});
}

ConversionMemory estimateConversionMemory(std::array<int64_t, 3> dims, int64_t sample_bytes, int64_t expected_triangles)
{
    assert(dims[0] >= 1 && dims[1] >= 1 && dims[2] >= 1);
    assert(sample_bytes == 1 || sample_bytes == 2 || sample_bytes == 4 || sample_bytes == 8);
    ConversionMemory memory;
    const int64_t voxels = dims[0] * dims[1] * dims[2];
    const int64_t rows = dims[1] * dims[2];
    memory.expected_triangles =
        expected_triangles >= 0
            ? expected_triangles
            : kTrianglesPerCrossSectionVoxel * (dims[0] * dims[1] + dims[1] * dims[2] + dims[0] * dims[2]) / 3;
    memory.volume_bytes = voxels;
    memory.read_bytes = voxels * sample_bytes + (sample_bytes > 1 ? voxels : 0);
    memory.mask_bytes = voxels;
    memory.segmentation_bytes = rows * (std::min(kRunsPerRow, (dims[0] + 1) / 2) * kBytesPerRun + kBytesPerRow);
    memory.mesh_bytes = memory.expected_triangles * kMeshBytesPerTriangle;
    memory.mesh_stage_bytes = memory.expected_triangles * kMeshStageBytesPerTriangle + rows * kBytesPerRow;
    return memory;
}

}  // namespace fp
