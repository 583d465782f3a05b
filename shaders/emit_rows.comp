#version 430 core
// Pass "emit": one invocation per row of cells walks it along x with the 3x3x3 points around the current cell
// in a sliding window. Each crossed cell writes its vertices (edge midpoints, in voxel-index coordinates, in
// edge-type order) and its triangles (in tetrahedron, then table order). A triangle vertex (owner corner p,
// edge type t) is the vertex of the cell at corner p with that type: its index is the scanned vertex offset
// of that cell's row, plus the vertices of that row's cells before it (counted as the walk goes, for the four
// rows a cell's corners touch), plus its crossed edges of lower type. This reproduces extractMarchingTetrahedra().
layout(local_size_x = 64) in;

#include "tet_tables.glsl"
#include "cell_grid.glsl"

layout(std430, binding = 1) readonly buffer RowOffsets { uvec2 offsets[]; };  // exclusive scan of the counts
layout(std430, binding = 2) writeonly buffer Vertices { float vertices[]; };  // x, y, z per vertex
layout(std430, binding = 3) writeonly buffer Triangles { uint triangles[]; };  // three indices per triangle

uniform uint u_row_count;      // the slab's own rows
uniform uint u_counted_rows;   // rows with offsets (the own rows plus the next layer's, when there is one)
uniform uint u_vertex_base;    // vertices emitted by earlier slabs

// Window bit (x * 9 + z * 3 + y) is point (x, y, z) of the 3x3x3 block whose corner is the current cell's
// corner 0. A column is the 9 points with the same x.
uint column3(ivec3 p)
{
    uint bits = 0u;
    for (int z = 0; z < 3; ++z)
        for (int y = 0; y < 3; ++y) bits |= maskAt(p + ivec3(0, y, z)) << uint(z * 3 + y);
    return bits;
}

uint pointBit(uint window, ivec3 q) { return (window >> uint(q.x * 9 + q.z * 3 + q.y)) & 1u; }

// Crossed edges of type 1..t-1 owned by the cell whose corner 0 is window point q.
uint lowerCrossedEdges(uint window, ivec3 q, uint t)
{
    const uint inside = pointBit(window, q);
    uint count = 0u;
    for (uint s = 1u; s < t; ++s) count += pointBit(window, q + cornerOffset(s)) ^ inside;
    return count;
}

uint cubeCode(uint window)
{
    uint code = 0u;
    for (uint c = 0u; c < 8u; ++c) code |= pointBit(window, cornerOffset(c)) << c;
    return code;
}

void main()
{
    const uint row = gl_GlobalInvocationID.x;
    if (row >= u_row_count) return;
    const uvec3 grid = cellGrid();
    const ivec3 p = rowStart(row);

    // Vertices owned by the cells before the current one, in the rows at corner offsets (0, dy, dz),
    // r = dy + 2 dz, starting from each row's scanned offset (rows past the grid or the slab own none).
    uint before[4];
    for (uint r = 0u; r < 4u; ++r) {
        const uint dy = r & 1u;
        const uint neighbour = row + dy + (r >> 1u) * grid.y;
        before[r] = uint(p.y) + dy < grid.y && neighbour < u_counted_rows ? offsets[neighbour].x : 0u;
    }
    uint triangle = offsets[row].y;

    uint window = column3(p) | column3(p + ivec3(1, 0, 0)) << 9u;
    for (int x = 0; x < int(grid.x); ++x) {
        window |= column3(p + ivec3(x + 2, 0, 0)) << 18u;
        uint owned[4];  // vertices of the cell at (x, y + dy, z + dz)
        for (uint r = 0u; r < 4u; ++r) owned[r] = lowerCrossedEdges(window, ivec3(0, int(r & 1u), int(r >> 1u)), 8u);

        const uint code = cubeCode(window);
        if (code != 0u && code != 0xFFu) {
            const uint crossed = crossedEdges(code);
            uint vertex = before[0];
            for (uint t = 1u; t < 8u; ++t) {
                if (((crossed >> t) & 1u) == 0u) continue;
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
                        const ivec3 corner = cornerOffset(edge >> 3u);
                        const uint r = uint(corner.y + 2 * corner.z);
                        const uint owner_start = before[r] + (corner.x == 1 ? owned[r] : 0u);
                        triangles[triangle * 3u + v] =
                            u_vertex_base + owner_start + lowerCrossedEdges(window, corner, edge & 7u);
                    }
                    ++triangle;
                }
            }
        }
        for (uint r = 0u; r < 4u; ++r) before[r] += owned[r];
        window >>= 9u;
    }
}
