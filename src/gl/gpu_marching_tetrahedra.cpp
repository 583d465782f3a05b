#include "gl/gpu_marching_tetrahedra.h"

#include <algorithm>
#include <cassert>
#include <limits>

#include "gl/gl_error.h"
#include "gl/shader_sources.h"

namespace fp {
namespace {

constexpr uint64_t kRowGroupSize = 64;  // local_size_x of classify_rows.comp and emit_rows.comp
constexpr uint64_t kScanBlock = 1024;   // values per scan_blocks.comp work group
constexpr uint64_t kCountBytes = 8;     // one uvec2 (vertices, triangles) per row
constexpr uint64_t kVertexBytes = 12;   // three floats
constexpr uint64_t kTriangleBytes = 12; // three uint32 indices
constexpr uint64_t kMinBufferBytes = 16;

static_assert(sizeof(std::array<float, 3>) == kVertexBytes && sizeof(std::array<uint32_t, 3>) == kTriangleBytes,
              "read-back copies GPU arrays straight into TriangleMesh");

uint64_t ceilDiv(uint64_t a, uint64_t b) { return (a + b - 1) / b; }

GpuLimits queryLimits(const GlFunctions& gl)
{
    GLint groups = 0;
    gl.GetIntegeri_v(GL_MAX_COMPUTE_WORK_GROUP_COUNT, 0, &groups);
    GLint64 block = 0;
    gl.GetInteger64v(GL_MAX_SHADER_STORAGE_BLOCK_SIZE, &block);
    throwOnGlError(gl, "querying compute limits");
    return {groups, block};
}

}  // namespace

// Cell layers [z0, z0 + layers) are the slab's own; [z0, z0 + counted_layers) are classified and scanned.
struct GpuMarchingTetrahedra::Slab {
    int64_t z0 = 0;
    int64_t layers = 0;
    int64_t counted_layers = 0;
    uint64_t layer_rows = 0;  ///< rows of cells along x per layer

    uint64_t ownRows() const { return static_cast<uint64_t>(layers) * layer_rows; }
    uint64_t countedRows() const { return static_cast<uint64_t>(counted_layers) * layer_rows; }
};

GpuMarchingTetrahedra::GpuMarchingTetrahedra(const GlFunctions& gl, GpuExtractionOptions options)
    : m_gl(gl),
      m_options(options),
      m_limits(queryLimits(m_gl)),
      m_classify(m_gl, "classify_rows.comp", embeddedShader("classify_rows.comp")),
      m_scan_blocks(m_gl, "scan_blocks.comp", embeddedShader("scan_blocks.comp")),
      m_scan_add(m_gl, "scan_add_block_sums.comp", embeddedShader("scan_add_block_sums.comp")),
      m_emit(m_gl, "emit_rows.comp", embeddedShader("emit_rows.comp")),
      m_mask(m_gl, "the mask"),
      m_counts(m_gl, "the row counts"),
      m_vertices(m_gl, "the vertices"),
      m_triangles(m_gl, "the triangles")
{
}

GpuMarchingTetrahedra::~GpuMarchingTetrahedra() = default;

uint64_t GpuMarchingTetrahedra::maxBufferBytes() const
{
    // Shaders index buffers with 32-bit uints: stay below 2 GiB whatever the driver allows.
    const uint64_t driver = std::min<uint64_t>(static_cast<uint64_t>(m_limits.max_storage_block_bytes), uint64_t{1} << 31);
    return m_options.max_buffer_bytes > 0 ? std::min(driver, static_cast<uint64_t>(m_options.max_buffer_bytes)) : driver;
}

int64_t GpuMarchingTetrahedra::slabLayers(const BinaryMask& mask) const
{
    // A slab's own layers L use L + 1 layers of row counts (plus the scan's trailing zero), L + 2 voxel layers
    // of mask (plus 3 alignment bytes), and one invocation per row and a level-0 scan block per 1024 rows
    // within one dispatch. Outputs are checked once counted.
    const auto& d = mask.dims;
    const uint64_t max_buffer = maxBufferBytes();
    const uint64_t max_groups = static_cast<uint64_t>(m_limits.max_work_group_count_x);
    const uint64_t layer_rows = static_cast<uint64_t>(d[1] + 1);
    const uint64_t layer_voxels = static_cast<uint64_t>(d[0]) * static_cast<uint64_t>(d[1]);
    const uint64_t row_limit = std::min({max_buffer / kCountBytes, kScanBlock * max_groups, kRowGroupSize * max_groups});
    const uint64_t max_rows = row_limit > 0 ? row_limit - 1 : 0;
    int64_t layers = static_cast<int64_t>(max_rows / layer_rows) - 1;
    layers = std::min(layers, static_cast<int64_t>(max_buffer > 3 ? (max_buffer - 3) / layer_voxels : 0) - 2);
    if (m_options.max_slab_cells > 0) {
        const uint64_t layer_cells = static_cast<uint64_t>(d[0] + 1) * layer_rows;
        const uint64_t cells = static_cast<uint64_t>(m_options.max_slab_cells);
        layers = std::min(layers, static_cast<int64_t>(cells > 0 ? (cells - 1) / layer_cells : 0) - 1);
    }
    if (layers < 1)
        throw GlError("gpu surface", "an x-y slice of " + std::to_string(d[0]) + " x " + std::to_string(d[1]) +
                                         " voxels does not fit one slab (storage buffers of " +
                                         std::to_string(max_buffer) + " bytes" +
                                         (m_options.max_slab_cells > 0
                                              ? ", at most " + std::to_string(m_options.max_slab_cells) + " cells"
                                              : std::string()) +
                                         ")");
    return layers;
}

TriangleMesh GpuMarchingTetrahedra::extract(const BinaryMask& mask, const Progress& progress)
{
    assert(mask.data.size() == static_cast<size_t>(mask.voxelCount()));
    m_last_slab_count = 0;
    TriangleMesh mesh;
    const auto& d = mask.dims;
    if (d[0] <= 0 || d[1] <= 0 || d[2] <= 0) return mesh;

    const int64_t cell_layers = d[2] + 1;
    int64_t layers_per_slab = std::min(slabLayers(mask), cell_layers);
    const uint64_t max_buffer = maxBufferBytes();

    uint64_t vertex_base = 0;
    for (int64_t z0 = 0; z0 < cell_layers;) {
        progress.report("surface", static_cast<double>(z0) / static_cast<double>(cell_layers));
        Slab slab;
        slab.z0 = z0;
        slab.layer_rows = static_cast<uint64_t>(d[1] + 1);
        SlabTotals totals;
        for (;;) {
            slab.layers = std::min(layers_per_slab, cell_layers - z0);
            slab.counted_layers = std::min(slab.layers + 1, cell_layers - z0);
            totals = classifyAndScan(mask, slab);
            if (totals.vertices * kVertexBytes <= max_buffer && totals.triangles * kTriangleBytes <= max_buffer) break;
            if (slab.layers == 1)
                throw GlError("gpu surface", "the surface in one x-y slice needs more than the GPU's " +
                                                 std::to_string(max_buffer) + "-byte storage buffers");
            layers_per_slab = slab.layers / 2;
        }
        if (vertex_base + totals.vertices > std::numeric_limits<uint32_t>::max())
            throw GlError("gpu surface", "the surface has more than 2^32 vertices");
        if (totals.vertices > 0) emitAndReadBack(mask, slab, totals, static_cast<uint32_t>(vertex_base), mesh);
        throwOnGlError(m_gl, "gpu surface");
        vertex_base += totals.vertices;
        ++m_last_slab_count;
        z0 += slab.layers;
    }
    progress.report("surface", 1.0);
    return mesh;
}

void GpuMarchingTetrahedra::uploadMask(const BinaryMask& mask, const Slab& slab)
{
    // Cell layer z reads voxel layers z - 1 and z; emit also reads z + 1, which is counted when it exists.
    const int64_t first = std::max<int64_t>(0, slab.z0 - 1);
    const int64_t end = std::min<int64_t>(mask.dims[2], slab.z0 + slab.counted_layers);
    const size_t layer_voxels = static_cast<size_t>(mask.dims[0] * mask.dims[1]);
    const size_t start = static_cast<size_t>(first) * layer_voxels;
    const size_t aligned = start & ~size_t{3};
    const size_t bytes = static_cast<size_t>(end) * layer_voxels - aligned;
    m_mask.reserve(std::max<size_t>(kMinBufferBytes, (bytes + 3) & ~size_t{3}));
    m_mask.upload(0, bytes, mask.data.data() + aligned);
    m_mask_first_layer = static_cast<uint32_t>(first);
    m_mask_byte_shift = static_cast<uint32_t>(start - aligned);
}

void GpuMarchingTetrahedra::setGridUniforms(ShaderProgram& program, const BinaryMask& mask, const Slab& slab,
                                            uint64_t row_count)
{
    program.use();
    program.setUint3("u_mask_dims", static_cast<unsigned>(mask.dims[0]), static_cast<unsigned>(mask.dims[1]),
                     static_cast<unsigned>(mask.dims[2]));
    program.setUint("u_cell_z0", static_cast<unsigned>(slab.z0));
    program.setUint("u_row_count", static_cast<unsigned>(row_count));
    program.setUint("u_mask_z0", m_mask_first_layer);
    program.setUint("u_mask_byte_shift", m_mask_byte_shift);
}

void GpuMarchingTetrahedra::dispatch(const char* pass, uint64_t groups, unsigned int barrier_bits)
{
    assert(groups >= 1 && groups <= static_cast<uint64_t>(m_limits.max_work_group_count_x));
    // The debug group names the pass in GPU debuggers and profilers (RenderDoc, Nsight).
    m_gl.PushDebugGroup(GL_DEBUG_SOURCE_APPLICATION, 0, -1, pass);
    m_gl.DispatchCompute(static_cast<GLuint>(groups), 1, 1);
    m_gl.MemoryBarrier(barrier_bits);
    m_gl.PopDebugGroup();
}

GpuMarchingTetrahedra::SlabTotals GpuMarchingTetrahedra::classifyAndScan(const BinaryMask& mask, const Slab& slab)
{
    const uint64_t values = slab.countedRows() + 1;
    uploadMask(mask, slab);
    m_counts.reserve(std::max(kMinBufferBytes, values * kCountBytes));

    setGridUniforms(m_classify, mask, slab, slab.countedRows());
    m_mask.bindStorage(0);
    m_counts.bindStorage(1);
    dispatch("classify", ceilDiv(values, kRowGroupSize), GL_SHADER_STORAGE_BARRIER_BIT);

    scan(m_counts, values);

    uint32_t totals[2] = {0, 0};
    m_gl.MemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
    m_counts.download(slab.ownRows() * kCountBytes, sizeof totals, totals);
    throwOnGlError(m_gl, "gpu surface: classify and scan");
    return {totals[0], totals[1]};
}

void GpuMarchingTetrahedra::scan(GlBuffer& values, uint64_t count)
{
    // Level k + 1 holds the block sums of level k; the last level is one block, whose sum is the total.
    std::vector<uint64_t> sizes{count};
    while (sizes.back() > kScanBlock) sizes.push_back(ceilDiv(sizes.back(), kScanBlock));
    sizes.push_back(1);
    while (m_scan_levels.size() < sizes.size() - 1)
        m_scan_levels.emplace_back(m_gl, "scan level " + std::to_string(m_scan_levels.size() + 1));
    auto level = [&](size_t k) -> GlBuffer& { return k == 0 ? values : m_scan_levels[k - 1]; };
    for (size_t k = 1; k < sizes.size(); ++k) level(k).reserve(std::max(kMinBufferBytes, sizes[k] * kCountBytes));

    m_scan_blocks.use();
    for (size_t k = 0; k + 1 < sizes.size(); ++k) {
        m_scan_blocks.setUint("u_count", static_cast<unsigned>(sizes[k]));
        level(k).bindStorage(0);
        level(k + 1).bindStorage(1);
        dispatch("scan", ceilDiv(sizes[k], kScanBlock), GL_SHADER_STORAGE_BARRIER_BIT);
    }
    m_scan_add.use();
    for (size_t k = sizes.size() - 2; k-- > 0;) {
        m_scan_add.setUint("u_count", static_cast<unsigned>(sizes[k]));
        level(k).bindStorage(0);
        level(k + 1).bindStorage(1);
        dispatch("scan-add", ceilDiv(sizes[k], kScanBlock), GL_SHADER_STORAGE_BARRIER_BIT);
    }
}

void GpuMarchingTetrahedra::emitAndReadBack(const BinaryMask& mask, const Slab& slab, const SlabTotals& totals,
                                            uint32_t vertex_base, TriangleMesh& mesh)
{
    m_vertices.reserve(std::max(kMinBufferBytes, totals.vertices * kVertexBytes));
    m_triangles.reserve(std::max(kMinBufferBytes, totals.triangles * kTriangleBytes));
    setGridUniforms(m_emit, mask, slab, slab.ownRows());
    m_emit.setUint("u_counted_rows", static_cast<unsigned>(slab.countedRows()));
    m_emit.setUint("u_vertex_base", vertex_base);
    m_mask.bindStorage(0);
    m_counts.bindStorage(1);
    m_vertices.bindStorage(2);
    m_triangles.bindStorage(3);
    dispatch("emit", ceilDiv(slab.ownRows(), kRowGroupSize), GL_BUFFER_UPDATE_BARRIER_BIT);

    const size_t first_vertex = mesh.vertices.size();
    const size_t first_triangle = mesh.triangles.size();
    mesh.vertices.resize(first_vertex + totals.vertices);
    mesh.triangles.resize(first_triangle + totals.triangles);
    m_vertices.download(0, totals.vertices * kVertexBytes, mesh.vertices.data() + first_vertex);
    m_triangles.download(0, totals.triangles * kTriangleBytes, mesh.triangles.data() + first_triangle);
}

}  // namespace fp
