#pragma once
// A 0/1 voxel mask on a volume's grid: what segmentation produces and surface extraction consumes.
#include <array>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <vector>

#include "core/huge_page_allocator.h"
#include "core/parallel_for.h"

namespace fp {

struct BinaryMask {
    std::array<int64_t, 3> dims{0, 0, 0};
    LargeVector<uint8_t> data;  ///< 0 or 1, x fastest, dims[0] * dims[1] * dims[2] values

    BinaryMask() = default;
    /// All 0. Zeroed on all cores, slab by slab: the 300³ phantom's 27 MB mask took 11–40 ms in one pass.
    explicit BinaryMask(std::array<int64_t, 3> d) : dims(d), data(static_cast<size_t>(d[0] * d[1] * d[2]))
    {
        uint8_t* bytes = data.data();
        parallelFor(static_cast<int64_t>(data.size()), [bytes](int64_t first, int64_t last) {
            std::memset(bytes + first, 0, static_cast<size_t>(last - first));
        }, int64_t{1} << 20);
    }
    int64_t voxelCount() const { return dims[0] * dims[1] * dims[2]; }
    size_t index(int64_t x, int64_t y, int64_t z) const
    {
        return static_cast<size_t>((z * dims[1] + y) * dims[0] + x);
    }
    uint8_t at(int64_t x, int64_t y, int64_t z) const { return data[index(x, y, z)]; }
    void set(int64_t x, int64_t y, int64_t z, uint8_t v) { data[index(x, y, z)] = v; }
    int64_t countSet() const;
};

inline int64_t BinaryMask::countSet() const
{
    int64_t n = 0;
    for (uint8_t v : data) n += v;
    return n;
}

}  // namespace fp
