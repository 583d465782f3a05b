#version 430 core
// Pass "emit": one invocation per row of cells walks it along x, keeping the 3x3x3 points around the current
// cell as three columns of four 2x2 squares. Each crossed cell writes its vertices (edge midpoints, in
// voxel-index coordinates, in edge-type order) and its triangles (in tetrahedron, then table order). A
// triangle vertex (owner corner p, edge type t) is the vertex of the cell at corner p with that type: its
// index is the scanned vertex offset of that cell's row, plus the vertices of that row's cells before it
// (counted as the walk goes, for the four rows a cell's corners touch), plus the owner's crossed edges of
// lower type. This reproduces extractMarchingTetrahedra().
layout(local_size_x = 64) in;

#include "tet_tables.glsl"
#include "cell_grid.glsl"

layout(std430, binding = 1) readonly buffer RowOffsets { uvec2 offsets[]; };  // exclusive scan of the counts
layout(std430, binding = 2) writeonly buffer Vertices { float vertices[]; };  // x, y, z per vertex
layout(std430, binding = 3) writeonly buffer Triangles { uint triangles[]; };  // three indices per triangle

uniform uint u_row_count;      // the slab's own rows
uniform uint u_counted_rows;   // rows with offsets (the own rows plus the next layer's, when there is one)
uniform uint u_vertex_base;    // vertices emitted by earlier slabs

// The column of points at padded x: its four 2x2 squares at (dy, dz), square r = dy + 2 dz in bits 4r..4r+3.
uint columnSquares(const uint starts[9], int x)
{
    uint points = 0u;  // bit (dz * 3 + dy)
    for (int i = 0; i < 9; ++i) points |= maskAt(starts[i], x) << uint(i);
    uint squares = 0u;
    for (uint r = 0u; r < 4u; ++r) {
        const uint base = (r >> 1u) * 3u + (r & 1u);
        squares |= (((points >> base) & 3u) | ((points >> (base + 3u)) & 3u) << 2u) << (4u * r);
    }
    return squares;
}

uint square(uint squares, uint r) { return (squares >> (4u * r)) & 0xFu; }

void main()
{
    const uint row = gl_GlobalInvocationID.x;
    if (row >= u_row_count) return;
    // A cell has triangles exactly when it owns a vertex, so a row that owns none has nothing to emit
    // (offsets[row + 1] exists: the counted rows are at least one more, or the scan's trailing total).
    const uvec2 first = offsets[row];
    if (offsets[row + 1u].x == first.x) return;
    const uvec3 grid = cellGrid();
    const ivec3 p = rowStart(row);

    uint starts[9];  // the mask rows at (y + dy, z + dz), index dy + 3 dz, dy and dz in 0..2
    for (int i = 0; i < 9; ++i) starts[i] = maskRowStart(p.y + i % 3, p.z + i / 3);
    // Vertices owned by the cells before the current one in the rows at (y + dy, z + dz), r = dy + 2 dz,
    // starting from each row's scanned offset (rows past the grid or the slab own none).
    uint before[4];
    for (uint r = 0u; r < 4u; ++r) {
        const uint dy = r & 1u;
        const uint neighbour = row + dy + (r >> 1u) * grid.y;
        before[r] = uint(p.y) + dy < grid.y && neighbour < u_counted_rows ? offsets[neighbour].x : 0u;
    }
    uint triangle = first.y;

    uint here = 0u;                       // columns at x, x + 1, x + 2; padded x = 0 is outside the mask
    uint next = columnSquares(starts, 1);
    for (int x = 0; x < int(grid.x); ++x) {
        const uint after = columnSquares(starts, x + 2);
        uint crossed[8];  // crossed edges of the cell at corner c of the current cell, c = dx + 2 dy + 4 dz
        for (uint r = 0u; r < 4u; ++r) {
            crossed[2u * r] = crossedEdges(spread(square(here, r)) | spread(square(next, r)) << 1u);
            crossed[2u * r + 1u] = crossedEdges(spread(square(next, r)) | spread(square(after, r)) << 1u);
        }
        const uint code = spread(square(here, 0u)) | spread(square(next, 0u)) << 1u;
        if (crossed[0] != 0u) {
            uint vertex = before[0];
            for (uint types = crossed[0]; types != 0u; types &= types - 1u) {  // crossed edge types, rising
                const uint t = uint(findLSB(types));
                vertices[vertex * 3u + 0u] = float(x - 1) + 0.5 * float(t & 1u);
                vertices[vertex * 3u + 1u] = float(p.y - 1) + 0.5 * float((t >> 1u) & 1u);
                vertices[vertex * 3u + 2u] = float(p.z - 1) + 0.5 * float((t >> 2u) & 1u);
                ++vertex;
            }
            for (uint tet = 0u; tet < kTetrahedronCount; ++tet) {
                uint tet_code = 0u;
                for (uint i = 0u; i < 4u; ++i) tet_code |= ((code >> kTetCorners[tet * 4u + i]) & 1u) << i;
                const uint tet_case = tet * 16u + tet_code;
                for (uint k = 0u; k < kTetCaseTriangleCount[tet_case]; ++k) {
                    const uint edges = kTetCaseTriangles[tet_case * 2u + k];
                    for (uint v = 0u; v < 3u; ++v) {
                        const uint edge = (edges >> (8u * v)) & 0xFFu;
                        const uint corner = edge >> 3u;
                        const uint r = corner >> 1u;
                        const uint owner_start = before[r] + ((corner & 1u) != 0u ? uint(bitCount(crossed[2u * r])) : 0u);
                        const uint lower = uint(bitCount(crossed[corner] & ((1u << (edge & 7u)) - 1u)));
                        triangles[triangle * 3u + v] = u_vertex_base + owner_start + lower;
                    }
                    ++triangle;
                }
            }
        }
        for (uint r = 0u; r < 4u; ++r) before[r] += uint(bitCount(crossed[2u * r]));
        here = next;
        next = after;
    }
}
