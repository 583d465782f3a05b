// The mask of one slab and the cell grid over it, shared by classify_rows.comp and emit_rows.comp.
// The mask is padded by one empty voxel conceptually: padded point p is voxel p - 1, and outside the mask
// every point is empty. A cell is the cube whose corner 0 is padded point p, for p in [0, dims] per axis.
// Work goes by rows of cells along x, one invocation per row: rows are numbered y fastest, then the slab's
// layers u_cell_z0, u_cell_z0 + 1, ...
// Mask bytes (0 or 1, x fastest) sit four to a uint; the slab's first uploaded voxel layer is u_mask_z0 and
// its first voxel is byte u_mask_byte_shift of word 0.

layout(std430, binding = 0) readonly buffer MaskWords { uint mask_words[]; };

uniform uvec3 u_mask_dims;      // voxels per axis (not padded)
uniform uint u_cell_z0;         // global cell layer of the slab's first row
uniform uint u_mask_z0;         // first voxel layer uploaded for this slab
uniform uint u_mask_byte_shift; // byte of mask_words[0] holding voxel (0, 0, u_mask_z0)

const uint kNoRow = 0xFFFFFFFFu;

// Byte index in mask_words of voxel (0, py - 1, pz - 1), the start of the mask row holding padded points
// (*, py, pz); kNoRow when that row is outside the mask (all its points are empty).
uint maskRowStart(int py, int pz)
{
    const int vy = py - 1;
    const int vz = pz - 1;
    if (vy < 0 || vz < 0 || vy >= int(u_mask_dims.y) || vz >= int(u_mask_dims.z)) return kNoRow;
    return ((uint(vz) - u_mask_z0) * u_mask_dims.y + uint(vy)) * u_mask_dims.x + u_mask_byte_shift;
}

// 1 when padded point px of the mask row starting at byte row_start is inside, else 0.
uint maskAt(uint row_start, int px)
{
    const int vx = px - 1;
    if (row_start == kNoRow || vx < 0 || vx >= int(u_mask_dims.x)) return 0u;
    const uint index = row_start + uint(vx);
    return ((mask_words[index >> 2u] >> ((index & 3u) * 8u)) & 0xFFu) != 0u ? 1u : 0u;
}

// A 2x2 square of points with the same x, at (y, z), (y + 1, z), (y, z + 1), (y + 1, z + 1): bits 0..3.
// spread() moves square bit i to cube-code bit 2i (the corners at x); shifted left once, those at x + 1.
uint spread(uint square) { return (square & 1u) | (square & 2u) << 1u | (square & 4u) << 2u | (square & 8u) << 3u; }

// Cells per axis: one more than voxels (the padding adds two points, a cell spans two).
uvec3 cellGrid() { return u_mask_dims + uvec3(1u); }

// Corner 0 of the first cell of the slab's row `row`, as a padded point.
ivec3 rowStart(uint row)
{
    const uint rows_per_layer = cellGrid().y;
    return ivec3(0, int(row % rows_per_layer), int(row / rows_per_layer + u_cell_z0));
}

// Position of cube corner c (bit 0: +x, bit 1: +y, bit 2: +z).
ivec3 cornerOffset(uint c) { return ivec3(int(c & 1u), int((c >> 1u) & 1u), int(c >> 2u)); }

// Bit t (1..7) set when the cell's edge of type t (from corner 0 to corner t) is crossed by the surface.
uint crossedEdges(uint code) { return (code ^ ((code & 1u) * 0xFFu)) & 0xFEu; }
