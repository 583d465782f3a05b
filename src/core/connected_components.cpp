#include "core/connected_components.h"

#include <algorithm>
#include <array>
#include <cassert>

namespace fp {
namespace {

struct Offset {
    int dx, dy, dz;
};

std::vector<Offset> neighbourOffsets(Connectivity connectivity)
{
    std::vector<Offset> offsets;
    for (int dz = -1; dz <= 1; ++dz)
        for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx) {
                const int nonzero = (dx != 0) + (dy != 0) + (dz != 0);
                if (nonzero == 0) continue;
                bool take = false;
                switch (connectivity) {
                case Connectivity::Six: take = nonzero == 1; break;
                case Connectivity::Eighteen: take = nonzero <= 2; break;
                case Connectivity::TwentySix: take = true; break;
                case Connectivity::Tetrahedral14:
                    // Edges of the six-tetrahedra split: all non-zero components share one sign.
                    take = (dx >= 0 && dy >= 0 && dz >= 0) || (dx <= 0 && dy <= 0 && dz <= 0);
                    break;
                }
                if (take) offsets.push_back({dx, dy, dz});
            }
    return offsets;
}

// Visits the component containing `seed` (voxels equal to `from`), setting them to `to`; returns its size.
// `queue` is scratch space reused across calls so no per-component allocation happens.
int64_t floodComponent(BinaryMask& mask, uint32_t seed, uint8_t from, uint8_t to, const std::vector<Offset>& offsets,
                       std::vector<uint32_t>& queue)
{
    const int64_t nx = mask.dims[0];
    const int64_t ny = mask.dims[1];
    const int64_t nz = mask.dims[2];
    const int64_t slice = nx * ny;
    uint8_t* data = mask.data.data();
    queue.clear();
    queue.push_back(seed);
    data[seed] = to;
    size_t head = 0;
    while (head < queue.size()) {
        const uint32_t i = queue[head++];
        const int64_t z = i / slice;
        const int64_t rest = i - z * slice;
        const int64_t y = rest / nx;
        const int64_t x = rest - y * nx;
        for (const Offset& o : offsets) {
            const int64_t X = x + o.dx;
            const int64_t Y = y + o.dy;
            const int64_t Z = z + o.dz;
            if (X < 0 || Y < 0 || Z < 0 || X >= nx || Y >= ny || Z >= nz) continue;
            const uint32_t j = static_cast<uint32_t>(Z * slice + Y * nx + X);
            if (data[j] != from) continue;
            data[j] = to;
            queue.push_back(j);
        }
    }
    return static_cast<int64_t>(queue.size());
}

}  // namespace

ComponentReport keepLargestComponent(BinaryMask& mask, Connectivity connectivity, const Progress& progress)
{
    assert(mask.voxelCount() < (int64_t{1} << 32));
    constexpr uint8_t kUnvisited = 1;
    constexpr uint8_t kVisited = 2;
    constexpr uint8_t kKept = 3;
    const std::vector<Offset> offsets = neighbourOffsets(connectivity);
    std::vector<uint32_t> queue;
    std::vector<int64_t> sizes;
    ComponentReport report;
    int64_t best_size = 0;
    uint32_t best_seed = 0;
    int64_t total = 0;
    const auto n = static_cast<uint32_t>(mask.voxelCount());
    const uint32_t report_every = std::max<uint32_t>(1, n / 64);
    for (uint32_t i = 0; i < n; ++i) {
        if (i % report_every == 0) progress.report("components", static_cast<double>(i) / n);
        if (mask.data[i] != kUnvisited) continue;
        const int64_t size = floodComponent(mask, i, kUnvisited, kVisited, offsets, queue);
        sizes.push_back(size);
        total += size;
        if (size > best_size) {
            best_size = size;
            best_seed = i;
        }
    }
    report.component_count = static_cast<int64_t>(sizes.size());
    if (best_size > 0) floodComponent(mask, best_seed, kVisited, kKept, offsets, queue);
    for (uint8_t& v : mask.data) v = v == kKept ? 1 : 0;
    const size_t top = std::min<size_t>(10, sizes.size());
    std::partial_sort(sizes.begin(), sizes.begin() + static_cast<std::ptrdiff_t>(top), sizes.end(), std::greater<>());
    report.largest_sizes.assign(sizes.begin(), sizes.begin() + static_cast<std::ptrdiff_t>(top));
    report.kept_voxels = best_size;
    report.discarded_voxels = total - best_size;
    progress.report("components", 1.0);
    return report;
}

int64_t fillCavities(BinaryMask& mask, const Progress& progress)
{
    assert(mask.voxelCount() < (int64_t{1} << 32));
    constexpr uint8_t kBackground = 0;
    constexpr uint8_t kOutside = 2;
    const std::vector<Offset> offsets = neighbourOffsets(Connectivity::Six);
    const int64_t nx = mask.dims[0];
    const int64_t ny = mask.dims[1];
    const int64_t nz = mask.dims[2];
    std::vector<uint32_t> queue;
    auto seedFrom = [&](int64_t x, int64_t y, int64_t z) {
        const auto i = static_cast<uint32_t>(mask.index(x, y, z));
        if (mask.data[i] == kBackground) floodComponent(mask, i, kBackground, kOutside, offsets, queue);
    };
    for (int64_t z = 0; z < nz; ++z) {
        progress.report("cavities", 0.9 * static_cast<double>(z) / static_cast<double>(nz));
        const bool z_face = z == 0 || z == nz - 1;
        for (int64_t y = 0; y < ny; ++y) {
            if (z_face || y == 0 || y == ny - 1) {
                for (int64_t x = 0; x < nx; ++x) seedFrom(x, y, z);
            } else {
                seedFrom(0, y, z);
                seedFrom(nx - 1, y, z);
            }
        }
    }
    int64_t filled = 0;
    for (uint8_t& v : mask.data) {
        filled += v == kBackground;
        v = v == kOutside ? 0 : 1;
    }
    progress.report("cavities", 1.0);
    return filled;
}

}  // namespace fp
