#pragma once
// CPU reference marching tetrahedra on a binary mask at isovalue 0.5 (every vertex at an edge midpoint).
#include "core/binary_mask.h"
#include "core/progress.h"
#include "core/mesh/triangle_mesh.h"
#include "core/volume.h"

namespace fp {

/// Extracts the closed, welded surface of the mask in voxel-index coordinates (voxel (i,j,k) at (i,j,k)).
/// The mask is treated as padded by one empty voxel on every side, so the surface is closed even where the
/// mask touches the border. Output order is deterministic and is the contract the GPU extractor reproduces:
/// vertices in cell order (cell = cube whose corner 0 is padded point (x,y,z), x fastest), within a cell by
/// edge type 1..7; triangles in cell order, within a cell by tetrahedron 0..5, then table order.
/// Throws CancelledError if progress is cancelled.
TriangleMesh extractMarchingTetrahedra(const BinaryMask& mask, const Progress& progress = {});

/// Maps a mesh from voxel-index coordinates to millimetres with the volume's spacing, origin and direction,
/// and reverses the winding when that map mirrors space, so normals keep pointing outward.
void transformToPhysical(TriangleMesh& mesh, const Volume& geometry);

}  // namespace fp
