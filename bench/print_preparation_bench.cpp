// Print preparation on the phantom's smoothed print mesh: how live a cut-plane drag or a size change can be.
#include <benchmark/benchmark.h>

#include <map>

#include "core/mesh/plane_cut.h"
#include "core/mesh/print_preparation.h"
#include "core/mesh/thin_parts.h"
#include "core/pipeline.h"
#include "phantom/fetal_phantom.h"

namespace {

const fp::TriangleMesh& printMesh(int64_t size)
{
    static std::map<int64_t, fp::TriangleMesh> cache;
    auto it = cache.find(size);
    if (it == cache.end()) {
        const fp::Phantom phantom = fp::makeFetalPhantom({size, 1});
        fp::PipelineOptions options;
        options.threshold = phantom.suggested_threshold;
        it = cache.emplace(size, fp::buildPrintMesh(phantom.volume, options).mesh).first;
    }
    return it->second;
}

// The keepsake cut: the coronal plane behind the face, keeping the face side (several loops).
const fp::CutPlane kFacePlane{{75, 80, 60}, {0, -1, 0}};

void BM_PlaneCut(benchmark::State& state)
{
    const fp::TriangleMesh& mesh = printMesh(state.range(0));
    int64_t triangles = 0;
    for (auto _ : state) triangles = static_cast<int64_t>(fp::cutByPlane(mesh, kFacePlane).mesh.triangles.size());
    state.counters["triangles_in"] = static_cast<double>(mesh.triangles.size());
    state.counters["triangles_out"] = static_cast<double>(triangles);
}

void BM_ThinParts(benchmark::State& state)
{
    fp::TriangleMesh mesh = printMesh(state.range(0));
    fp::PrintOptions options;
    options.size_mm = 80.0;
    options.find_thin_parts = false;
    fp::preparePrint(mesh, options);
    size_t parts = 0;
    for (auto _ : state) parts = fp::findThinParts(mesh).size();
    state.counters["parts"] = static_cast<double>(parts);
}

// range(1): 1 = with the thin-part search, 0 = without (a live drag).
void BM_PreparePrint(benchmark::State& state)
{
    const fp::TriangleMesh& mesh = printMesh(state.range(0));
    fp::PrintOptions options;
    options.cut_plane = kFacePlane;
    options.size_mm = 80.0;
    options.find_thin_parts = state.range(1) != 0;
    for (auto _ : state) {
        state.PauseTiming();
        fp::TriangleMesh work = mesh;
        state.ResumeTiming();
        benchmark::DoNotOptimize(fp::preparePrint(work, options).summary.volume_cm3);
    }
}

}  // namespace

BENCHMARK(BM_PlaneCut)->Arg(128)->Arg(300)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ThinParts)->Arg(128)->Arg(300)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PreparePrint)->Args({300, 0})->Args({300, 1})->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
