// fetalprint-cli: the headless front end over the core pipeline.
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <string>
#include <vector>

#include "cli/cli_options.h"
#include "core/error.h"
#include "core/pipeline.h"
#include "core/segmentation/threshold.h"
#include "core/io/volume_reader.h"
#ifdef FETALPRINT_HAVE_GL
#include "gl/gpu_backend.h"
#endif

namespace {

std::atomic<bool> g_cancel{false};

extern "C" void onInterrupt(int) { g_cancel.store(true); }

// Prints "stage   42%" lines on stderr: rewritten in place on a terminal, every 25% otherwise.
class ProgressPrinter {
public:
    explicit ProgressPrinter(bool quiet) : m_quiet(quiet), m_tty(::isatty(2) != 0) {}

    void operator()(std::string_view stage, double fraction)
    {
        if (m_quiet) return;
        const int percent = static_cast<int>(fraction * 100.0 + 0.5);
        const int step = m_tty ? 1 : 25;
        if (stage == m_stage && percent / step == m_percent / step) return;
        if (stage != m_stage && m_tty && !m_stage.empty()) std::fputc('\n', stderr);
        m_stage = stage;
        m_percent = percent;
        std::fprintf(stderr, m_tty ? "\r  %-12s %3d%%" : "  %-12s %3d%%\n", m_stage.c_str(), percent);
        std::fflush(stderr);
    }

    void finish()
    {
        if (!m_quiet && m_tty && !m_stage.empty()) std::fputc('\n', stderr);
        m_stage.clear();
    }

private:
    bool m_quiet;
    bool m_tty;
    std::string m_stage;
    int m_percent = -1;
};

void printMapping(const fp::Volume& volume)
{
    const fp::IntensityMapping& m = volume.mapping;
    if (m.non_finite_samples > 0)
        std::printf("note: %lld NaN or infinite samples were read as 0 (no data)\n",
                    static_cast<long long>(m.non_finite_samples));
    if (m.identity()) {
        std::printf("intensities: %s, used as is (0-255)\n", m.source_type.c_str());
        return;
    }
    std::printf("intensities: %s mapped linearly to 0-255: file value %.6g -> 0, %.6g -> 255 (uint8 = (v - %.6g) * %.6g)\n",
                m.source_type.c_str(), m.toSource(0), m.toSource(255), m.offset, m.scale);
}

void printGeometry(const fp::Volume& volume)
{
    std::printf("dimensions: %lld x %lld x %lld voxels\n", static_cast<long long>(volume.dims[0]),
                static_cast<long long>(volume.dims[1]), static_cast<long long>(volume.dims[2]));
    std::printf("spacing: %.4g x %.4g x %.4g mm; size %.1f x %.1f x %.1f mm\n", volume.spacing[0], volume.spacing[1],
                volume.spacing[2], volume.spacing[0] * volume.dims[0], volume.spacing[1] * volume.dims[1],
                volume.spacing[2] * volume.dims[2]);
    std::printf("origin: %.4g %.4g %.4g mm%s\n", volume.origin[0], volume.origin[1], volume.origin[2],
                volume.mirrored() ? " (direction matrix mirrors space; normals are corrected)" : "");
}

int runInfo(const fp::cli::CliOptions& options, const fp::Progress& progress)
{
    const fp::Volume volume = fp::readVolume(options.input, options.read, progress);
    std::printf("file: %s\n", options.input.c_str());
    printGeometry(volume);
    printMapping(volume);
    const fp::Histogram histogram = fp::computeHistogram(volume);
    std::printf("histogram percentiles (uint8):");
    for (double p : {0.01, 0.05, 0.25, 0.5, 0.75, 0.95, 0.99})
        std::printf(" p%g=%d", p * 100, fp::histogramPercentile(histogram, p));
    std::printf("\nzero voxels: %.1f%%\n", 100.0 * static_cast<double>(histogram[0]) / volume.voxelCount());
    const uint8_t t = fp::suggestThreshold(histogram);
    std::printf("suggested threshold (Otsu, non-zero voxels): %d", t);
    if (!volume.mapping.identity()) std::printf(" (file value %.6g)", volume.mapping.toSource(t));
    std::printf("\n");
    return fp::cli::kExitOk;
}

struct ChosenExtractor {
    fp::SurfaceExtractor extract;  // empty: the CPU reference
    std::string name = "cpu";
};

// The surface extractor --backend asks for; prints one line saying which GPU, or why the CPU is used.
ChosenExtractor chooseExtractor(fp::cli::SurfaceBackend backend, ProgressPrinter& printer)
{
#ifdef FETALPRINT_HAVE_GL
    if (backend == fp::cli::SurfaceBackend::Cpu) return {};
    const fp::Backend gl_backend = backend == fp::cli::SurfaceBackend::Gpu ? fp::Backend::Gpu : fp::Backend::Auto;
    std::string notice;
    auto gpu = fp::makeGpuExtractor(gl_backend, &notice, [&printer](const std::string& line) {
        printer.finish();
        std::printf("note: %s\n", line.c_str());
    });
    if (!gpu) {
        std::printf("note: --backend %s: %s\n", fp::backendName(gl_backend), notice.c_str());
        return {};
    }
    std::printf("surface extraction: %s\n", gpu->name.c_str());
    return {std::move(gpu->extract), std::move(gpu->name)};
#else
    (void)printer;
    if (backend == fp::cli::SurfaceBackend::Gpu)
        std::printf("note: --backend gpu: built without OpenGL (FETALPRINT_BUILD_GL=OFF); using the CPU reference\n");
    return {};
#endif
}

int runConvert(const fp::cli::CliOptions& options, const fp::Progress& progress, ProgressPrinter& printer)
{
    const auto start = std::chrono::steady_clock::now();
    const fp::Volume volume = fp::readVolume(options.input, options.read, progress);
    const double read_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    printer.finish();
    if (!options.quiet) {
        printGeometry(volume);
        printMapping(volume);
    }
    const ChosenExtractor extractor = chooseExtractor(options.backend, printer);
    const fp::PrintMesh result = fp::buildPrintMesh(volume, options.pipeline, progress, extractor.extract, extractor.name);
    printer.finish();
    const fp::SegmentationResult& seg = result.segmentation;
    std::printf("threshold: %d%s", seg.threshold, seg.threshold_was_suggested ? " (suggested by Otsu; set with -t)" : "");
    if (!volume.mapping.identity()) std::printf(", file value %.6g", volume.mapping.toSource(seg.threshold));
    std::printf("\ncomponents: %lld found (%d-connected); kept the largest, %lld voxels (%.1f cm3); discarded %lld voxels\n",
                static_cast<long long>(seg.components.component_count), static_cast<int>(options.pipeline.connectivity),
                static_cast<long long>(seg.components.kept_voxels),
                seg.components.kept_voxels * volume.spacing[0] * volume.spacing[1] * volume.spacing[2] / 1000.0,
                static_cast<long long>(seg.components.discarded_voxels));
    if (seg.components.largest_sizes.size() > 1) {
        std::printf("largest components (voxels):");
        for (int64_t s : seg.components.largest_sizes) std::printf(" %lld", static_cast<long long>(s));
        std::printf("\n");
    }
    if (seg.surface_split_voxels > 0)
        std::printf("note: %lld voxels touching the kept part only diagonally were dropped so the print is one piece\n",
                    static_cast<long long>(seg.surface_split_voxels));
    if (const auto& crop = options.pipeline.crop)
        std::printf("crop: x %lld..%lld, y %lld..%lld, z %lld..%lld; %lld voxels at or above the threshold cut away\n",
                    static_cast<long long>(crop->first[0]), static_cast<long long>(crop->last[0]),
                    static_cast<long long>(crop->first[1]), static_cast<long long>(crop->last[1]),
                    static_cast<long long>(crop->first[2]), static_cast<long long>(crop->last[2]),
                    static_cast<long long>(seg.region_removed_voxels));
    std::printf("cavities: %s\n", options.pipeline.fill_cavities
                                      ? (std::to_string(seg.cavity_voxels_filled) + " enclosed voxels filled").c_str()
                                      : "not filled (--no-fill-cavities)");
    std::printf("smoothing: %s, %d iterations", fp::smoothingMethodName(options.pipeline.smoothing.method),
                options.pipeline.smoothing.method == fp::SmoothingMethod::None ? 0 : options.pipeline.smoothing.iterations);
    if (result.smoothing.vertices_restored > 0)
        std::printf("; %lld vertices held back where smoothing would have collapsed thin parts",
                    static_cast<long long>(result.smoothing.vertices_restored));
    std::printf("\n");
    if (!result.check.printable())
        throw fp::MeshCheckError(options.input.string(), "mesh check", "the surface is not printable: " +
                                                                           result.check.problems());
    const std::filesystem::path output = options.output ? *options.output : fp::cli::defaultOutputPath(options.input);
    const auto write_start = std::chrono::steady_clock::now();
    const fp::MeshCheck file_check = fp::exportPrintableStl(
        output, result.mesh, "from " + options.input.filename().string() + ", threshold " + std::to_string(seg.threshold),
        progress);
    const double write_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - write_start).count();
    printer.finish();
    std::printf("mesh: %lld triangles, %lld vertices; file check: %s\n", static_cast<long long>(file_check.triangle_count),
                static_cast<long long>(file_check.vertex_count), file_check.summary().c_str());
    std::printf("seconds: read %.2f", read_seconds);
    for (const auto& t : result.timings) std::printf(", %s %.2f", t.stage.c_str(), t.seconds);
    std::printf(", write+verify %.2f\n", write_seconds);
    std::error_code ec;
    const auto bytes = std::filesystem::file_size(output, ec);
    std::printf("wrote %s (%.1f MB)\n", std::filesystem::absolute(output).c_str(), static_cast<double>(bytes) / 1e6);
    return fp::cli::kExitOk;
}

}  // namespace

int main(int argc, char** argv)
{
    std::vector<std::string> args(argv + 1, argv + argc);
    fp::cli::CliOptions options;
    try {
        options = fp::cli::parseCommandLine(args);
    } catch (const fp::cli::UsageError& error) {
        std::fprintf(stderr, "fetalprint-cli: %s\n(run fetalprint-cli --help for usage)\n", error.what());
        return fp::cli::kExitUsage;
    }
    if (options.command == fp::cli::Command::Help) {
        std::fputs(fp::cli::usageText(), args.empty() ? stderr : stdout);
        return args.empty() ? fp::cli::kExitUsage : fp::cli::kExitOk;
    }
    std::signal(SIGINT, onInterrupt);
    std::signal(SIGTERM, onInterrupt);
    ProgressPrinter printer(options.quiet);
    const fp::Progress progress{[&printer](std::string_view stage, double f) { printer(stage, f); }, &g_cancel};
    try {
        return options.command == fp::cli::Command::Info ? runInfo(options, progress)
                                                         : runConvert(options, progress, printer);
    } catch (const fp::CancelledError&) {
        printer.finish();
        std::fprintf(stderr, "fetalprint-cli: cancelled; nothing was written\n");
        return fp::cli::kExitCancelled;
    } catch (const fp::MeshCheckError& error) {
        printer.finish();
        std::fprintf(stderr, "fetalprint-cli: %s\n", error.what());
        return fp::cli::kExitMeshCheck;
    } catch (const fp::OutputError& error) {
        printer.finish();
        std::fprintf(stderr, "fetalprint-cli: %s\n", error.what());
        return fp::cli::kExitOutput;
    } catch (const fp::Error& error) {
        printer.finish();
        std::fprintf(stderr, "fetalprint-cli: %s\n", error.what());
        return fp::cli::kExitInput;
    } catch (const std::bad_alloc&) {
        printer.finish();
        std::fprintf(stderr, "fetalprint-cli: out of memory\n");
        return fp::cli::kExitInput;
    }
}
