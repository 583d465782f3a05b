#include "core/mesh/marching_tetrahedra.h"

#include <utility>

#include "core/mesh/tetrahedra_table.h"

namespace fp {
namespace {

// The mask with one empty voxel around it, so every cube index is in range without bounds checks.
struct PaddedMask {
    std::array<int64_t, 3> dims;
    std::vector<uint8_t> data;
};

PaddedMask padMask(const BinaryMask& mask)
{
    PaddedMask padded;
    padded.dims = {mask.dims[0] + 2, mask.dims[1] + 2, mask.dims[2] + 2};
    const int64_t nx = padded.dims[0];
    const int64_t slice = nx * padded.dims[1];
    padded.data.assign(static_cast<size_t>(slice * padded.dims[2]), 0);
    for (int64_t z = 0; z < mask.dims[2]; ++z)
        for (int64_t y = 0; y < mask.dims[1]; ++y) {
            const uint8_t* src = mask.data.data() + mask.index(0, y, z);
            uint8_t* dst = padded.data.data() + (z + 1) * slice + (y + 1) * nx + 1;
            std::copy(src, src + mask.dims[0], dst);
        }
    return padded;
}

// Cube codes (bit c = corner c inside) of one row of cells, x = 0 .. count-1. Moving one cell along x, the
// corners with x-bit 0 are the previous cube's corners with x-bit 1, so each cell loads only four values.
void rowCodes(const uint8_t* row, int64_t count, int64_t px, int64_t slice, uint8_t* codes)
{
    auto high = [&](int64_t x) {
        const uint8_t* p = row + x;
        return (p[0] << 1) | (p[px] << 3) | (p[slice] << 5) | (p[px + slice] << 7);
    };
    int code = high(0);  // as if the previous cube's x-bit-1 corners were the row's first points
    for (int64_t x = 0; x < count; ++x) {
        code = ((code >> 1) & 0x55) | high(x + 1);
        codes[x] = static_cast<uint8_t>(code);
    }
}

}  // namespace

TriangleMesh extractMarchingTetrahedra(const BinaryMask& mask, const Progress& progress)
{
    const PaddedMask padded = padMask(mask);
    const int64_t px = padded.dims[0];
    const int64_t slice = px * padded.dims[1];
    // Cells are the cubes whose corner 0 is a padded point with every coordinate below the last.
    const int64_t cx = padded.dims[0] - 1;
    const int64_t cy = padded.dims[1] - 1;
    const int64_t cz = padded.dims[2] - 1;
    const size_t layer_slots = static_cast<size_t>(cx * cy * 8);
    // Vertex ids of the edges owned by two consecutive cell layers (slot = cell * 8 + edge type).
    std::array<std::vector<uint32_t>, 2> ids{std::vector<uint32_t>(layer_slots), std::vector<uint32_t>(layer_slots)};
    const size_t layer_cells = static_cast<size_t>(cx * cy);
    std::array<std::vector<uint8_t>, 2> codes{std::vector<uint8_t>(layer_cells), std::vector<uint8_t>(layer_cells)};
    TriangleMesh mesh;

    auto numberLayer = [&](int64_t z) {
        uint32_t* layer_ids = ids[z & 1].data();
        uint8_t* layer_codes = codes[z & 1].data();
        for (int64_t y = 0; y < cy; ++y) {
            rowCodes(padded.data.data() + z * slice + y * px, cx, px, slice, layer_codes + y * cx);
            for (int64_t x = 0; x < cx; ++x) {
                const int code = layer_codes[y * cx + x];
                if (code == 0 || code == 0xff) continue;
                uint32_t* slot = layer_ids + (y * cx + x) * 8;
                for (int t = 1; t <= tet::kEdgeTypeCount; ++t) {
                    if (((code >> t) & 1) == (code & 1)) continue;
                    slot[t] = static_cast<uint32_t>(mesh.vertices.size());
                    // Padded point (x,y,z) is voxel (x-1, y-1, z-1); the vertex is the edge midpoint.
                    mesh.vertices.push_back({static_cast<float>(x - 1) + 0.5f * static_cast<float>(t & 1),
                                             static_cast<float>(y - 1) + 0.5f * static_cast<float>((t >> 1) & 1),
                                             static_cast<float>(z - 1) + 0.5f * static_cast<float>((t >> 2) & 1)});
                }
            }
        }
    };

    auto emitLayer = [&](int64_t z) {
        const uint8_t* layer_codes = codes[z & 1].data();
        for (int64_t y = 0; y < cy; ++y)
            for (int64_t x = 0; x < cx; ++x) {
                const int code = layer_codes[y * cx + x];
                if (code == 0 || code == 0xff) continue;
                for (int t = 0; t < tet::kTetrahedronCount; ++t) {
                    int m = 0;
                    for (int i = 0; i < 4; ++i) m |= ((code >> tet::kTetCorners[t][i]) & 1) << i;
                    const tet::TetCase& tet_case = tet::kCases[t][m];
                    for (int k = 0; k < tet_case.triangle_count; ++k) {
                        std::array<uint32_t, 3> triangle{};
                        for (int v = 0; v < 3; ++v) {
                            const uint8_t edge = tet_case.triangles[k][v];
                            const int p = tet::edgeCorner(edge);
                            const int64_t ox = x + (p & 1);
                            const int64_t oy = y + ((p >> 1) & 1);
                            const int64_t oz = z + ((p >> 2) & 1);
                            triangle[v] = ids[oz & 1][(oy * cx + ox) * 8 + tet::edgeType(edge)];
                        }
                        mesh.triangles.push_back(triangle);
                    }
                }
            }
    };

    numberLayer(0);
    for (int64_t z = 0; z < cz; ++z) {
        if ((z & 7) == 0) progress.report("surface", static_cast<double>(z) / static_cast<double>(cz));
        if (z + 1 < cz) numberLayer(z + 1);
        emitLayer(z);
    }
    progress.report("surface", 1.0);
    return mesh;
}

void transformToPhysical(TriangleMesh& mesh, const Volume& geometry)
{
    for (auto& v : mesh.vertices) {
        const auto p = geometry.toPhysical(v[0], v[1], v[2]);
        v = {static_cast<float>(p[0]), static_cast<float>(p[1]), static_cast<float>(p[2])};
    }
    if (geometry.mirrored())
        for (auto& t : mesh.triangles) std::swap(t[1], t[2]);
}

}  // namespace fp
