#pragma once
// Analytic test masks shared by the core and GL tests.
#include <cstdint>

#include "core/binary_mask.h"

namespace fp::test {

/// Solid ball of the given radius (voxels) centred in a cube of side n.
BinaryMask sphereMask(int64_t n, double radius);
/// Solid torus around the z axis, centred, with major radius R and minor radius r (voxels).
BinaryMask torusMask(int64_t n, double major_radius, double minor_radius);
/// Random 0/1 mask with the given fill probability, reproducible from the seed.
BinaryMask randomMask(std::array<int64_t, 3> dims, double fill, uint64_t seed);

}  // namespace fp::test
