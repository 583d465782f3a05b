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

// Depth-first fill from the seeds on the stack (already marked) through open, unmarked voxels.
// Returns how many voxels it took off the stack: the seeds plus every voxel it marked.
size_t fill(const std::vector<uint8_t>& open, const Dims& dims, std::vector<uint32_t>& stack,
          std::vector<uint8_t>& marked)
{
    const int64_t nx = dims[0], ny = dims[1], nz = dims[2];
    const int64_t plane = nx * ny;
    const auto visit = [&](int64_t index) {
        if (open[index] != 0 && marked[index] == 0) {
            marked[index] = 1;
            stack.push_back(static_cast<uint32_t>(index));
        }
    };
    size_t taken = 0;
    while (!stack.empty()) {
        ++taken;
        const int64_t index = stack.back();
        stack.pop_back();
        const int64_t x = index % nx, y = (index / nx) % ny, z = index / plane;
        if (x > 0) visit(index - 1);
        if (x + 1 < nx) visit(index + 1);
        if (y > 0) visit(index - nx);
        if (y + 1 < ny) visit(index + nx);
        if (z > 0) visit(index - plane);
        if (z + 1 < nz) visit(index + plane);
    }
    return taken;
}

}  // namespace

std::vector<uint8_t> floodFromBorder(const std::vector<uint8_t>& open, const Dims& dims)
{
    assert(open.size() == cellCount(dims) && open.size() < (size_t{1} << 32));
    std::vector<uint8_t> marked(open.size(), 0);
    std::vector<uint32_t> stack;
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
                    marked[index] = 1;
                    stack.push_back(static_cast<uint32_t>(index));
                    fill(open, dims, stack, marked);
                }
            }
    return marked;
}

std::vector<uint8_t> largestComponent(const std::vector<uint8_t>& member, const Dims& dims)
{
    assert(member.size() == cellCount(dims) && member.size() < (size_t{1} << 32));
    std::vector<uint8_t> marked(member.size(), 0);
    std::vector<uint32_t> stack;
    size_t best_seed = member.size();
    size_t best_size = 0;
    for (size_t i = 0; i < member.size(); ++i) {
        if (member[i] == 0 || marked[i] != 0) continue;
        marked[i] = 1;
        stack.push_back(static_cast<uint32_t>(i));
        const size_t size = fill(member, dims, stack, marked);
        if (size > best_size) {
            best_size = size;
            best_seed = i;
        }
    }
    std::fill(marked.begin(), marked.end(), 0);
    if (best_seed < member.size()) {
        marked[best_seed] = 1;
        stack.push_back(static_cast<uint32_t>(best_seed));
        fill(member, dims, stack, marked);
    }
    return marked;
}

}  // namespace fp::phantom
