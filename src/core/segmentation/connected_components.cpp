#include "core/segmentation/connected_components.h"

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

struct Box {
    std::array<int64_t, 3> lo;
    std::array<int64_t, 3> hi;  // inclusive
};

// A box of the mask copied into a grid with a one-voxel border of kBorder, so a flood never needs bounds
// checks: neighbours are fixed flat offsets and the border matches no flood's "from" value.
struct BorderedGrid {
    Box box;
    std::array<int64_t, 3> dims;  // box size + 2
    std::vector<uint8_t> data;
    std::vector<int64_t> offsets;

    // (x, y, z) in mask coordinates, inside the box.
    size_t index(int64_t x, int64_t y, int64_t z) const
    {
        return static_cast<size_t>(((z - box.lo[2] + 1) * dims[1] + (y - box.lo[1] + 1)) * dims[0] +
                                   (x - box.lo[0] + 1));
    }
};

Box wholeMask(const BinaryMask& mask) { return {{0, 0, 0}, {mask.dims[0] - 1, mask.dims[1] - 1, mask.dims[2] - 1}}; }

BorderedGrid borderedCopy(const BinaryMask& mask, Connectivity connectivity, const Box& box)
{
    BorderedGrid grid;
    grid.box = box;
    for (int a = 0; a < 3; ++a) grid.dims[a] = box.hi[a] - box.lo[a] + 3;
    assert(grid.dims[0] * grid.dims[1] * grid.dims[2] <= int64_t{UINT32_MAX});
    grid.data.assign(static_cast<size_t>(grid.dims[0] * grid.dims[1] * grid.dims[2]), kBorder);
    const int64_t width = box.hi[0] - box.lo[0] + 1;
    for (int64_t z = box.lo[2]; z <= box.hi[2]; ++z)
        for (int64_t y = box.lo[1]; y <= box.hi[1]; ++y) {
            const uint8_t* src = mask.data.data() + mask.index(box.lo[0], y, z);
            std::copy(src, src + width, grid.data.data() + grid.index(box.lo[0], y, z));
        }
    for (const Offset& o : neighbourOffsets(connectivity))
        grid.offsets.push_back((o.dz * grid.dims[1] + o.dy) * grid.dims[0] + o.dx);
    return grid;
}

// Writes the grid's box back into the mask, mapping each value through `keep`.
template <typename Keep>
void copyBack(const BorderedGrid& grid, BinaryMask& mask, Keep keep)
{
    const Box& box = grid.box;
    for (int64_t z = box.lo[2]; z <= box.hi[2]; ++z)
        for (int64_t y = box.lo[1]; y <= box.hi[1]; ++y) {
            const uint8_t* src = grid.data.data() + grid.index(box.lo[0], y, z);
            uint8_t* dst = mask.data.data() + mask.index(box.lo[0], y, z);
            for (int64_t x = 0; x <= box.hi[0] - box.lo[0]; ++x) dst[x] = keep(src[x]) ? 1 : 0;
        }
}

// The set voxels' bounding box grown by one voxel (clamped to the mask); false when no voxel is set.
bool grownBoundingBox(const BinaryMask& mask, Box& box)
{
    box = {{mask.dims[0], mask.dims[1], mask.dims[2]}, {-1, -1, -1}};
    for (int64_t z = 0; z < mask.dims[2]; ++z)
        for (int64_t y = 0; y < mask.dims[1]; ++y) {
            const uint8_t* row = mask.data.data() + mask.index(0, y, z);
            for (int64_t x = 0; x < mask.dims[0]; ++x) {
                if (!row[x]) continue;
                box.lo = {std::min(box.lo[0], x), std::min(box.lo[1], y), std::min(box.lo[2], z)};
                box.hi = {std::max(box.hi[0], x), std::max(box.hi[1], y), std::max(box.hi[2], z)};
            }
        }
    if (box.hi[0] < 0) return false;
    for (int a = 0; a < 3; ++a) {
        box.lo[a] = std::max<int64_t>(0, box.lo[a] - 1);
        box.hi[a] = std::min<int64_t>(mask.dims[a] - 1, box.hi[a] + 1);
    }
    return true;
}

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
    BorderedGrid grid = borderedCopy(mask, connectivity, wholeMask(mask));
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
    // Background outside the set voxels' grown bounding box reaches the border trivially, so only the box is
    // flooded, from its faces: each face voxel lies on the volume border or outside the set voxels' box.
    Box box;
    if (!grownBoundingBox(mask, box)) return 0;
    BorderedGrid grid = borderedCopy(mask, Connectivity::Six, box);
    std::vector<uint32_t> queue;
    auto seedFrom = [&](int64_t x, int64_t y, int64_t z) {
        const size_t i = grid.index(x, y, z);
        if (grid.data[i] == kBackground) floodComponent(grid, i, kBackground, kOutside, queue, &progress);
    };
    for (int64_t z = box.lo[2]; z <= box.hi[2]; ++z) {
        progress.report("cavities", 0.9 * static_cast<double>(z - box.lo[2]) / static_cast<double>(box.hi[2] - box.lo[2] + 1));
        const bool z_face = z == box.lo[2] || z == box.hi[2];
        for (int64_t y = box.lo[1]; y <= box.hi[1]; ++y) {
            if (z_face || y == box.lo[1] || y == box.hi[1]) {
                for (int64_t x = box.lo[0]; x <= box.hi[0]; ++x) seedFrom(x, y, z);
            } else {
                seedFrom(box.lo[0], y, z);
                seedFrom(box.hi[0], y, z);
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
