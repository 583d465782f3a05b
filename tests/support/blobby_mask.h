#pragma once
// A large, organic-looking mask for the GL tests and benchmarks when no phantom is at hand: a union of
// overlapping balls (one solid body with bumps, a tunnel and loose satellites), reproducible from the seed.
#include <cstdint>

#include "core/binary_mask.h"

namespace fp::test {

/// A cube of side n filled with a blobby body and a few separate blobs; about a fifth of the voxels set.
BinaryMask blobbyMask(int64_t n, uint64_t seed = 1);

}  // namespace fp::test
