#include "core/segmentation/speckle_filter.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <thread>
#include <utility>
#include <vector>

#include "core/parallel_for.h"

namespace fp {
namespace {

constexpr std::string_view kStage = "filter";

// ---- work split: rows (or slices) dealt to all cores in chunks small enough to report every ~100 ms ----

/// Calls body(begin, end) over [0, count) on all cores, in chunks of about budget / item_cost items, reporting
/// progress from `from` to `to` of the stage between chunks (so cancellation is seen between chunks).
template <typename Body>
void forEachChunk(int64_t count, double item_cost, double budget, const Progress& progress, double from, double to,
                  Body&& body)
{
    const int64_t threads = std::max<int64_t>(1, std::thread::hardware_concurrency());
    const auto wanted = static_cast<int64_t>(budget / std::max(1.0, item_cost));
    const int64_t chunk = std::clamp<int64_t>(wanted, threads, std::max<int64_t>(threads, count));
    for (int64_t begin = 0; begin < count; begin += chunk) {
        progress.report(kStage, from + (to - from) * static_cast<double>(begin) / static_cast<double>(count));
        const int64_t end = std::min(count, begin + chunk);
        parallelFor(end - begin, [&](int64_t b, int64_t e) { body(begin + b, begin + e); }, 1);
    }
}

// ---- median 3³: a forgetful-selection network over 16 voxels at once; 5³: a running histogram ----

// Sixteen voxels side by side along x; min and max are one instruction each (pminub / pmaxub, umin / umax).
using Lanes = uint8_t __attribute__((vector_size(16)));
constexpr int64_t kLanes = 16;

inline Lanes loadLanes(const uint8_t* p)
{
    Lanes v;
    std::memcpy(&v, p, sizeof v);
    return v;
}

inline void sort2(Lanes& a, Lanes& b)
{
    const Lanes lo = a < b ? a : b;
    b = a < b ? b : a;
    a = lo;
}

/// Moves the minimum of v[Lo, Hi) to v[Lo] and the maximum to v[Hi − 1], keeping the other values.
template <int Lo, int Hi>
inline void minMaxToEnds(Lanes* v)
{
    [&]<int... I>(std::integer_sequence<int, I...>) {
        (sort2(v[Lo], v[Lo + 1 + I]), ...);
    }(std::make_integer_sequence<int, Hi - Lo - 1>{});
    [&]<int... I>(std::integer_sequence<int, I...>) {
        (sort2(v[Lo + 1 + I], v[Hi - 1]), ...);
    }(std::make_integer_sequence<int, Hi - Lo - 2>{});
}

/// Forgetful selection: of any N/2 + 2 values the smallest and the largest cannot be the median of all N, so
/// both are dropped and the next value joins; the last one left is the median. v[Lo, Hi) is the working set.
template <int N, int Lo = 0, int Hi = N / 2 + 2, int Next = N / 2 + 2>
inline Lanes forgetfulMedian(Lanes* v)
{
    minMaxToEnds<Lo, Hi>(v);
    if constexpr (Next == N) {
        return v[Lo + 1];
    } else {
        v[Hi - 1] = v[Next];
        return forgetfulMedian<N, Lo + 1, Hi, Next + 1>(v);
    }
}

/// The volume with R replicated voxels on every side, and kLanes more at the end of each row so that every
/// sixteen-voxel load stays inside it.
struct PaddedVolume {
    int64_t nx = 0, ny = 0, nz = 0;  ///< padded dimensions
    std::vector<uint8_t> voxels;
    const uint8_t* row(int64_t y, int64_t z) const { return voxels.data() + (z * ny + y) * nx; }
};

PaddedVolume padVolume(const Volume& volume, int64_t r, const Progress& progress)
{
    const auto [sx, sy, sz] = volume.dims;
    PaddedVolume p{sx + 2 * r + kLanes, sy + 2 * r, sz + 2 * r, {}};
    p.voxels.resize(static_cast<size_t>(p.nx * p.ny * p.nz));
    forEachChunk(p.ny * p.nz, static_cast<double>(p.nx), 1 << 23, progress, 0.0, 0.05, [&](int64_t b, int64_t e) {
        for (int64_t row = b; row < e; ++row) {
            const int64_t y = std::clamp<int64_t>(row % p.ny - r, 0, sy - 1);
            const int64_t z = std::clamp<int64_t>(row / p.ny - r, 0, sz - 1);
            const uint8_t* source = volume.voxels.data() + volume.index(0, y, z);
            uint8_t* target = p.voxels.data() + row * p.nx;
            std::memset(target, source[0], static_cast<size_t>(r));
            std::memcpy(target + r, source, static_cast<size_t>(sx));
            std::memset(target + r + sx, source[sx - 1], static_cast<size_t>(p.nx - r - sx));
        }
    });
    return p;
}

/// Output rows [b, e) (row = z·ny + y) of the 3³ median, sixteen voxels per network pass.
void medianRows(const PaddedVolume& p, const std::array<int64_t, 3>& dims, uint8_t* out, int64_t b, int64_t e)
{
    constexpr int kSide = 3;
    constexpr int kCount = kSide * kSide * kSide;
    const int64_t nx = dims[0];
    for (int64_t row = b; row < e; ++row) {
        const int64_t y = row % dims[1];
        const int64_t z = row / dims[1];
        const uint8_t* rows[kSide * kSide];
        for (int dz = 0; dz < kSide; ++dz)
            for (int dy = 0; dy < kSide; ++dy) rows[dz * kSide + dy] = p.row(y + dy, z + dz);
        uint8_t* target = out + row * nx;
        for (int64_t x = 0; x < nx; x += kLanes) {
            Lanes v[kCount];
#pragma GCC unroll 9
            for (int n = 0; n < kSide * kSide; ++n)
#pragma GCC unroll 3
                for (int dx = 0; dx < kSide; ++dx) v[n * kSide + dx] = loadLanes(rows[n] + x + dx);
            const Lanes median = forgetfulMedian<kCount>(v);
            std::memcpy(target + x, &median, static_cast<size_t>(std::min(kLanes, nx - x)));
        }
    }
}

/// Output rows [b, e) of the 5³ median by a running histogram along x (Huang's method in 3-D): each step drops
/// the 25 values of the column plane leaving the window and adds the 25 entering it, then moves the median
/// value until exactly `rank` values lie below it. Cheaper than a 125-input network.
void median5Rows(const PaddedVolume& p, const std::array<int64_t, 3>& dims, uint8_t* out, int64_t b, int64_t e)
{
    constexpr int kSide = 5;
    constexpr int kPlane = kSide * kSide;
    constexpr int64_t kRank = kPlane * kSide / 2;  // 62 values below the median of 125
    const int64_t nx = dims[0];
    for (int64_t row = b; row < e; ++row) {
        const int64_t y = row % dims[1];
        const int64_t z = row / dims[1];
        const uint8_t* rows[kPlane];
        for (int dz = 0; dz < kSide; ++dz)
            for (int dy = 0; dy < kSide; ++dy) rows[dz * kSide + dy] = p.row(y + dy, z + dz);
        std::array<int32_t, 256> histogram{};
        for (const uint8_t* r : rows)
            for (int dx = 0; dx < kSide; ++dx) ++histogram[r[dx]];
        int median = 0;
        int64_t below = 0;
        while (below + histogram[median] <= kRank) below += histogram[median++];
        uint8_t* target = out + row * nx;
        target[0] = static_cast<uint8_t>(median);
        for (int64_t x = 1; x < nx; ++x) {
            for (const uint8_t* r : rows) {
                const int leaving = r[x - 1];
                const int entering = r[x + kSide - 1];
                --histogram[leaving];
                ++histogram[entering];
                below += static_cast<int64_t>(entering < median) - static_cast<int64_t>(leaving < median);
            }
            while (below > kRank) below -= histogram[--median];
            while (below + histogram[median] <= kRank) below += histogram[median++];
            target[x] = static_cast<uint8_t>(median);
        }
    }
}

// ---- Gaussian: three 1-D passes (x and y per slice, then z), float in between ----

/// Normalised weights exp(−i² / 2σ²) for i = −r..r, r = ⌈3σ⌉ (at most max_radius).
std::vector<float> gaussianKernel(double sigma_voxels, int64_t max_radius)
{
    const auto r = static_cast<int64_t>(std::min<double>(std::ceil(3.0 * sigma_voxels), static_cast<double>(max_radius)));
    std::vector<double> weights(static_cast<size_t>(2 * r + 1));
    double sum = 0.0;
    for (int64_t i = -r; i <= r; ++i) {
        const double w = std::exp(-static_cast<double>(i * i) / (2.0 * sigma_voxels * sigma_voxels));
        weights[static_cast<size_t>(i + r)] = w;
        sum += w;
    }
    std::vector<float> kernel(weights.size());
    for (size_t n = 0; n < kernel.size(); ++n) kernel[n] = static_cast<float>(weights[n] / sum);
    return kernel;
}

/// out[x] = Σ_t kernel[t] · rows[t][x] for x < n: one output row from 2r + 1 (clamped) input rows.
void convolveRows(const std::vector<float>& kernel, const float* const* rows, int64_t n, float* out)
{
    std::fill(out, out + n, 0.0f);
    for (size_t t = 0; t < kernel.size(); ++t) {
        const float w = kernel[t];
        const float* in = rows[t];
        for (int64_t x = 0; x < n; ++x) out[x] += w * in[x];
    }
}

/// The x and y passes over slices [b, e), into blurred (float, same layout as the volume).
void gaussianSlicesXY(const Volume& volume, const std::vector<float>& kx, const std::vector<float>& ky,
                      float* blurred, int64_t b, int64_t e)
{
    const auto [nx, ny, nz] = volume.dims;
    const auto rx = static_cast<int64_t>(kx.size() / 2);
    const auto ry = static_cast<int64_t>(ky.size() / 2);
    std::vector<float> padded(static_cast<size_t>(nx + 2 * rx));
    std::vector<float> across(static_cast<size_t>(nx * ny));  // the x pass of one slice
    std::vector<const float*> rows(std::max(kx.size(), ky.size()));
    for (int64_t z = b; z < e; ++z) {
        for (int64_t y = 0; y < ny; ++y) {
            const uint8_t* source = volume.voxels.data() + volume.index(0, y, z);
            for (int64_t x = -rx; x < nx + rx; ++x) padded[x + rx] = source[std::clamp<int64_t>(x, 0, nx - 1)];
            for (size_t t = 0; t < kx.size(); ++t) rows[t] = padded.data() + t;
            convolveRows(kx, rows.data(), nx, across.data() + y * nx);
        }
        for (int64_t y = 0; y < ny; ++y) {
            for (int64_t t = 0; t < std::ssize(ky); ++t)
                rows[t] = across.data() + std::clamp<int64_t>(y + t - ry, 0, ny - 1) * nx;
            convolveRows(ky, rows.data(), nx, blurred + (z * ny + y) * nx);
        }
    }
}

/// The z pass over output rows [b, e) (row = z·ny + y), rounded into out.
void gaussianRowsZ(const std::array<int64_t, 3>& dims, const std::vector<float>& kz, const float* blurred,
                   uint8_t* out, int64_t b, int64_t e)
{
    const auto [nx, ny, nz] = dims;
    const auto rz = static_cast<int64_t>(kz.size() / 2);
    std::vector<const float*> rows(kz.size());
    std::vector<float> sum(static_cast<size_t>(nx));
    for (int64_t row = b; row < e; ++row) {
        const int64_t y = row % ny;
        const int64_t z = row / ny;
        for (int64_t t = 0; t < std::ssize(kz); ++t)
            rows[t] = blurred + (std::clamp<int64_t>(z + t - rz, 0, nz - 1) * ny + y) * nx;
        convolveRows(kz, rows.data(), nx, sum.data());
        uint8_t* target = out + row * nx;
        for (int64_t x = 0; x < nx; ++x) target[x] = static_cast<uint8_t>(std::clamp(sum[x], 0.0f, 255.0f) + 0.5f);
    }
}

Volume sameGeometry(const Volume& volume)
{
    Volume out;
    out.dims = volume.dims;
    out.spacing = volume.spacing;
    out.origin = volume.origin;
    out.direction = volume.direction;
    out.mapping = volume.mapping;
    out.frames = volume.frames;
    out.voxels.resize(volume.voxels.size());
    return out;
}

}  // namespace

std::string speckleFilterName(const SpeckleFilter& filter)
{
    switch (filter.kind) {
    case SpeckleFilterKind::None: return "none";
    case SpeckleFilterKind::Median3: return "median3";
    case SpeckleFilterKind::Median5: return "median5";
    case SpeckleFilterKind::Gaussian: {
        char text[48];
        std::snprintf(text, sizeof text, "gaussian:%g", filter.sigma_mm);
        return text;
    }
    }
    return "none";
}

std::optional<SpeckleFilter> parseSpeckleFilter(std::string_view text)
{
    if (text == "none") return SpeckleFilter{};
    if (text == "median3") return SpeckleFilter{SpeckleFilterKind::Median3};
    if (text == "median5") return SpeckleFilter{SpeckleFilterKind::Median5};
    constexpr std::string_view kGaussian = "gaussian:";
    if (!text.starts_with(kGaussian)) return std::nullopt;
    const std::string number(text.substr(kGaussian.size()));
    size_t used = 0;
    double sigma = 0.0;
    try {
        sigma = std::stod(number, &used);
    } catch (const std::exception&) {
        return std::nullopt;
    }
    if (used != number.size() || !(sigma > 0.0 && sigma <= kMaxGaussianSigmaMm)) return std::nullopt;
    return SpeckleFilter{SpeckleFilterKind::Gaussian, sigma};
}

Volume medianFilter(const Volume& volume, int radius, const Progress& progress)
{
    assert(radius == 1 || radius == 2);
    assert(std::ssize(volume.voxels) == volume.voxelCount());
    progress.report(kStage, 0.0);
    Volume out = sameGeometry(volume);
    if (volume.voxels.empty()) return out;
    const PaddedVolume padded = padVolume(volume, radius, progress);
    const auto nx = static_cast<double>(volume.dims[0]);
    const int64_t rows = volume.dims[1] * volume.dims[2];
    if (radius == 1)
        forEachChunk(rows, nx, 1 << 21, progress, 0.05, 1.0,
                     [&](int64_t b, int64_t e) { medianRows(padded, volume.dims, out.voxels.data(), b, e); });
    else
        forEachChunk(rows, nx, 1 << 19, progress, 0.05, 1.0,
                     [&](int64_t b, int64_t e) { median5Rows(padded, volume.dims, out.voxels.data(), b, e); });
    progress.report(kStage, 1.0);
    return out;
}

Volume gaussianFilter(const Volume& volume, double sigma_mm, const Progress& progress)
{
    assert(sigma_mm > 0.0 && std::isfinite(sigma_mm));
    assert(std::ssize(volume.voxels) == volume.voxelCount());
    progress.report(kStage, 0.0);
    Volume out = sameGeometry(volume);
    if (volume.voxels.empty()) return out;
    std::array<std::vector<float>, 3> kernels;
    for (int a = 0; a < 3; ++a)
        kernels[a] = gaussianKernel(sigma_mm / volume.spacing[a], std::max<int64_t>(volume.dims[a] - 1, 0));
    const auto [nx, ny, nz] = volume.dims;
    std::vector<float> blurred(volume.voxels.size());
    const double slice_cost = static_cast<double>(nx * ny) * static_cast<double>(kernels[0].size() + kernels[1].size() + 2);
    forEachChunk(nz, slice_cost, 1 << 24, progress, 0.0, 0.6, [&](int64_t b, int64_t e) {
        gaussianSlicesXY(volume, kernels[0], kernels[1], blurred.data(), b, e);
    });
    const double row_cost = static_cast<double>(nx) * static_cast<double>(kernels[2].size() + 2);
    forEachChunk(ny * nz, row_cost, 1 << 24, progress, 0.6, 1.0, [&](int64_t b, int64_t e) {
        gaussianRowsZ(volume.dims, kernels[2], blurred.data(), out.voxels.data(), b, e);
    });
    progress.report(kStage, 1.0);
    return out;
}

Volume applySpeckleFilter(const Volume& volume, const SpeckleFilter& filter, const Progress& progress)
{
    switch (filter.kind) {
    case SpeckleFilterKind::Median3: return medianFilter(volume, 1, progress);
    case SpeckleFilterKind::Median5: return medianFilter(volume, 2, progress);
    case SpeckleFilterKind::Gaussian: return gaussianFilter(volume, filter.sigma_mm, progress);
    case SpeckleFilterKind::None: break;
    }
    return volume;
}

}  // namespace fp
