#include "core/mesh/marching_tetrahedra.h"

#include <algorithm>
#include <cstring>
#include <mutex>
#include <utility>

#include "core/mesh/tetrahedra_table.h"
#include "core/parallel_for.h"

namespace fp {
namespace {

// Per cube code (bit c = corner c inside), derived from tetrahedra_table.h: the owned edges the surface
// crosses (bit t = edge type t) and the triangles the six tetrahedra emit.
struct CodeTables {
    std::array<uint8_t, 256> crossed{};
    std::array<uint8_t, 256> triangles{};
    /// Set bits of a byte: std::popcount compiles to a libgcc call on the x86-64 baseline (no POPCNT), which
    /// was ~1 % of a whole 300³ conversion.
    std::array<uint8_t, 256> bits{};
};

constexpr CodeTables makeCodeTables()
{
    CodeTables tables;
    for (int code = 0; code < 256; ++code) {
        for (int b = 0; b < 8; ++b) tables.bits[code] += static_cast<uint8_t>((code >> b) & 1);
        for (int t = 1; t <= tet::kEdgeTypeCount; ++t)
            if (((code >> t) & 1) != (code & 1)) tables.crossed[code] |= static_cast<uint8_t>(1 << t);
        for (int t = 0; t < tet::kTetrahedronCount; ++t) {
            int m = 0;
            for (int i = 0; i < 4; ++i) m |= ((code >> tet::kTetCorners[t][i]) & 1) << i;
            tables.triangles[code] += tet::kCases[t][m].triangle_count;
        }
    }
    return tables;
}

constexpr CodeTables kCodeTables = makeCodeTables();

// The cells that can hold surface: cube corner 0 at mask point (lo + c) for c in [0, count) per axis, i.e.
// the set voxels' bounding box grown by one point below. Every other cell of the padded grid has code 0.
// Per mask row, the extent of its set voxels bounds the cells of a cell row that can be non-zero.
struct CellBox {
    std::array<int64_t, 3> lo{};
    std::array<int64_t, 3> count{};
    std::vector<std::array<int32_t, 2>> extents;  ///< per mask row: first and last set x; first > last if none
};

int64_t firstNonZero(const uint8_t* row, int64_t n)
{
    int64_t x = 0;
    for (uint64_t word = 0; x + 8 <= n; x += 8) {
        std::memcpy(&word, row + x, 8);
        if (word != 0) break;
    }
    while (x < n && row[x] == 0) ++x;
    return x;
}

int64_t lastNonZero(const uint8_t* row, int64_t n)
{
    int64_t x = n;
    for (uint64_t word = 0; x >= 8; x -= 8) {
        std::memcpy(&word, row + x - 8, 8);
        if (word != 0) break;
    }
    while (x > 0 && row[x - 1] == 0) --x;
    return x - 1;
}

// False when no voxel is set.
bool surfaceCells(const BinaryMask& mask, CellBox& cells)
{
    std::array<int64_t, 3> lo{mask.dims[0], mask.dims[1], mask.dims[2]};
    std::array<int64_t, 3> hi{-1, -1, -1};
    cells.extents.assign(static_cast<size_t>(mask.dims[1] * mask.dims[2]), {1, 0});
    std::mutex merge;
    parallelFor(
        mask.dims[2],
        [&](int64_t z_begin, int64_t z_end) {
            std::array<int64_t, 3> l{mask.dims[0], mask.dims[1], mask.dims[2]};
            std::array<int64_t, 3> h{-1, -1, -1};
            for (int64_t z = z_begin; z < z_end; ++z)
                for (int64_t y = 0; y < mask.dims[1]; ++y) {
                    const uint8_t* row = mask.data.data() + mask.index(0, y, z);
                    const int64_t first = firstNonZero(row, mask.dims[0]);
                    if (first == mask.dims[0]) continue;
                    const int64_t last = lastNonZero(row, mask.dims[0]);
                    cells.extents[static_cast<size_t>(z * mask.dims[1] + y)] = {static_cast<int32_t>(first),
                                                                               static_cast<int32_t>(last)};
                    l = {std::min(l[0], first), std::min(l[1], y), std::min(l[2], z)};
                    h = {std::max(h[0], last), std::max(h[1], y), std::max(h[2], z)};
                }
            const std::lock_guard lock(merge);
            for (int a = 0; a < 3; ++a) {
                lo[a] = std::min(lo[a], l[a]);
                hi[a] = std::max(hi[a], h[a]);
            }
        },
        8);
    if (hi[0] < 0) return false;
    for (int a = 0; a < 3; ++a) {
        cells.lo[a] = lo[a] - 1;
        cells.count[a] = hi[a] - lo[a] + 2;
    }
    return true;
}

// Cube codes of one row of cells (cell row y, layer z of the box), 0 outside the returned cell range
// [begin, end). The four mask rows the cubes touch are copied, zero-padded, into `lines` over their joint
// extent; moving one cell along x, the corners with x-bit 0 are the previous cube's corners with x-bit 1,
// so each cell loads only four values.
std::pair<int64_t, int64_t> rowCodes(const BinaryMask& mask, const CellBox& cells, int64_t y, int64_t z,
                                     std::vector<uint8_t>& lines, uint8_t* codes)
{
    int64_t first = mask.dims[0];
    int64_t last = -1;
    std::array<int64_t, 4> rows{-1, -1, -1, -1};
    for (int k = 0; k < 4; ++k) {
        const int64_t my = cells.lo[1] + y + (k & 1);
        const int64_t mz = cells.lo[2] + z + (k >> 1);
        if (my < 0 || my >= mask.dims[1] || mz < 0 || mz >= mask.dims[2]) continue;
        const int64_t r = mz * mask.dims[1] + my;
        const auto& extent = cells.extents[static_cast<size_t>(r)];
        if (extent[0] > extent[1]) continue;
        rows[k] = r;
        first = std::min<int64_t>(first, extent[0]);
        last = std::max<int64_t>(last, extent[1]);
    }
    const int64_t cx = cells.count[0];
    if (last < 0) {
        std::memset(codes, 0, static_cast<size_t>(cx));
        return {0, 0};
    }
    // Points first - 1 .. last + 1 (local 0 .. width - 1); cells with corner 0 at first - 1 .. last.
    const int64_t width = last - first + 3;
    lines.assign(static_cast<size_t>(4 * width), 0);
    for (int k = 0; k < 4; ++k)
        if (rows[k] >= 0)
            std::memcpy(lines.data() + k * width + 1, mask.data.data() + static_cast<size_t>(rows[k] * mask.dims[0] + first),
                        static_cast<size_t>(last - first + 1));
    const uint8_t* p = lines.data();
    auto high = [&](int64_t i) {
        return (p[i] << 1) | (p[width + i] << 3) | (p[2 * width + i] << 5) | (p[3 * width + i] << 7);
    };
    const int64_t begin = first - 1 - cells.lo[0];
    const int64_t end = last + 1 - cells.lo[0];
    std::memset(codes, 0, static_cast<size_t>(begin));
    std::memset(codes + end, 0, static_cast<size_t>(cx - end));
    int code = high(0);  // as if the previous cube's x-bit-1 corners were the row's first points
    for (int64_t i = 0; i < end - begin; ++i) {
        code = ((code >> 1) & 0x55) | high(i + 1);
        codes[begin + i] = static_cast<uint8_t>(code);
    }
    return {begin, end};
}

// Codes of one cell layer, and the id of each cell's first vertex (ids numbered from first_vertex in cell
// order, within a cell by edge type); writes the vertices when `write` is set. Returns the next free id.
struct Layer {
    std::vector<uint8_t> codes;
    std::vector<uint32_t> first_ids;  ///< valid inside each row's range
    std::vector<std::pair<int64_t, int64_t>> ranges;  ///< per cell row: the cells that may be non-zero
};

uint32_t numberLayer(const BinaryMask& mask, const CellBox& cells, int64_t z, uint32_t first_vertex, bool write,
                     std::vector<uint8_t>& lines, Layer& layer, TriangleMesh& mesh)
{
    uint32_t next = first_vertex;
    const int64_t cx = cells.count[0];
    uint8_t* codes = layer.codes.data();
    uint32_t* first_ids = layer.first_ids.data();
    for (int64_t y = 0; y < cells.count[1]; ++y) {
        const auto range = rowCodes(mask, cells, y, z, lines, codes + y * cx);
        layer.ranges[static_cast<size_t>(y)] = range;
        for (int64_t x = range.first; x < range.second; ++x) {
            const int code = codes[y * cx + x];
            first_ids[y * cx + x] = next;
            if (code == 0 || code == 0xff) continue;
            const int crossed = kCodeTables.crossed[code];
            if (write) {
                const auto px = static_cast<float>(cells.lo[0] + x);
                const auto py = static_cast<float>(cells.lo[1] + y);
                const auto pz = static_cast<float>(cells.lo[2] + z);
                std::array<float, 3>* out = mesh.vertices.data() + next;
                // The vertex is the edge midpoint, computed as the former full-grid loop did (same floats).
                for (int t = 1; t <= tet::kEdgeTypeCount; ++t)
                    if ((crossed >> t) & 1)
                        *out++ = {px + 0.5f * static_cast<float>(t & 1), py + 0.5f * static_cast<float>((t >> 1) & 1),
                                  pz + 0.5f * static_cast<float>((t >> 2) & 1)};
            }
            next += kCodeTables.bits[crossed];
        }
    }
    return next;
}

// Writes the triangles of cell layer z from triangle index `first`; `layers` holds layers z and z + 1.
void emitLayer(const CellBox& cells, int64_t z, const std::array<Layer, 2>& layers, size_t first, TriangleMesh& mesh)
{
    const int64_t cx = cells.count[0];
    const Layer& layer = layers[z & 1];
    std::array<uint32_t, 3>* out = mesh.triangles.data() + first;
    for (int64_t y = 0; y < cells.count[1]; ++y)
        for (int64_t x = layer.ranges[static_cast<size_t>(y)].first; x < layer.ranges[static_cast<size_t>(y)].second; ++x) {
            const int code = layer.codes[y * cx + x];
            if (code == 0 || code == 0xff) continue;
            for (int t = 0; t < tet::kTetrahedronCount; ++t) {
                int m = 0;
                for (int i = 0; i < 4; ++i) m |= ((code >> tet::kTetCorners[t][i]) & 1) << i;
                const tet::TetCase& tet_case = tet::kCases[t][m];
                for (int k = 0; k < tet_case.triangle_count; ++k) {
                    std::array<uint32_t, 3>& triangle = *out++;
                    for (int v = 0; v < 3; ++v) {
                        const uint8_t edge = tet_case.triangles[k][v];
                        const int p = tet::edgeCorner(edge);
                        const Layer& owner_layer = layers[(z + ((p >> 2) & 1)) & 1];
                        const size_t owner = static_cast<size_t>((y + ((p >> 1) & 1)) * cx + x + (p & 1));
                        const unsigned below = (1u << tet::edgeType(edge)) - 1;  // the owner's earlier edge types
                        triangle[v] = owner_layer.first_ids[owner] +
                                      kCodeTables.bits[kCodeTables.crossed[owner_layer.codes[owner]] & below];
                    }
                }
            }
        }
}

}  // namespace

TriangleMesh extractMarchingTetrahedra(const BinaryMask& mask, const Progress& progress)
{
    progress.report("surface", 0.0);
    TriangleMesh mesh;
    CellBox cells;
    if (!surfaceCells(mask, cells)) {
        progress.report("surface", 1.0);
        return mesh;
    }
    const int64_t cz = cells.count[2];
    const auto layer_cells = static_cast<size_t>(cells.count[0] * cells.count[1]);

    // Pass 1, count: vertices and triangles per cell layer, on all cores, in pieces taken first come, first served:
    // the surface is not spread evenly over z (on the 300³ phantom the halves of the layers took 3.0 and 3.4–4.1 ms
    // here, and 11 and 13–18 ms in pass 2).
    std::vector<uint32_t> layer_vertices(static_cast<size_t>(cz) + 1, 0);
    std::vector<uint64_t> layer_triangles(static_cast<size_t>(cz) + 1, 0);
    parallelForPieces(
        cz,
        [&](int64_t z_begin, int64_t z_end) {
            std::vector<uint8_t> lines;
            std::vector<uint8_t> codes(static_cast<size_t>(cells.count[0]));
            for (int64_t z = z_begin; z < z_end && !progress.cancelled(); ++z) {
                uint32_t vertices = 0;
                uint64_t triangles = 0;
                for (int64_t y = 0; y < cells.count[1]; ++y) {
                    const auto range = rowCodes(mask, cells, y, z, lines, codes.data());
                    for (int64_t x = range.first; x < range.second; ++x) {
                        const uint8_t code = codes[static_cast<size_t>(x)];
                        vertices += kCodeTables.bits[kCodeTables.crossed[code]];
                        triangles += kCodeTables.triangles[code];
                    }
                }
                layer_vertices[static_cast<size_t>(z) + 1] = vertices;
                layer_triangles[static_cast<size_t>(z) + 1] = triangles;
            }
        },
        4);
    progress.report("surface", 0.3);

    // Prefix sums: where each layer's vertices and triangles start.
    for (size_t z = 1; z < layer_vertices.size(); ++z) {
        layer_vertices[z] += layer_vertices[z - 1];
        layer_triangles[z] += layer_triangles[z - 1];
    }
    mesh.vertices.resize(layer_vertices.back());  // LargeVector: on huge pages
    mesh.triangles.resize(layer_triangles.back());
    progress.report("surface", 0.4);

    // Pass 2, generate: each z slab numbers its layers from the counted offsets (and the next slab's first
    // layer without writing it), so the output is the single-threaded one, byte for byte. In pieces, as pass 1.
    parallelForPieces(
        cz,
        [&](int64_t z_begin, int64_t z_end) {
            std::vector<uint8_t> lines;
            std::array<Layer, 2> layers;
            for (Layer& layer : layers) {
                layer.codes.resize(layer_cells);
                layer.first_ids.resize(layer_cells);
                layer.ranges.resize(static_cast<size_t>(cells.count[1]));
            }
            auto number = [&](int64_t z, bool write) {
                numberLayer(mask, cells, z, layer_vertices[static_cast<size_t>(z)], write, lines, layers[z & 1], mesh);
            };
            number(z_begin, true);
            for (int64_t z = z_begin; z < z_end && !progress.cancelled(); ++z) {
                if (z + 1 < cz) number(z + 1, z + 1 < z_end);
                emitLayer(cells, z, layers, static_cast<size_t>(layer_triangles[static_cast<size_t>(z)]), mesh);
            }
        },
        4);
    progress.report("surface", 1.0);
    return mesh;
}

void transformToPhysical(TriangleMesh& mesh, const Volume& geometry)
{
    const bool mirrored = geometry.mirrored();
    parallelFor(static_cast<int64_t>(mesh.vertices.size()), [&](int64_t begin, int64_t end) {
        for (int64_t i = begin; i < end; ++i) {
            auto& v = mesh.vertices[static_cast<size_t>(i)];
            const auto p = geometry.toPhysical(v[0], v[1], v[2]);
            v = {static_cast<float>(p[0]), static_cast<float>(p[1]), static_cast<float>(p[2])};
        }
    }, int64_t{1} << 16);
    if (mirrored)
        parallelFor(static_cast<int64_t>(mesh.triangles.size()), [&](int64_t begin, int64_t end) {
            for (int64_t i = begin; i < end; ++i) std::swap(mesh.triangles[static_cast<size_t>(i)][1], mesh.triangles[static_cast<size_t>(i)][2]);
        }, int64_t{1} << 16);
}

}  // namespace fp
