#include "phantom/phantom_grid.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <utility>

namespace fp::phantom {

uint64_t mix64(uint64_t x)
{
    x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
    x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
    return x ^ (x >> 31);
}

uint64_t Rng::next()
{
    m_state += 0x9e3779b97f4a7c15ULL;
    return mix64(m_state);
}

double Rng::uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }

void blurAxis(std::vector<float>& values, const Dims& dims, int axis)
{
    assert(values.size() == cellCount(dims) && axis >= 0 && axis < 3);
    const size_t n = static_cast<size_t>(dims[axis]);
    if (n < 2) return;
    if (axis == 0) {
        for (size_t row = 0; row < values.size(); row += n) {
            float* line = values.data() + row;
            float previous = line[0];
            for (size_t i = 0; i < n; ++i) {
                const float here = line[i];
                const float next = i + 1 < n ? line[i + 1] : here;
                line[i] = 0.25f * (previous + 2.0f * here + next);
                previous = here;
            }
        }
        return;
    }
    // Lines of `inner` contiguous values, n of them per block; keep the previous line's original values.
    const size_t inner = axis == 1 ? static_cast<size_t>(dims[0]) : static_cast<size_t>(dims[0] * dims[1]);
    std::vector<float> previous(inner), here(inner);
    for (size_t block = 0; block < values.size(); block += n * inner) {
        float* first = values.data() + block;
        std::copy(first, first + inner, previous.begin());
        for (size_t i = 0; i < n; ++i) {
            float* line = first + i * inner;
            const float* next = i + 1 < n ? line + inner : line;
            std::copy(line, line + inner, here.begin());
            if (next == line) next = here.data();
            for (size_t j = 0; j < inner; ++j) line[j] = 0.25f * (previous[j] + 2.0f * here[j] + next[j]);
            std::swap(previous, here);
        }
    }
}

std::vector<float> correlatedNoise(const Dims& dims, uint64_t seed)
{
    std::vector<float> noise(cellCount(dims));
    const uint64_t key = mix64(seed ^ 0x5eed5eed5eed5eedULL);
    for (size_t i = 0; i < noise.size(); ++i)
        noise[i] = static_cast<float>(mix64(key + i) >> 40) * 0x1.0p-23f - 1.0f;  // uniform in [-1, 1)
    for (int axis : {0, 0, 2, 2, 1}) blurAxis(noise, dims, axis);
    // Variance of uniform(-1, 1) is 1/3; each [1 2 1]/4 pass scales it by 6/16, two passes by 70/256.
    const double variance = (1.0 / 3.0) * (70.0 / 256.0) * (70.0 / 256.0) * (6.0 / 16.0);
    const float gain = static_cast<float>(1.0 / std::sqrt(variance));
    for (float& v : noise) v *= gain;
    return noise;
}

namespace {

struct Seed {
    int64_t x, y, z;
};

// Scanline flood fill from the seeds through open, unmarked voxels: each popped seed grows into a run along
// x, and the runs' neighbours in the four adjacent rows become seeds. Returns how many voxels it marked.
size_t fill(const std::vector<uint8_t>& open, const Dims& dims, std::vector<Seed>& stack, std::vector<uint8_t>& marked)
{
    const int64_t nx = dims[0], ny = dims[1], nz = dims[2];
    const auto free = [&](int64_t i) { return open[i] != 0 && marked[i] == 0; };
    size_t count = 0;
    while (!stack.empty()) {
        const Seed seed = stack.back();
        stack.pop_back();
        const int64_t row = (seed.z * ny + seed.y) * nx;
        if (!free(row + seed.x)) continue;
        int64_t lo = seed.x, hi = seed.x;
        while (lo > 0 && free(row + lo - 1)) --lo;
        while (hi + 1 < nx && free(row + hi + 1)) ++hi;
        std::fill(marked.begin() + row + lo, marked.begin() + row + hi + 1, uint8_t{1});
        count += static_cast<size_t>(hi - lo + 1);
        const Seed neighbours[4] = {{0, seed.y - 1, seed.z}, {0, seed.y + 1, seed.z}, {0, seed.y, seed.z - 1},
                                    {0, seed.y, seed.z + 1}};
        for (const Seed& n : neighbours) {
            if (n.y < 0 || n.y >= ny || n.z < 0 || n.z >= nz) continue;
            const int64_t next_row = (n.z * ny + n.y) * nx;
            bool in_run = false;
            for (int64_t x = lo; x <= hi; ++x) {
                const bool here = free(next_row + x);
                if (here && !in_run) stack.push_back({x, n.y, n.z});
                in_run = here;
            }
        }
    }
    return count;
}

}  // namespace

std::vector<uint8_t> floodFromBorder(const std::vector<uint8_t>& open, const Dims& dims)
{
    assert(open.size() == cellCount(dims));
    std::vector<uint8_t> marked(open.size(), 0);
    std::vector<Seed> stack;
    const int64_t nx = dims[0], ny = dims[1], nz = dims[2];
    for (int64_t z = 0; z < nz; ++z)
        for (int64_t y = 0; y < ny; ++y)
            for (int64_t x = 0; x < nx; ++x) {
                const bool border = x == 0 || y == 0 || z == 0 || x == nx - 1 || y == ny - 1 || z == nz - 1;
                if (!border) {
                    x = nx - 2;  // jump to the last column of this row
                    continue;
                }
                const size_t index = static_cast<size_t>((z * ny + y) * nx + x);
                if (open[index] != 0 && marked[index] == 0) {
                    stack.push_back({x, y, z});
                    fill(open, dims, stack, marked);
                }
            }
    return marked;
}

std::vector<uint8_t> largestComponent(const std::vector<uint8_t>& member, const Dims& dims)
{
    assert(member.size() == cellCount(dims));
    std::vector<uint8_t> marked(member.size(), 0);
    std::vector<Seed> stack;
    const auto seedAt = [&](size_t i) {
        const auto index = static_cast<int64_t>(i);
        return Seed{index % dims[0], (index / dims[0]) % dims[1], index / (dims[0] * dims[1])};
    };
    size_t best_seed = member.size();
    size_t best_size = 0;
    for (size_t i = 0; i < member.size(); ++i) {
        if (member[i] == 0 || marked[i] != 0) continue;
        stack.push_back(seedAt(i));
        const size_t size = fill(member, dims, stack, marked);
        if (size > best_size) {
            best_size = size;
            best_seed = i;
        }
    }
    std::fill(marked.begin(), marked.end(), 0);
    if (best_seed < member.size()) {
        stack.push_back(seedAt(best_seed));
        fill(member, dims, stack, marked);
    }
    return marked;
}

}  // namespace fp::phantom
