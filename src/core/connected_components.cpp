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

// The mask copied into a grid with a one-voxel border of kBorder, so a flood never needs bounds checks:
// neighbours are fixed flat offsets and the border matches no flood's "from" value.
constexpr uint8_t kBorder = 0xff;

struct BorderedGrid {
    std::array<int64_t, 3> dims;  // mask dims + 2
    std::vector<uint8_t> data;
    std::vector<int64_t> offsets;

    size_t index(int64_t x, int64_t y, int64_t z) const
    {
        return static_cast<size_t>(((z + 1) * dims[1] + (y + 1)) * dims[0] + (x + 1));
    }
};

BorderedGrid borderedCopy(const BinaryMask& mask, Connectivity connectivity)
{
    BorderedGrid grid;
    grid.dims = {mask.dims[0] + 2, mask.dims[1] + 2, mask.dims[2] + 2};
    assert(grid.dims[0] * grid.dims[1] * grid.dims[2] <= int64_t{UINT32_MAX});
    grid.data.assign(static_cast<size_t>(grid.dims[0] * grid.dims[1] * grid.dims[2]), kBorder);
    for (int64_t z = 0; z < mask.dims[2]; ++z)
        for (int64_t y = 0; y < mask.dims[1]; ++y) {
            const uint8_t* src = mask.data.data() + mask.index(0, y, z);
            std::copy(src, src + mask.dims[0], grid.data.data() + grid.index(0, y, z));
        }
    for (const Offset& o : neighbourOffsets(connectivity))
        grid.offsets.push_back((o.dz * grid.dims[1] + o.dy) * grid.dims[0] + o.dx);
    return grid;
}

// Writes the grid's interior back into the mask, mapping each value through `keep`.
template <typename Keep>
void copyBack(const BorderedGrid& grid, BinaryMask& mask, Keep keep)
{
    for (int64_t z = 0; z < mask.dims[2]; ++z)
        for (int64_t y = 0; y < mask.dims[1]; ++y) {
            const uint8_t* src = grid.data.data() + grid.index(0, y, z);
            uint8_t* dst = mask.data.data() + mask.index(0, y, z);
            for (int64_t x = 0; x < mask.dims[0]; ++x) dst[x] = keep(src[x]) ? 1 : 0;
        }
}

// Visits the component containing `seed` (voxels equal to `from`), setting them to `to`; returns its size.
// `queue` is scratch space reused across calls so no per-component allocation happens.
// A flood can span most of the volume, so it polls for cancellation every 2^20 voxels.
int64_t floodComponent(BorderedGrid& grid, size_t seed, uint8_t from, uint8_t to, std::vector<uint32_t>& queue,
                       const Progress* progress = nullptr)
{
    uint8_t* data = grid.data.data();
    queue.clear();
    queue.push_back(static_cast<uint32_t>(seed));
    data[seed] = to;
    for (size_t head = 0; head < queue.size(); ++head) {
        if ((head & 0xfffff) == 0xfffff && progress != nullptr && progress->cancelled()) throw CancelledError();
        const size_t i = queue[head];
        for (const int64_t offset : grid.offsets) {
            const size_t j = static_cast<size_t>(static_cast<int64_t>(i) + offset);
            if (data[j] != from) continue;
            data[j] = to;
            queue.push_back(static_cast<uint32_t>(j));
        }
    }
    return static_cast<int64_t>(queue.size());
}

}  // namespace

ComponentReport keepLargestComponent(BinaryMask& mask, Connectivity connectivity, const Progress& progress)
{
    constexpr uint8_t kUnvisited = 1;
    constexpr uint8_t kVisited = 2;
    constexpr uint8_t kKept = 3;
    BorderedGrid grid = borderedCopy(mask, connectivity);
    std::vector<uint32_t> queue;
    std::vector<int64_t> sizes;
    ComponentReport report;
    int64_t best_size = 0;
    size_t best_seed = 0;
    int64_t total = 0;
    const int64_t depth = mask.dims[2];
    for (int64_t z = 0; z < depth; ++z) {
        progress.report("components", static_cast<double>(z) / static_cast<double>(depth));
        for (int64_t y = 0; y < mask.dims[1]; ++y) {
            const size_t row = grid.index(0, y, z);
            for (int64_t x = 0; x < mask.dims[0]; ++x) {
                if (grid.data[row + x] != kUnvisited) continue;
                const int64_t size = floodComponent(grid, row + x, kUnvisited, kVisited, queue, &progress);
                sizes.push_back(size);
                total += size;
                if (size > best_size) {
                    best_size = size;
                    best_seed = row + x;
                }
            }
        }
    }
    report.component_count = static_cast<int64_t>(sizes.size());
    if (best_size > 0) floodComponent(grid, best_seed, kVisited, kKept, queue, &progress);
    copyBack(grid, mask, [](uint8_t v) { return v == kKept; });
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
    constexpr uint8_t kBackground = 0;
    constexpr uint8_t kOutside = 2;
    progress.report("cavities", 0.0);
    BorderedGrid grid = borderedCopy(mask, Connectivity::Six);
    std::vector<uint32_t> queue;
    auto seedFrom = [&](int64_t x, int64_t y, int64_t z) {
        const size_t i = grid.index(x, y, z);
        if (grid.data[i] == kBackground) floodComponent(grid, i, kBackground, kOutside, queue, &progress);
    };
    const int64_t nx = mask.dims[0];
    const int64_t ny = mask.dims[1];
    const int64_t nz = mask.dims[2];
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
    copyBack(grid, mask, [&filled](uint8_t v) {
        filled += v == kBackground;
        return v != kOutside;
    });
    progress.report("cavities", 1.0);
    return filled;
}

}  // namespace fp
