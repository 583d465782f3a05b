// Scan conversion of a synthetic Voluson-sized fan (256×180×120 samples) onto a ~300³ Cartesian grid.
#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>
#include <string>

#include "core/io/kretz_reader.h"
#include "support/kretz_writer.h"
#include "support/test_support.h"

namespace {

struct Fixture {
    fp::test::TempDir dir;
    std::filesystem::path path;
    std::vector<uint8_t> samples;
    fp::ReadOptions options;
    fp::KretzGeometry geometry;
};

const Fixture& fixture()
{
    static const std::unique_ptr<Fixture> f = [] {
        auto made = std::make_unique<Fixture>();
        const fp::test::KretzFan fan = fp::test::uniformKretzFan({256, 180, 120}, 0.5, 25.0, -20.0, 0.6, 0.45);
        made->samples = fp::test::sampleKretzScene(fan, [](double x, double y, double z) {
            const double d = std::hypot(x, y, z - 90.0);
            return static_cast<uint8_t>(d < 45.0 ? 160 + 60 * std::sin(x / 3.0) * std::cos(y / 4.0) : 20);
        });
        made->path = made->dir / "fan.vol";
        fp::test::writeKretz(made->path, fp::test::kretzFanItems(fan, made->samples));
        // Pick the spacing that makes the fan's bounding box hold about 300³ voxels.
        made->options.scan_conversion_spacing_mm = 1.0;
        const auto coarse = fp::readKretzGeometry(made->path, made->options);
        const double box = static_cast<double>(coarse.output_dims[0] * coarse.output_dims[1] * coarse.output_dims[2]);
        made->options.scan_conversion_spacing_mm = std::cbrt(box / (300.0 * 300.0 * 300.0));
        made->geometry = fp::readKretzGeometry(made->path, made->options);
        return made;
    }();
    return *f;
}

void setLabel(benchmark::State& state, const fp::KretzGeometry& g)
{
    state.SetLabel(std::to_string(g.output_dims[0]) + "x" + std::to_string(g.output_dims[1]) + "x" +
                   std::to_string(g.output_dims[2]) + " at " + std::to_string(g.output_spacing_mm) + " mm");
    state.counters["Mvoxels/s"] = benchmark::Counter(
        static_cast<double>(g.output_dims[0] * g.output_dims[1] * g.output_dims[2]) * 1e-6,
        benchmark::Counter::kIsIterationInvariantRate);
}

void BM_KretzScanConversion(benchmark::State& state)
{
    const Fixture& f = fixture();
    for (auto _ : state) {
        fp::Volume volume = fp::scanConvertKretz(f.geometry, f.samples);
        benchmark::DoNotOptimize(volume.voxels.data());
    }
    setLabel(state, f.geometry);
}
BENCHMARK(BM_KretzScanConversion)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_ReadKretz(benchmark::State& state)
{
    const Fixture& f = fixture();
    for (auto _ : state) {
        fp::Volume volume = fp::readKretz(f.path, f.options);
        benchmark::DoNotOptimize(volume.voxels.data());
    }
    setLabel(state, f.geometry);
}
BENCHMARK(BM_ReadKretz)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
