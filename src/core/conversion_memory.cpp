#include "core/conversion_memory.h"

#include <algorithm>
#include <array>
#include <cassert>

#include "core/mesh/decimation.h"

namespace fp {
namespace {

// Calibration, on the 300³ phantom (threshold 91: 56 k x-runs; threshold 32, in the speckle: 805 k; 90 k rows).
constexpr int64_t kRunsPerRow = 9;       // a speckled scan's worst realistic case (at most one per two voxels)
constexpr int64_t kBytesPerRun = 24;     // Run (8) + label (4), twice while the slabs are joined
constexpr int64_t kBytesPerRow = 8;      // run offsets per row
constexpr int64_t kTrianglesPerCrossSectionVoxel = 14;
// A welded marching-tetrahedra mesh has about half as many vertices as triangles: 12 + 6 bytes per triangle.
constexpr int64_t kMeshBytesPerTriangle = 18;
// The rest is measured: peak RSS of `fetalprint-cli convert` (ru_maxrss), threshold 60, on the 300³ phantom
// (1.26 M triangles, decimated to 1 M: peak 96.6 MB; with --no-decimate: 78.4 MB), the 400³ one (2.24 M, decimated
// to 1 M: 208.1 MB; with --no-decimate: 132.9 MB) and the 160³ one (0.36 M, not decimated: 29.6 MB), 2026-12-25.
// Update these with the stages.
constexpr int64_t kProcessBytes = 5'000'000;        // the program before it reads: 4.8 MiB
constexpr int64_t kSurfaceBytesPerRow = 64;         // marching tetrahedra's row extents and layer codes: 6.2 MiB
constexpr int64_t kSmoothingBytesPerTriangle = 42;  // rings, sweep buffers, safety pass: 87.6 MB for 2.24 M
// Decimation: the collapser's arrays per input triangle (quadrics, normals, fans, edges by cost) and, per triangle
// it removes, the log, the merged fans and the re-costed edges waiting; fitted to both phantoms (68.9 MB for
// 1.26 M → 1 M, 162.8 MB for 2.24 M → 1 M).
constexpr int64_t kDecimationBytesPerTriangle = 44;
constexpr int64_t kDecimationBytesPerRemovedTriangle = 52;

struct Footprint {
    const char* stage;
    int64_t bytes;
};

// Each stage's footprint beside the process, in pipeline order.
std::array<Footprint, 4> footprints(const ConversionMemory& m)
{
    return {{{"reading", m.read_bytes},
             {"segmentation", m.volume_bytes + m.mask_bytes + m.segmentation_bytes},
             {"surface", m.mask_bytes + m.mesh_bytes + m.surface_bytes},
             {m.decimated_to > 0 ? "decimation" : "smoothing", m.mesh_bytes + m.mesh_stage_bytes}}};
}

Footprint largest(const ConversionMemory& m)
{
    Footprint best{"", -1};
    for (const Footprint& f : footprints(m))
        if (f.bytes > best.bytes) best = f;  // the first of equals
    return best;
}

}  // namespace

int64_t ConversionMemory::peakBytes() const { return process_bytes + largest(*this).bytes; }

const char* ConversionMemory::peakStage() const { return largest(*this).stage; }

ConversionMemory estimateConversionMemory(std::array<int64_t, 3> dims, int64_t sample_bytes, int64_t expected_triangles,
                                          int64_t decimation_target)
{
    assert(dims[0] >= 1 && dims[1] >= 1 && dims[2] >= 1);
    assert(sample_bytes == 1 || sample_bytes == 2 || sample_bytes == 4 || sample_bytes == 8);
    ConversionMemory memory;
    const int64_t voxels = dims[0] * dims[1] * dims[2];
    const int64_t rows = dims[1] * dims[2];
    const int64_t triangles =
        expected_triangles >= 0
            ? expected_triangles
            : kTrianglesPerCrossSectionVoxel * (dims[0] * dims[1] + dims[1] * dims[2] + dims[0] * dims[2]) / 3;
    const int64_t target = decimation_target < 0 ? stlTrianglesForBytes(kDefaultMaxStlBytes) : decimation_target;
    memory.expected_triangles = triangles;
    memory.decimated_to = target > 0 && triangles > target ? target : 0;
    memory.process_bytes = kProcessBytes;
    memory.volume_bytes = voxels;
    memory.read_bytes = voxels * sample_bytes + (sample_bytes > 1 ? voxels : 0);
    memory.mask_bytes = voxels;
    memory.segmentation_bytes = rows * (std::min(kRunsPerRow, (dims[0] + 1) / 2) * kBytesPerRun + kBytesPerRow);
    memory.surface_bytes = rows * kSurfaceBytesPerRow;
    memory.mesh_bytes = triangles * kMeshBytesPerTriangle;
    memory.mesh_stage_bytes = triangles * kSmoothingBytesPerTriangle;
    if (memory.decimated_to > 0)
        memory.mesh_stage_bytes = std::max(memory.mesh_stage_bytes,
                                           triangles * kDecimationBytesPerTriangle +
                                               (triangles - memory.decimated_to) * kDecimationBytesPerRemovedTriangle);
    return memory;
}

}  // namespace fp
