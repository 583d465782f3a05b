#include "support/mask_shapes.h"

#include <cmath>

namespace fp::test {

BinaryMask sphereMask(int64_t n, double radius)
{
    BinaryMask mask({n, n, n});
    const double c = (static_cast<double>(n) - 1.0) / 2.0;
    for (int64_t z = 0; z < n; ++z)
        for (int64_t y = 0; y < n; ++y)
            for (int64_t x = 0; x < n; ++x) {
                const double dx = x - c, dy = y - c, dz = z - c;
                mask.set(x, y, z, dx * dx + dy * dy + dz * dz <= radius * radius ? 1 : 0);
            }
    return mask;
}

BinaryMask torusMask(int64_t n, double major_radius, double minor_radius)
{
    BinaryMask mask({n, n, n});
    const double c = (static_cast<double>(n) - 1.0) / 2.0;
    for (int64_t z = 0; z < n; ++z)
        for (int64_t y = 0; y < n; ++y)
            for (int64_t x = 0; x < n; ++x) {
                const double dx = x - c, dy = y - c, dz = z - c;
                const double ring = std::sqrt(dx * dx + dy * dy) - major_radius;
                mask.set(x, y, z, ring * ring + dz * dz <= minor_radius * minor_radius ? 1 : 0);
            }
    return mask;
}

BinaryMask randomMask(std::array<int64_t, 3> dims, double fill, uint64_t seed)
{
    BinaryMask mask(dims);
    uint64_t state = seed * 0x9E3779B97F4A7C15ull + 1;
    for (auto& v : mask.data) {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        v = static_cast<double>(state >> 11) * (1.0 / 9007199254740992.0) < fill ? 1 : 0;
    }
    return mask;
}

}  // namespace fp::test
