// Speckle filters on a 300³ uint8 volume of speckle-like noise over a smooth scene (target: median 3³ ≤ 0.3 s on
// 2 cores), and the 3³ median network against a per-voxel nth_element on a 96³ volume in the same run.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>

#include "core/segmentation/speckle_filter.h"

namespace {

fp::Volume speckledScene(int64_t n)
{
    fp::Volume volume;
    volume.dims = {n, n, n};
    volume.spacing = {0.5, 0.5, 0.5};
    volume.voxels.resize(static_cast<size_t>(n * n * n));
    std::mt19937 random(42);
    std::gamma_distribution<double> speckle(4.0, 0.25);  // mean 1, like fully developed speckle intensity
    const double c = static_cast<double>(n) / 2.0;
    for (int64_t z = 0; z < n; ++z)
        for (int64_t y = 0; y < n; ++y)
            for (int64_t x = 0; x < n; ++x) {
                const double r = std::hypot(x - c, y - c, z - c) / c;
                const double tissue = r < 0.6 ? 150.0 : 30.0;
                volume.voxels[volume.index(x, y, z)] =
                    static_cast<uint8_t>(std::clamp(tissue * speckle(random), 0.0, 255.0));
            }
    return volume;
}

const fp::Volume& volumeOfSide(int64_t n)
{
    static const fp::Volume big = speckledScene(300);
    static const fp::Volume small = speckledScene(96);
    return n == 300 ? big : small;
}

void label(benchmark::State& state, const fp::Volume& volume)
{
    state.SetLabel(std::to_string(volume.dims[0]) + "^3");
    state.counters["Mvoxels/s"] = benchmark::Counter(static_cast<double>(volume.voxelCount()) * 1e-6,
                                                     benchmark::Counter::kIsIterationInvariantRate);
}

void BM_SpeckleFilter(benchmark::State& state, const char* filter_name)
{
    const fp::Volume& volume = volumeOfSide(state.range(0));
    const fp::SpeckleFilter filter = *fp::parseSpeckleFilter(filter_name);
    for (auto _ : state) {
        fp::Volume out = fp::applySpeckleFilter(volume, filter);
        benchmark::DoNotOptimize(out.voxels.data());
    }
    label(state, volume);
}

// The obvious way, for comparison: gather the 27 neighbours (edges clamped) and nth_element, one thread.
void BM_Median3NthElement(benchmark::State& state)
{
    const fp::Volume& volume = volumeOfSide(state.range(0));
    const auto [nx, ny, nz] = volume.dims;
    std::vector<uint8_t> out(volume.voxels.size());
    for (auto _ : state) {
        uint8_t window[27];
        for (int64_t z = 0; z < nz; ++z)
            for (int64_t y = 0; y < ny; ++y)
                for (int64_t x = 0; x < nx; ++x) {
                    int n = 0;
                    for (int64_t dz = -1; dz <= 1; ++dz)
                        for (int64_t dy = -1; dy <= 1; ++dy)
                            for (int64_t dx = -1; dx <= 1; ++dx)
                                window[n++] = volume.at(std::clamp<int64_t>(x + dx, 0, nx - 1),
                                                        std::clamp<int64_t>(y + dy, 0, ny - 1),
                                                        std::clamp<int64_t>(z + dz, 0, nz - 1));
                    std::nth_element(window, window + 13, window + 27);
                    out[volume.index(x, y, z)] = window[13];
                }
        benchmark::DoNotOptimize(out.data());
    }
    label(state, volume);
}

BENCHMARK_CAPTURE(BM_SpeckleFilter, median3, "median3")->Arg(96)->Arg(300)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_SpeckleFilter, median5, "median5")->Arg(300)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_SpeckleFilter, gaussian_1mm, "gaussian:1")->Arg(300)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Median3NthElement)->Arg(96)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
