#version 430 core
// Pass "classify": one invocation per row of cells walks it along x and counts the crossed edges its cells own
// (its vertices) and its triangles. The rows are the slab's own layers plus one more, whose vertices the
// slab's top triangles refer to. counts[u_row_count] is set to zero so the exclusive scan leaves the totals
// there.
layout(local_size_x = 64) in;

#include "tet_tables.glsl"
#include "cell_grid.glsl"

layout(std430, binding = 1) writeonly buffer RowCounts { uvec2 counts[]; };  // (vertices, triangles)

uniform uint u_row_count;  // rows classified

// Bit (dz * 2 + dy) set when padded point p + (0, dy, dz) is inside, for dy, dz in 0..1.
uint column2(ivec3 p)
{
    return maskAt(p) | maskAt(p + ivec3(0, 1, 0)) << 1u | maskAt(p + ivec3(0, 0, 1)) << 2u |
           maskAt(p + ivec3(0, 1, 1)) << 3u;
}

// Column bit i to code bit 2i: the corners with the same x.
uint spread(uint column) { return (column & 1u) | (column & 2u) << 1u | (column & 4u) << 2u | (column & 8u) << 3u; }

void main()
{
    const uint row = gl_GlobalInvocationID.x;
    if (row > u_row_count) return;
    uvec2 count = uvec2(0u);
    if (row < u_row_count) {
        const ivec3 p = rowStart(row);
        uint column = column2(p);
        for (int x = 0; x < int(cellGrid().x); ++x) {
            const uint next = column2(p + ivec3(x + 1, 0, 0));
            const uint code = spread(column) | spread(next) << 1u;
            count += uvec2(uint(bitCount(crossedEdges(code))), kCubeTriangleCount[code]);
            column = next;
        }
    }
    counts[row] = count;
}
