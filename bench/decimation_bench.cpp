// Decimation of the smoothed 300³ phantom surface: own quadric edge collapse vs meshoptimizer's simplifier, to
// the CLI's --max-triangles 200000 and to the 50 MB STL default, at the 0.05 mm bound. Besides the time, each
// run reports the triangles reached and the Hausdorff distance to the input measured independently
// (tests/support/mesh_distance: sampled points, nearest triangle both ways). BM_DecimateDefault times the
// conversion's own case alone: `fetalprint-cli convert` at threshold 60 (1.26 M triangles) to the 50 MB default.
#include <benchmark/benchmark.h>

#include <map>
#include <string>
#include <utility>

#include "bench_memory.h"
#include "core/mesh/decimation.h"
#include "core/mesh/mesh_check.h"
#include "core/pipeline.h"
#include "phantom/fetal_phantom.h"
#include "support/mesh_distance.h"

namespace {

const fp::Phantom& phantom()
{
    static const fp::Phantom p = fp::makeFetalPhantom({300, 1});
    return p;
}

// The undecimated, smoothed surface at a threshold (0: the phantom's suggested one).
const fp::TriangleMesh& phantomSurface(int threshold = 0)
{
    static std::map<int, fp::TriangleMesh> cache;
    auto it = cache.find(threshold);
    if (it == cache.end()) {
        fp::PipelineOptions options;
        options.threshold = threshold > 0 ? threshold : phantom().suggested_threshold;
        options.max_triangles = 0;
        it = cache.emplace(threshold, fp::buildPrintMesh(phantom().volume, options).mesh).first;
    }
    return it->second;
}

// decimateMesh() on a copy of mesh, the copy made outside the timing: the pipeline moves its mesh in.
fp::TriangleMesh decimateCopy(benchmark::State& state, const fp::TriangleMesh& mesh,
                              const fp::DecimationOptions& options, fp::DecimationReport& report)
{
    state.PauseTiming();
    fp::TriangleMesh input = mesh;
    state.ResumeTiming();
    return fp::decimateMesh(std::move(input), options, report);
}

// range(0): 0 = quadric, 1 = meshoptimizer; range(1): target triangles.
void BM_Decimate(benchmark::State& state)
{
    const fp::TriangleMesh& mesh = phantomSurface();
    const fp::DecimationOptions options{state.range(1), fp::kDefaultDecimationErrorMm,
                                        state.range(0) == 0 ? fp::DecimationMethod::Quadric : fp::DecimationMethod::Meshoptimizer};
    fp::DecimationReport report;
    fp::TriangleMesh out;
    for (auto _ : state) {
        out = decimateCopy(state, mesh, options, report);
        benchmark::DoNotOptimize(out.triangles.data());
    }
    state.SetLabel(std::string(fp::decimationMethodName(options.method)) + (report.reason.empty() ? "" : ": " + report.reason));
    state.counters["input"] = static_cast<double>(mesh.triangles.size());
    state.counters["triangles"] = static_cast<double>(report.output_triangles);
    state.counters["estimate_mm"] = report.error_estimate;
    state.counters["hausdorff_mm"] = fp::test::hausdorffDistance(mesh, out, 1);
    state.counters["printable"] = fp::checkMesh(out).printable() ? 1 : 0;
}
BENCHMARK(BM_Decimate)
    ->ArgsProduct({{0, 1}, {200'000, fp::stlTrianglesForBytes(fp::kDefaultMaxStlBytes)}})
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->Iterations(1);

// range(0): target triangles; the CLI's default conversion of the 300³ phantom at threshold 60 (1.26 M).
void BM_DecimateDefault(benchmark::State& state)
{
    const fp::TriangleMesh& mesh = phantomSurface(60);
    const fp::DecimationOptions options{state.range(0), fp::kDefaultDecimationErrorMm, fp::DecimationMethod::Quadric};
    fp::DecimationReport report;
    fp::TriangleMesh out;
    // What decimation adds to the mesh it is given, once (the input copy made outside the measurement). It builds
    // the rings itself here (17.5 MB on this mesh); a conversion hands over smoothing's.
    fp::TriangleMesh input = mesh;
    state.counters["peak_extra_MB"] =
        fp::bench::peakExtraMegabytes([&] { out = fp::decimateMesh(std::move(input), options, report); });
    for (auto _ : state) {
        out = decimateCopy(state, mesh, options, report);
        benchmark::DoNotOptimize(out.triangles.data());
    }
    state.counters["input"] = static_cast<double>(mesh.triangles.size());
    state.counters["triangles"] = static_cast<double>(report.output_triangles);
    state.counters["estimate_mm"] = report.error_estimate;
    state.counters["hausdorff_mm"] = fp::test::hausdorffDistance(mesh, out, 1);
}
BENCHMARK(BM_DecimateDefault)
    ->Arg(fp::stlTrianglesForBytes(fp::kDefaultMaxStlBytes))
    ->Arg(200'000)
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
