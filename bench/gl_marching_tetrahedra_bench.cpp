// Surface extraction, CPU reference vs compute shader (readback included), on the 300³ and 128³ phantoms'
// printable masks (a blobby synthetic mask when the phantom is not built).
// --gl-context=osmesa|egl picks the headless context (default: osmesa when built, else egl); scripts/gpu_bench.sh
// passes egl to time a real GPU.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "core/mesh/marching_tetrahedra.h"
#include "gl/gl_functions.h"
#include "gl/gpu_marching_tetrahedra.h"
#ifdef FETALPRINT_HAVE_OSMESA
#include "gl/osmesa_context.h"
#endif
#ifdef FETALPRINT_HAVE_EGL
#include "gl/egl_context.h"
#endif
#ifdef FETALPRINT_HAVE_PHANTOM
#include "core/pipeline.h"
#include "phantom/fetal_phantom.h"
#else
#include "support/blobby_mask.h"
#endif

namespace {

std::string g_context_kind =
#ifdef FETALPRINT_HAVE_OSMESA
    "osmesa";
#else
    "egl";
#endif

const fp::BinaryMask& mask(int64_t size)
{
    static std::map<int64_t, fp::BinaryMask> cache;
    auto it = cache.find(size);
    if (it == cache.end()) {
#ifdef FETALPRINT_HAVE_PHANTOM
        const fp::Phantom phantom = fp::makeFetalPhantom({size, 1});
        fp::PipelineOptions options;
        options.threshold = phantom.suggested_threshold;
        it = cache.emplace(size, fp::segmentPrintMask(phantom.volume, options).mask).first;
#else
        it = cache.emplace(size, fp::test::blobbyMask(size)).first;
#endif
    }
    return it->second;
}

// The headless context and the extractor, made once; aborts the run when no 4.3 context can be made.
struct Gpu {
#ifdef FETALPRINT_HAVE_OSMESA
    std::unique_ptr<fp::OsMesaContext> osmesa;
#endif
#ifdef FETALPRINT_HAVE_EGL
    std::unique_ptr<fp::EglContext> egl;
#endif
    fp::GlFunctions gl;
    std::unique_ptr<fp::GpuMarchingTetrahedra> extractor;
    std::string description;
};

Gpu& gpu()
{
    static Gpu g = [] {
        Gpu made;
        fp::GlLoader loader;
#ifdef FETALPRINT_HAVE_OSMESA
        if (g_context_kind == "osmesa") {
            made.osmesa = std::make_unique<fp::OsMesaContext>();
            made.description = made.osmesa->description() + " via OSMesa";
            loader = fp::OsMesaContext::loader();
        }
#endif
#ifdef FETALPRINT_HAVE_EGL
        if (g_context_kind == "egl") {
            std::string why_not;
            made.egl = fp::EglContext::create(fp::EglContext::Renderer::Any, &why_not);
            if (!made.egl) {
                std::fprintf(stderr, "no EGL context: %s\n", why_not.c_str());
                std::exit(1);
            }
            made.description = made.egl->description();
            loader = fp::EglContext::loader();
        }
#endif
        if (!loader) {
            std::fprintf(stderr, "--gl-context=%s is not built in\n", g_context_kind.c_str());
            std::exit(1);
        }
        made.gl = fp::GlFunctions::load(loader);
        made.extractor = std::make_unique<fp::GpuMarchingTetrahedra>(made.gl);
        return made;
    }();
    return g;
}

void setCounters(benchmark::State& state, const fp::TriangleMesh& mesh)
{
    state.counters["triangles"] = static_cast<double>(mesh.triangles.size());
    state.SetLabel(std::to_string(mask(state.range(0)).dims[0]) + "^3 mask");
}

void BM_CpuReference(benchmark::State& state)
{
    const fp::BinaryMask& m = mask(state.range(0));
    fp::TriangleMesh mesh;
    for (auto _ : state) {
        mesh = fp::extractMarchingTetrahedra(m);
        benchmark::DoNotOptimize(mesh.triangles.data());
    }
    setCounters(state, mesh);
}

void BM_ComputeShader(benchmark::State& state)
{
    const fp::BinaryMask& m = mask(state.range(0));
    Gpu& g = gpu();
    fp::TriangleMesh mesh = g.extractor->extract(m);  // warm-up: buffers grown, shaders specialised
    for (auto _ : state) {
        mesh = g.extractor->extract(m);
        benchmark::DoNotOptimize(mesh.triangles.data());
    }
    setCounters(state, mesh);
    state.counters["slabs"] = g.extractor->lastSlabCount();
}

BENCHMARK(BM_CpuReference)->Arg(128)->Arg(300)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(1.0);
BENCHMARK(BM_ComputeShader)->Arg(128)->Arg(300)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(1.0);

}  // namespace

int main(int argc, char** argv)
{
    std::vector<char*> args;
    for (int i = 0; i < argc; ++i) {
        if (std::strncmp(argv[i], "--gl-context=", 13) == 0) g_context_kind = argv[i] + 13;
        else args.push_back(argv[i]);
    }
    int count = static_cast<int>(args.size());
    benchmark::Initialize(&count, args.data());
    if (benchmark::ReportUnrecognizedArguments(count, args.data())) return 1;
    std::fprintf(stderr, "GL context: %s\n", gpu().description.c_str());
    benchmark::AddCustomContext("gl_renderer", gpu().description);
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
