#include "core/segmentation/threshold.h"

#include <algorithm>
#include <atomic>
#include <cstring>
#include <mutex>
#include <utility>

#include "core/parallel_for.h"

namespace fp {

Histogram computeHistogram(const Volume& volume)
{
    Histogram histogram{};
    std::mutex merge;
    parallelFor(static_cast<int64_t>(volume.voxels.size()), [&](int64_t begin, int64_t end) {
        // Eight sub-histograms, each fed one byte of an 8-byte load, so runs of equal voxels (a scan's background)
        // do not serialise on one counter; 32-bit counts, added to the total every 2^30 voxels.
        constexpr int64_t kFlush = int64_t{1} << 30;
        std::array<std::array<uint32_t, 256>, 8> local{};
        const uint8_t* v = volume.voxels.data();
        Histogram part{};
        for (int64_t chunk = begin; chunk < end; chunk += kFlush) {
            const int64_t chunk_end = std::min(end, chunk + kFlush);
            int64_t i = chunk;
            for (; i + 8 <= chunk_end; i += 8) {
                uint64_t word = 0;
                std::memcpy(&word, v + i, sizeof word);
                for (int k = 0; k < 8; ++k) ++local[static_cast<size_t>(k)][(word >> (8 * k)) & 0xFF];
            }
            for (; i < chunk_end; ++i) ++local[0][v[i]];
            for (int b = 0; b < 256; ++b)
                for (auto& sub : local) part[static_cast<size_t>(b)] += std::exchange(sub[static_cast<size_t>(b)], 0);
        }
        const std::lock_guard lock(merge);
        for (int b = 0; b < 256; ++b) histogram[static_cast<size_t>(b)] += part[static_cast<size_t>(b)];
    }, int64_t{1} << 20);
    return histogram;
}

std::pair<int, int> intensityRange(const Volume& volume)
{
    // A histogram takes ~15 ms of CPU on the 300³ phantom (a count per voxel); the range is a min and a max, in
    // 64 KiB steps that the compiler vectorises, and most scans hold both 0 and 255 near their start.
    constexpr int64_t kStep = int64_t{1} << 16;
    std::atomic<bool> both{false};
    std::mutex merge;
    int darkest = 255, brightest = 0;
    const uint8_t* v = volume.voxels.data();
    parallelForPieces(static_cast<int64_t>(volume.voxels.size()), [&](int64_t begin, int64_t end) {
        uint8_t low = 255, high = 0;
        for (int64_t step = begin; step < end && !both.load(std::memory_order_relaxed); step += kStep) {
            for (int64_t i = step; i < std::min(end, step + kStep); ++i) {
                low = std::min(low, v[i]);
                high = std::max(high, v[i]);
            }
            if (low == 0 && high == 255) both.store(true, std::memory_order_relaxed);
        }
        const std::lock_guard lock(merge);
        darkest = std::min<int>(darkest, low);
        brightest = std::max<int>(brightest, high);
    }, int64_t{1} << 20);
    return {darkest, brightest};
}

uint8_t suggestThreshold(const Histogram& histogram)
{
    double total = 0.0;
    double weighted_total = 0.0;
    for (int i = 1; i < 256; ++i) {
        total += static_cast<double>(histogram[i]);
        weighted_total += static_cast<double>(i) * static_cast<double>(histogram[i]);
    }
    if (total <= 0.0) return 128;
    // Maximise the between-class variance w0 * w1 * (m0 - m1)^2 over splits "below t" / "t and above".
    double below_count = 0.0;
    double below_weighted = 0.0;
    double best_variance = -1.0;
    int best_t = 128;
    for (int t = 2; t < 256; ++t) {
        below_count += static_cast<double>(histogram[t - 1]);
        below_weighted += static_cast<double>(t - 1) * static_cast<double>(histogram[t - 1]);
        const double above_count = total - below_count;
        if (below_count <= 0.0 || above_count <= 0.0) continue;
        const double mean_below = below_weighted / below_count;
        const double mean_above = (weighted_total - below_weighted) / above_count;
        const double variance = below_count * above_count * (mean_above - mean_below) * (mean_above - mean_below);
        if (variance > best_variance) {
            best_variance = variance;
            best_t = t;
        }
    }
    return static_cast<uint8_t>(best_t);
}

uint8_t histogramPercentile(const Histogram& histogram, double fraction)
{
    int64_t total = 0;
    for (int64_t c : histogram) total += c;
    if (total == 0) return 0;
    const double target = std::clamp(fraction, 0.0, 1.0) * static_cast<double>(total);
    int64_t cumulative = 0;
    for (int i = 0; i < 256; ++i) {
        cumulative += histogram[i];
        if (static_cast<double>(cumulative) >= target && cumulative > 0) return static_cast<uint8_t>(i);
    }
    return 255;
}

BinaryMask thresholdVolume(const Volume& volume, uint8_t threshold, const Progress& progress)
{
    progress.report("threshold", 0.0);
    BinaryMask mask(volume.dims);
    const auto slice = static_cast<size_t>(volume.dims[0] * volume.dims[1]);
    const uint8_t* voxels = volume.voxels.data();
    uint8_t* bits = mask.data.data();
    // By-value captures: a uint8_t store could alias a by-reference threshold and stop the vectoriser.
    parallelFor(volume.dims[2], [=, &progress](int64_t z_begin, int64_t z_end) {
        for (int64_t z = z_begin; z < z_end && !progress.cancelled(); ++z) {
            const uint8_t* in = voxels + static_cast<size_t>(z) * slice;
            uint8_t* out = bits + static_cast<size_t>(z) * slice;
            for (size_t i = 0; i < slice; ++i) out[i] = in[i] >= threshold ? 1 : 0;
        }
    }, 8);
    progress.report("threshold", 1.0);
    return mask;
}

}  // namespace fp
