// Per-stage benchmarks of the core pipeline on the synthetic 300³ fetal phantom (and 128³ for scale).
#include <benchmark/benchmark.h>

#include <fcntl.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "core/segmentation/connected_components.h"
#include "core/segmentation/crop_mask.h"
#include "core/mesh/marching_tetrahedra.h"
#include "core/mesh/mesh_check.h"
#include "core/pipeline.h"
#include "core/mesh/smoothing.h"
#include "core/io/stl.h"
#include "core/segmentation/threshold.h"
#include "core/io/metaimage_writer.h"
#include "core/io/volume_reader.h"
#include "bench_memory.h"
#include "phantom/fetal_phantom.h"

namespace {

using fp::bench::peakExtraMegabytes;

const fp::Phantom& phantom(int64_t size)
{
    static std::map<int64_t, fp::Phantom> cache;
    auto it = cache.find(size);
    if (it == cache.end()) it = cache.emplace(size, fp::makeFetalPhantom({size, 1})).first;
    return it->second;
}

const fp::SegmentationResult& segmentation(int64_t size)
{
    static std::map<int64_t, fp::SegmentationResult> cache;
    auto it = cache.find(size);
    if (it == cache.end()) {
        fp::PipelineOptions options;
        options.threshold = phantom(size).suggested_threshold;
        it = cache.emplace(size, fp::segmentPrintMask(phantom(size).volume, options)).first;
    }
    return it->second;
}

const fp::TriangleMesh& surface(int64_t size)
{
    static std::map<int64_t, fp::TriangleMesh> cache;
    auto it = cache.find(size);
    if (it == cache.end()) {
        fp::TriangleMesh mesh = fp::extractMarchingTetrahedra(segmentation(size).mask);
        fp::transformToPhysical(mesh, phantom(size).volume);
        it = cache.emplace(size, std::move(mesh)).first;
    }
    return it->second;
}

// Reading the phantom from an uncompressed .mha (range(1) = 1: zlib-compressed), from the page cache.
void BM_ReadMetaImage(benchmark::State& state)
{
    const bool compress = state.range(1) != 0;
    const auto path = std::filesystem::temp_directory_path() /
                      ("fetalprint-bench-" + std::to_string(state.range(0)) + (compress ? "-zlib" : "-raw") + ".mha");
    fp::writeMetaImage(path, phantom(state.range(0)).volume, compress);
    for (auto _ : state) benchmark::DoNotOptimize(fp::readVolume(path).voxels.data());
    std::filesystem::remove(path);
}

void BM_Threshold(benchmark::State& state)
{
    const auto& p = phantom(state.range(0));
    for (auto _ : state) benchmark::DoNotOptimize(fp::thresholdVolume(p.volume, p.suggested_threshold).data.data());
}

// range(1): the threshold, 0 = the suggested one. 32 sits inside the fluid's speckle on the 300³ phantom and
// leaves ~10^5 components (the case where VTK's connectivity filter is 66 times slower than at a normal one).
void BM_Components(benchmark::State& state)
{
    const auto& p = phantom(state.range(0));
    const uint8_t threshold = state.range(1) == 0 ? p.suggested_threshold : static_cast<uint8_t>(state.range(1));
    const fp::BinaryMask mask = fp::thresholdVolume(p.volume, threshold);
    int64_t components = 0;
    for (auto _ : state) {
        state.PauseTiming();
        fp::BinaryMask work = mask;
        state.ResumeTiming();
        components = fp::keepLargestComponent(work, fp::Connectivity::Six).component_count;
    }
    state.counters["components"] = static_cast<double>(components);
}

void BM_FillCavities(benchmark::State& state)
{
    const auto& p = phantom(state.range(0));
    fp::BinaryMask mask = fp::thresholdVolume(p.volume, p.suggested_threshold);
    fp::keepLargestComponent(mask, fp::Connectivity::Six);
    for (auto _ : state) {
        state.PauseTiming();
        fp::BinaryMask work = mask;
        state.ResumeTiming();
        benchmark::DoNotOptimize(fp::fillCavities(work));
    }
}

// Threshold + largest component + cavity fill in one fused call (what segmentPrintMask() runs).
void BM_SegmentLargestComponent(benchmark::State& state)
{
    const auto& p = phantom(state.range(0));
    const uint8_t threshold = state.range(1) == 0 ? p.suggested_threshold : static_cast<uint8_t>(state.range(1));
    int64_t kept = 0;
    for (auto _ : state)
        kept = fp::segmentLargestComponent(p.volume, threshold, fp::Connectivity::Six, true).components.kept_voxels;
    state.counters["kept"] = static_cast<double>(kept);
}

void BM_MarchingTetrahedra(benchmark::State& state)
{
    const auto& mask = segmentation(state.range(0)).mask;
    size_t triangles = 0;
    for (auto _ : state) triangles = fp::extractMarchingTetrahedra(mask).triangles.size();
    state.counters["triangles"] = static_cast<double>(triangles);
}

void BM_Smoothing(benchmark::State& state)
{
    const auto method = static_cast<fp::SmoothingMethod>(state.range(1));
    const auto& mesh = surface(state.range(0));
    fp::SmoothingReport report;
    state.counters["peak_extra_MB"] = peakExtraMegabytes([&] {
        fp::TriangleMesh work = mesh;
        fp::smoothMesh(work, fp::defaultSmoothing(method));
    }) - 12.0 * static_cast<double>(mesh.vertices.size() + mesh.triangles.size()) / (1 << 20);
    for (auto _ : state) {
        state.PauseTiming();
        fp::TriangleMesh work = mesh;
        state.ResumeTiming();
        report = fp::smoothMesh(work, fp::defaultSmoothing(method));
    }
    state.counters["safety_rounds"] = report.safety_rounds;
    state.counters["restored"] = static_cast<double>(report.vertices_restored);
}

// The pipeline's mesh: the surface after Laplacian 40 (what check and export see).
const fp::TriangleMesh& smoothedSurface(int64_t size)
{
    static std::map<int64_t, fp::TriangleMesh> cache;
    auto it = cache.find(size);
    if (it == cache.end()) {
        fp::TriangleMesh mesh = surface(size);
        fp::smoothMesh(mesh, fp::defaultSmoothing(fp::SmoothingMethod::Laplacian));
        it = cache.emplace(size, std::move(mesh)).first;
    }
    return it->second;
}

void BM_MeshCheck(benchmark::State& state)
{
    const auto& mesh = smoothedSurface(state.range(0));
    state.counters["peak_extra_MB"] = peakExtraMegabytes([&] { benchmark::DoNotOptimize(fp::checkMesh(mesh).edge_count); });
    for (auto _ : state) benchmark::DoNotOptimize(fp::checkMesh(mesh).euler_characteristic);
}

// Write + fsync + read-back verification + rename of the STL; peak_extra_MB is the memory it adds at its peak.
void BM_ExportVerified(benchmark::State& state)
{
    const auto& mesh = smoothedSurface(state.range(0));
    const auto path = std::filesystem::temp_directory_path() / "fetalprint-bench.stl";
    state.counters["peak_extra_MB"] = peakExtraMegabytes([&] { fp::exportPrintableStl(path, mesh, "bench"); });
    for (auto _ : state) fp::exportPrintableStl(path, mesh, "bench");
    state.counters["MB"] = static_cast<double>(std::filesystem::file_size(path)) / 1e6;
    std::filesystem::remove(path);
}

// Serialisation and write() into the temporary file only: no fsync, no verification, never committed.
void BM_StlWrite(benchmark::State& state)
{
    const auto& mesh = smoothedSurface(state.range(0));
    const auto path = std::filesystem::temp_directory_path() / "fetalprint-bench-write.stl";
    for (auto _ : state) {
        fp::AtomicFile file(path);
        fp::writeStl(file, mesh, fp::stlHeader("bench"));
        std::fflush(file.stream());
    }
}

// The fsync of a freshly written file of the STL's size (AtomicFile::sync(), overlapped with the verify), alone.
void BM_FsyncOfTheStl(benchmark::State& state)
{
    const auto& mesh = smoothedSurface(state.range(0));
    const std::vector<char> bytes(84 + 50 * mesh.triangles.size(), 'x');
    const auto path = std::filesystem::temp_directory_path() / "fetalprint-bench-fsync.bin";
    for (auto _ : state) {
        state.PauseTiming();
        const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        if (fd < 0 || ::write(fd, bytes.data(), bytes.size()) != static_cast<ssize_t>(bytes.size())) {
            state.SkipWithError("cannot write the file");
            break;
        }
        state.ResumeTiming();
        ::fsync(fd);
        state.PauseTiming();
        ::close(fd);
        state.ResumeTiming();
    }
    std::filesystem::remove(path);
}

// The verification of a written STL as exportPrintableStl does it (read back, weld shortcut, check).
void BM_StlVerify(benchmark::State& state)
{
    const auto& mesh = smoothedSurface(state.range(0));
    const auto path = std::filesystem::temp_directory_path() / "fetalprint-bench-verify.stl";
    fp::writeStl(path, mesh, fp::stlHeader("bench"));
    for (auto _ : state) {
        std::vector<char> coincident;
        const bool same = fp::stlMatchesMesh(path, mesh) && fp::markCoincidentVertices(mesh.vertices, coincident) == 0;
        benchmark::DoNotOptimize(same ? fp::checkMesh(mesh).edge_count : 0);
    }
    std::filesystem::remove(path);
}

void BM_WholePipeline(benchmark::State& state)
{
    const auto& p = phantom(state.range(0));
    fp::PipelineOptions options;
    options.threshold = p.suggested_threshold;
    for (auto _ : state) benchmark::DoNotOptimize(fp::buildPrintMesh(p.volume, options).mesh.triangles.size());
}

constexpr auto kLaplacian = static_cast<int64_t>(fp::SmoothingMethod::Laplacian);
constexpr auto kTaubin = static_cast<int64_t>(fp::SmoothingMethod::Taubin);

// The live preview's crop step on the threshold mask: range(1) = 0 a crop box only, 1 the box and three scissors
// cuts (one along each axis, 64-point outlines), 2 the three cuts only. Applied again and again to one mask
// (the result is the same each time, and so is the work).
void BM_CropMask(benchmark::State& state)
{
    const int64_t n = state.range(0);
    const auto& p = phantom(n);
    fp::BinaryMask mask = fp::thresholdVolume(p.volume, p.suggested_threshold);
    std::optional<fp::CropBox> crop;
    if (state.range(1) != 2) crop = fp::CropBox{{n / 10, n / 8, n / 6}, {n - 1 - n / 10, n - 1 - n / 7, n - 1 - n / 5}};
    std::vector<fp::ScissorsCut> cuts;
    if (state.range(1) != 0) {
        for (int axis = 0; axis < 3; ++axis) {
            fp::ScissorsCut cut{axis, {}, axis != 1};
            for (int k = 0; k < 64; ++k) {  // a wobbly ring around a third of the plane
                const double t = 2.0 * 3.14159265358979 * k / 64.0;
                const double r = static_cast<double>(n) * (0.3 + 0.05 * std::sin(5.0 * t));
                cut.polygon.push_back({0.5 * n + r * std::cos(t), 0.45 * n + r * std::sin(t)});
            }
            cuts.push_back(std::move(cut));
        }
    }
    for (auto _ : state) benchmark::DoNotOptimize(fp::applyCropMask(mask, crop, cuts));
}

BENCHMARK(BM_ReadMetaImage)->Args({300, 0})->Args({300, 1})->MeasureProcessCPUTime()->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Threshold)->Arg(128)->Arg(300)->MeasureProcessCPUTime()->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Components)->Args({128, 0})->Args({300, 0})->Args({300, 32})->MeasureProcessCPUTime()->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_FillCavities)->Arg(300)->MeasureProcessCPUTime()->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SegmentLargestComponent)->Args({300, 0})->Args({300, 32})->MeasureProcessCPUTime()->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_MarchingTetrahedra)->Arg(128)->Arg(300)->MeasureProcessCPUTime()->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_CropMask)->Args({300, 0})->Args({300, 1})->Args({300, 2})->MeasureProcessCPUTime()->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Smoothing)->Args({300, kLaplacian})->Args({300, kTaubin})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_MeshCheck)->Arg(300)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ExportVerified)->Arg(300)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_StlWrite)->Arg(300)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_FsyncOfTheStl)->Arg(300)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_StlVerify)->Arg(300)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_WholePipeline)->Arg(128)->Arg(300)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
