#pragma once
// Flat-array grid operations the phantom is built with: a portable random generator, separable blur,
// correlated noise and 6-connected flood fills. Every grid is x fastest, dims[0] * dims[1] * dims[2] values.
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace fp::phantom {

using Dims = std::array<int64_t, 3>;

inline size_t cellCount(const Dims& dims) { return static_cast<size_t>(dims[0] * dims[1] * dims[2]); }

/// splitmix64's output function: a well-mixed 64-bit hash of x (the same on every platform).
uint64_t mix64(uint64_t x);

/// splitmix64: a tiny generator whose sequence depends only on the seed (unlike std distributions).
class Rng {
public:
    explicit Rng(uint64_t seed) : m_state(seed) {}
    uint64_t next();
    /// Uniform in [0, 1).
    double uniform();
    /// Uniform in [lo, hi).
    double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }

private:
    uint64_t m_state;
};

/// Replaces each value by (previous + 2 * itself + next) / 4 along one axis (0, 1 or 2); edges repeat.
void blurAxis(std::vector<float>& values, const Dims& dims, int axis);

/// Zero-mean noise with unit variance, smoothed twice along x and z and once along y (so its grain is longer
/// across the beam than along it). Deterministic from the seed; each voxel's raw value depends only on
/// (seed, voxel index).
std::vector<float> correlatedNoise(const Dims& dims, uint64_t seed);

/// 1 for every voxel with open[i] != 0 that a 6-connected path through open voxels joins to the border.
std::vector<uint8_t> floodFromBorder(const std::vector<uint8_t>& open, const Dims& dims);

/// The largest 6-connected component of the voxels with member[i] != 0, as a 0/1 grid (ties: first found in
/// x-fastest order). All zero when no voxel is a member.
std::vector<uint8_t> largestComponent(const std::vector<uint8_t>& member, const Dims& dims);

}  // namespace fp::phantom
