#pragma once
// A 0/1 voxel mask on a volume's grid: what segmentation produces and surface extraction consumes.
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/huge_pages.h"

namespace fp {

struct BinaryMask {
    std::array<int64_t, 3> dims{0, 0, 0};
    std::vector<uint8_t> data;  ///< 0 or 1, x fastest, dims[0] * dims[1] * dims[2] values

    BinaryMask() = default;
    explicit BinaryMask(std::array<int64_t, 3> d) : dims(d)
    {
        resizeOnHugePages(data, static_cast<size_t>(d[0] * d[1] * d[2]));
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
