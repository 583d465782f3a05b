#pragma once
// Marching tetrahedra as GLSL compute shaders, producing exactly the mesh of the CPU reference
// (core/mesh/marching_tetrahedra.h): the same vertex floats in the same order, the same triangles in the same order.
//
// Work goes by rows of cells along x, one invocation per row (as VTK's flying edges does): a row walks its cells
// with the mask points around the current cell in registers, so each mask byte is read a few times, not 8 + 27.
// The volume is cut into z-slabs of whole cell layers that fit the driver's dispatch and storage-buffer limits.
// Each slab runs these passes, one dispatch each (the scan one per level), each followed by its memory barrier:
//  1. classify   (classify_rows.comp)       per row: the crossed edges its cells own (its vertices) and its
//                                           triangles. The slab's layers plus one more: the next layer's
//                                           vertices are what the slab's top triangles refer to, and their
//                                           numbers follow the slab's own, so that layer is counted twice
//                                           (here and as the next slab's first) and numbered consistently.
//  2. scan       (scan_blocks.comp,         exclusive prefix sums of the (vertex, triangle) counts: a
//     scan-add    scan_add_block_sums.comp) work-efficient multi-level scan, 1024 values per block.
//     read-back of the slab's totals (the scan value just past its own rows) to size the outputs; a slab whose
//     outputs would not fit one storage buffer is halved and counted again.
//  3. emit       (emit_rows.comp)           each row writes its cells' vertices and indexed triangles from its
//                                           scanned offsets; a triangle's vertex index is the owner row's offset
//                                           plus the vertices of that row's cells before the owner (counted
//                                           during the walk for the four rows a cell touches) plus the owner's
//                                           crossed edges of lower type, plus the vertices of earlier slabs.
//  4. read-back  of the slab's vertices and triangles, appended to the mesh.
// Vertices are welded by edge ownership (each cell owns the seven edges leaving its corner 0), so no hashing or
// sorting is needed and the numbering is the CPU reference's by construction.
#include <cstdint>
#include <string>
#include <vector>

#include "core/binary_mask.h"
#include "core/progress.h"
#include "core/mesh/triangle_mesh.h"
#include "gl/gl_buffer.h"
#include "gl/gl_functions.h"
#include "gl/shader_program.h"

namespace fp {

struct GpuExtractionOptions {
    /// Most cells one slab may hold, its overlap layer included, plus one; 0 = as the driver allows.
    /// Tests lower it to force several slabs: (L + 1) * (dims.x + 1) * (dims.y + 1) + 1 gives L layers a slab.
    int64_t max_slab_cells = 0;
    /// Largest storage buffer to use, in bytes; 0 = GL_MAX_SHADER_STORAGE_BLOCK_SIZE. A slab whose output would
    /// not fit is split in half (down to one layer).
    int64_t max_buffer_bytes = 0;
};

/// The driver limits the slab plan obeys, queried once.
struct GpuLimits {
    int64_t max_work_group_count_x = 0;    ///< GL_MAX_COMPUTE_WORK_GROUP_COUNT[0]
    int64_t max_storage_block_bytes = 0;   ///< GL_MAX_SHADER_STORAGE_BLOCK_SIZE
};

class GpuMarchingTetrahedra {
public:
    /// Compiles the passes' programs and queries the limits.
    /// Precondition: a GL 4.3+ context is current on this thread, the one gl was loaded from, and stays current
    /// for every call and for the destructor. Throws GlError if a shader fails to compile or link.
    explicit GpuMarchingTetrahedra(const GlFunctions& gl, GpuExtractionOptions options = {});
    ~GpuMarchingTetrahedra();
    GpuMarchingTetrahedra(const GpuMarchingTetrahedra&) = delete;
    GpuMarchingTetrahedra& operator=(const GpuMarchingTetrahedra&) = delete;

    /// The surface of the mask in voxel-index coordinates, identical to extractMarchingTetrahedra(mask).
    /// Precondition: mask values are 0 or 1. Reports stage "surface" once per slab.
    /// Throws GlError (out of GPU memory, a lost context, an x-y slice too large for one slab, more than 2^32
    /// vertices) or CancelledError; never returns a partial mesh.
    TriangleMesh extract(const BinaryMask& mask, const Progress& progress = {});

    /// Slabs the last extract() used (a halved slab counts once per half).
    int lastSlabCount() const { return m_last_slab_count; }
    const GpuLimits& limits() const { return m_limits; }
    /// GL_RENDERER of the context.
    std::string renderer() const { return m_gl.renderer(); }

private:
    struct Slab;
    struct SlabTotals {
        uint64_t vertices = 0;
        uint64_t triangles = 0;
    };

    uint64_t maxBufferBytes() const;
    int64_t slabLayers(const BinaryMask& mask) const;
    SlabTotals classifyAndScan(const BinaryMask& mask, const Slab& slab);
    void uploadMask(const BinaryMask& mask, const Slab& slab);
    void scan(GlBuffer& values, uint64_t count);
    void emitAndReadBack(const BinaryMask& mask, const Slab& slab, const SlabTotals& totals, uint32_t vertex_base,
                         TriangleMesh& mesh);
    void setGridUniforms(ShaderProgram& program, const BinaryMask& mask, const Slab& slab, uint64_t cell_count);
    void dispatch(const char* pass, uint64_t groups, unsigned int barrier_bits);

    GlFunctions m_gl;
    GpuExtractionOptions m_options;
    GpuLimits m_limits;
    ShaderProgram m_classify;
    ShaderProgram m_scan_blocks;
    ShaderProgram m_scan_add;
    ShaderProgram m_emit;
    GlBuffer m_mask;
    GlBuffer m_counts;
    std::vector<GlBuffer> m_scan_levels;  ///< block sums of scan level 1, 2, ...; the last holds the total
    GlBuffer m_vertices;
    GlBuffer m_triangles;
    int m_last_slab_count = 0;
    uint32_t m_mask_first_layer = 0;
    uint32_t m_mask_byte_shift = 0;
};

}  // namespace fp
