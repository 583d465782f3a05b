// fetalprint-cli: the headless front end over the core pipeline.
#include <unistd.h>

#include <atomic>
#include <csignal>
#include <cstdio>
#include <string>
#include <vector>

#include "cli/cli_options.h"
#include "core/conversion_memory.h"
#include "core/error.h"
#include "core/parallel_for.h"
#include "core/pipeline.h"
#include "core/segmentation/speckle_filter.h"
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

// The base, frame, support, thin-part and summary lines of a convert run.
void printPreparation(const fp::PrintReport& print)
{
    if (print.base) {
        const fp::BaseReport& b = *print.base;
        std::printf("base: flat cut through (%.2f, %.2f, %.2f) mm, normal (%.3f, %.3f, %.3f); %.1f mm2", b.plane.point[0],
                    b.plane.point[1], b.plane.point[2], b.plane.normal[0], b.plane.normal[1], b.plane.normal[2],
                    b.area_mm2);
        std::printf(" at scan size, %lld loop%s", static_cast<long long>(b.loops), b.loops == 1 ? "" : "s");
        if (b.holes > 0) std::printf(" (%lld hole%s)", static_cast<long long>(b.holes), b.holes == 1 ? "" : "s");
        std::printf("\n");
        if (b.shift_mm > 1e-3 || b.tilt_deg > 0.0)
            std::printf("note: the plane was moved %.3f mm and tilted %.2f deg so the cap closes cleanly\n", b.shift_mm,
                        b.tilt_deg);
        if (b.dropped_pieces > 0)
            std::printf("note: the cut severed %lld piece%s (%.2f cm3 at scan size); kept the largest so the print is one "
                        "piece\n",
                        static_cast<long long>(b.dropped_pieces), b.dropped_pieces == 1 ? "" : "s",
                        b.dropped_volume_mm3 / 1000.0);
    }
    const fp::PrintFrame& f = print.frame;
    if (f.printer_frame) {
        std::printf("print frame: %.1f x %.1f x %.1f mm (scale %.1f %%), %s, centred on x = y = 0\n", f.size_mm[0],
                    f.size_mm[1], f.size_mm[2], f.scale * 100.0,
                    print.base ? "base on z = 0 facing down" : "lowest point on z = 0");
        if (print.overhang.triangles > 0)
            std::printf("support: %.1f mm2 of down-facing surface above the base is steeper than 45 deg (centred at "
                        "%.1f, %.1f, %.1f mm)\n",
                        print.overhang.area_mm2, print.overhang.centroid_mm[0], print.overhang.centroid_mm[1],
                        print.overhang.centroid_mm[2]);
        else
            std::printf("support: none needed (no down-facing surface steeper than 45 deg above the base)\n");
    }
    constexpr size_t kShown = 10;
    for (size_t i = 0; i < print.thin_parts.size() && i < kShown; ++i) {
        const fp::ThinPart& p = print.thin_parts[i].part;
        const auto& s = print.thin_parts[i].scan_centroid_mm;
        std::printf("warning: thin part, %.2f mm thick (under 0.8 mm; thinnest %.2f), %.1f mm2 of surface, %.1f x %.1f x "
                    "%.1f mm, at (%.1f, %.1f, %.1f) mm in the print, (%.1f, %.1f, %.1f) mm in the scan\n",
                    p.median_thickness_mm, p.min_thickness_mm, p.area_mm2, p.size_mm[0], p.size_mm[1], p.size_mm[2], p.centroid_mm[0],
                    p.centroid_mm[1], p.centroid_mm[2], s[0], s[1], s[2]);
    }
    if (print.thin_parts.size() > kShown)
        std::printf("warning: %zu more thin parts\n", print.thin_parts.size() - kShown);
    const fp::PrintSummary& s = print.summary;
    const fp::FilamentModel model;
    std::printf("print summary: %.1f x %.1f x %.1f mm, %.2f cm3; PLA %.1f g solid, %.1f g at %.0f %% infill (%d perimeters "
                "of %.2f mm, %d top/bottom layers of %.1f mm), %.1f m of 1.75 mm filament; %lld triangles, %.1f MB STL\n",
                s.size_mm[0], s.size_mm[1], s.size_mm[2], s.volume_cm3, s.filament_solid_g, s.filament_infill_g,
                model.infill * 100.0, model.perimeters, model.line_width_mm, model.top_bottom_layers,
                model.layer_height_mm, s.filament_length_m, static_cast<long long>(s.triangles),
                static_cast<double>(s.stl_bytes) / 1e6);
}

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

// What the reader decided (DICOM series, spacing from positions, rescale, frames), one line each.
void printReaderNotes(const fp::Volume& volume)
{
    for (const std::string& note : volume.notes) std::printf("reader: %s\n", note.c_str());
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

// Bytes per sample of the file's type ("uint8", "int16 big endian", "float32", ...).
int64_t sourceSampleBytes(const std::string& type)
{
    if (type.find("64") != std::string::npos) return 8;
    if (type.find("32") != std::string::npos) return 4;
    if (type.find("16") != std::string::npos) return 2;
    return 1;
}

void printMemoryEstimate(const fp::Volume& volume)
{
    const fp::ConversionMemory m =
        fp::estimateConversionMemory(volume.dims, sourceSampleBytes(volume.mapping.source_type));
    auto mb = [](int64_t bytes) { return static_cast<double>(bytes) / 1e6; };
    std::string mesh_stage = "smoothing";
    if (m.decimated_to > 0) {
        char to[64];
        std::snprintf(to, sizeof to, "decimating it to %.2f M", static_cast<double>(m.decimated_to) / 1e6);
        mesh_stage = to;
    }
    std::printf("memory to convert: about %.0f MB at the peak, in %s (segmentation: volume %.0f MB, mask %.0f MB, "
                "runs %.0f MB; a mesh of ~%.2f M triangles: %.0f MB + %.0f MB %s)\n",
                mb(m.peakBytes()), m.peakStage(), mb(m.volume_bytes), mb(m.mask_bytes), mb(m.segmentation_bytes),
                static_cast<double>(m.expected_triangles) / 1e6, mb(m.mesh_bytes), mb(m.mesh_stage_bytes),
                mesh_stage.c_str());
}

// Files holding several volumes (Voluson 4D): which one this is and how to choose another.
void printFrames(const fp::Volume& volume, bool list)
{
    const fp::FrameSelection& f = volume.frames;
    if (f.count <= 1) return;
    if (list) {
        std::printf("frames: %lld volumes in the file (4D):", static_cast<long long>(f.count));
        for (int64_t n = 0; n < f.count; ++n) std::printf(" %lld", static_cast<long long>(n));
        std::printf("\n");
    }
    if (f.averaged > 1)
        std::printf("note: frames %lld..%lld of %lld averaged (--average-frames %lld)\n", static_cast<long long>(f.first),
                    static_cast<long long>(f.first + f.averaged - 1), static_cast<long long>(f.count),
                    static_cast<long long>(f.averaged));
    else
        std::printf("note: using frame %lld of %lld (0..%lld; choose with --frame N, or average K consecutive frames "
                    "with --average-frames K)\n",
                    static_cast<long long>(f.first), static_cast<long long>(f.count),
                    static_cast<long long>(f.count - 1));
}

// DICOM folders with several series and enhanced files with several volumes: all of them with the index that
// chooses each (info), or which one this is (convert).
void printChoices(const fp::Volume& volume, bool list, const fp::ReadOptions& read)
{
    // The reader refuses a choice beyond index 0 where there is nothing to choose; say that 0 changed nothing.
    if ((read.series || !read.series_uid.empty()) && volume.series.options.empty())
        std::printf("note: --series: the input holds one series; nothing to choose\n");
    if (read.volume && volume.volumes.options.empty())
        std::printf("note: --volume: the input holds one volume; nothing to choose\n");
    const struct {
        const fp::ChoiceList& choices;
        const char* what;
        const char* option;
    } kinds[] = {{volume.series, "series", "--series N (or --series UID)"}, {volume.volumes, "volumes", "--volume N"}};
    for (const auto& kind : kinds) {
        const auto& options = kind.choices.options;
        if (options.empty()) continue;
        if (list) {
            std::printf("%s: %zu to choose from with %s:\n", kind.what, options.size(), kind.option);
            for (size_t i = 0; i < options.size(); ++i)
                std::printf("  [%zu]%s %s\n", i, static_cast<int64_t>(i) == kind.choices.chosen ? " (read)" : "",
                            options[i].c_str());
        } else {
            std::printf("note: using %s [%lld] of %zu (choose with %s; info lists them)\n", kind.what,
                        static_cast<long long>(kind.choices.chosen), options.size(), kind.option);
        }
    }
}

int runInfo(const fp::cli::CliOptions& options, const fp::Progress& progress)
{
    const fp::Volume volume = fp::readVolume(options.input, options.read, progress);
    std::printf("file: %s\n", options.input.c_str());
    printFrames(volume, true);
    printChoices(volume, true, options.read);
    printReaderNotes(volume);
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
    printMemoryEstimate(volume);
    return fp::cli::kExitOk;
}

// The surface extractor --backend asks for (empty: the CPU reference); prints one line saying which GPU, or why
// the CPU is used.
fp::SurfaceExtractor chooseExtractor(fp::cli::SurfaceBackend backend, ProgressPrinter& printer)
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
    return std::move(gpu->extract);
#else
    (void)printer;
    if (backend == fp::cli::SurfaceBackend::Gpu)
        std::printf("note: --backend gpu: built without OpenGL (FETALPRINT_BUILD_GL=OFF); using the CPU reference\n");
    return {};
#endif
}

void printDecimation(const fp::cli::CliOptions& options, const fp::PrintMesh& result)
{
    const fp::DecimationReport& d = result.decimation;
    const int64_t target = fp::decimationTarget(options.pipeline.max_triangles);
    if (target == 0) {
        std::printf("decimation: off (%lld triangles kept)\n", static_cast<long long>(result.mesh.triangles.size()));
    } else if (d.input_triangles == 0) {
        std::printf("decimation: not needed (%lld triangles, at most %lld %s)\n",
                    static_cast<long long>(result.mesh.triangles.size()), static_cast<long long>(target),
                    options.pipeline.max_triangles < 0 ? "for a 50 MB STL" : "asked");
    } else {
        std::printf("decimation: %lld -> %lld triangles (quadric edge collapse; error bound %.3g mm, estimate %.3g mm)\n",
                    static_cast<long long>(d.input_triangles), static_cast<long long>(d.output_triangles),
                    options.pipeline.max_decimation_error, d.error_estimate);
        if (!d.reason.empty()) std::printf("note: decimation stopped above %lld triangles: %s\n",
                                           static_cast<long long>(target), d.reason.c_str());
    }
}

int runConvert(const fp::cli::CliOptions& options, const fp::Progress& progress, ProgressPrinter& printer)
{
    fp::StageTimings timings;
    fp::StageClock clock(timings);
    fp::Volume volume = fp::readVolume(options.input, options.read, progress);
    clock.finish(fp::Stage::Read);
    printer.finish();
    printFrames(volume, false);
    printChoices(volume, false, options.read);
    if (!options.quiet) {
        printReaderNotes(volume);
        printGeometry(volume);
        printMapping(volume);
    }
    if (options.filter.kind != fp::SpeckleFilterKind::None) {
        volume = fp::applySpeckleFilter(volume, options.filter, progress);
        clock.finish(fp::Stage::Filter);
        printer.finish();
        std::printf("filter: %s\n", fp::speckleFilterName(options.filter).c_str());
    }
    const fp::SurfaceExtractor extractor = chooseExtractor(options.backend, printer);
    // The voxels are freed once segmented (only geometry and mapping are printed from here on): peak memory.
    const fp::PrintMesh result = fp::buildPrintMeshFreeingVoxels(volume, options.pipeline, progress, extractor);
    timings.insert(timings.end(), result.timings.begin(), result.timings.end());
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
    if (const auto& cuts = options.pipeline.scissors; !cuts.empty()) {
        std::printf("scissors: %zu cut%s (", cuts.size(), cuts.size() == 1 ? "" : "s");
        for (size_t i = 0; i < cuts.size(); ++i)
            std::printf("%salong %c, %zu points, %s", i > 0 ? "; " : "", static_cast<char>('x' + cuts[i].axis),
                        cuts[i].polygon.size(), cuts[i].remove_inside ? "inside removed" : "outside removed");
        std::printf("); %lld voxels at or above the threshold cut away%s\n",
                    static_cast<long long>(seg.region_removed_voxels), options.pipeline.crop ? " with the crop" : "");
    }
    std::printf("cavities: %s\n", options.pipeline.fill_cavities
                                      ? (std::to_string(seg.cavity_voxels_filled) + " enclosed voxels filled").c_str()
                                      : "not filled (--no-fill-cavities)");
    std::printf("smoothing: %s, %d iterations", fp::smoothingMethodName(options.pipeline.smoothing.method),
                options.pipeline.smoothing.method == fp::SmoothingMethod::None ? 0 : options.pipeline.smoothing.iterations);
    if (result.smoothing.vertices_restored > 0)
        std::printf("; %lld vertices held back where smoothing would have collapsed thin parts",
                    static_cast<long long>(result.smoothing.vertices_restored));
    std::printf("\n");
    printDecimation(options, result);
    printPreparation(result.print);
    if (!result.check.printable())
        throw fp::MeshCheckError(options.input.string(), "mesh check", "the surface is not printable: " +
                                                                           result.check.problems());
    const std::filesystem::path output = options.output ? *options.output : fp::cli::defaultOutputPath(options.input);
    const fp::ExportReport written =
        fp::cli::outputFormatFor(output) == fp::cli::OutputFormat::Threemf
            ? fp::exportPrintable3mf(output, result.mesh, output.stem().string(), progress)
            : fp::exportPrintableStl(output, result.mesh,
                                     "from " + options.input.filename().string() + ", threshold " +
                                         std::to_string(seg.threshold),
                                     progress, &result.check);
    const fp::MeshCheck& file_check = written.check;
    timings.insert(timings.end(), written.timings.begin(), written.timings.end());
    printer.finish();
    std::printf("mesh: %lld triangles, %lld vertices; file check: %s\n", static_cast<long long>(file_check.triangle_count),
                static_cast<long long>(file_check.vertex_count), file_check.summary().c_str());
    if (result.surface.extractor == "cpu" && !result.surface.renderer.empty())
        std::printf("surface: CPU reference (%s)\n", result.surface.fallback_reason.empty()
                                                        ? result.surface.skip_reason.c_str()
                                                        : result.surface.fallback_reason.c_str());
    std::printf("stages:\n%s", fp::stageTable(timings).c_str());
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
    fp::setThreadLimit(options.threads);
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
