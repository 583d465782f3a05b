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

void main()
{
    const uint row = gl_GlobalInvocationID.x;
    if (row > u_row_count) return;
    uvec2 count = uvec2(0u);
    if (row < u_row_count) {
        const ivec3 p = rowStart(row);
        uint starts[4];  // the mask rows at (y + dy, z + dz), index dy + 2 dz
        for (int r = 0; r < 4; ++r) starts[r] = maskRowStart(p.y + (r & 1), p.z + (r >> 1));
        uint square = 0u;  // the cell's corners at x; padded x = 0 is outside the mask
        for (int x = 0; x < int(cellGrid().x); ++x) {
            uint next = 0u;
            for (int r = 0; r < 4; ++r) next |= maskAt(starts[r], x + 1) << uint(r);
            const uint code = spread(square) | spread(next) << 1u;
            count += uvec2(uint(bitCount(crossedEdges(code))), kCubeTriangleCount[code]);
            square = next;
        }
    }
    counts[row] = count;
}
