// The app's latencies that issue 9 budgets, on the 300³ phantom with no window (the CPU extractor):
//  - the "will print" preview, from a threshold change to the mask installed in the document (the 40 ms settle
//    included; the budget is 150 ms after it);
//  - an export that meshes the preview's mask (no second segmentation), to the file written and verified, with
//    the app's options (Laplacian 40; a surface whose STL would pass 50 MB is decimated to fit);
//  - an export once the automatic print check has run on the current inputs (what the user who reads the
//    summary before pressing Export waits for): the checked mesh written and verified.
#include <benchmark/benchmark.h>

#include <QCoreApplication>
#include <QEventLoop>
#include <QTemporaryDir>
#include <QTimer>

#include <memory>
#include <optional>

#include "app/automatic_print_check.h"
#include "app/export_controller.h"
#include "app/print_check.h"
#include "app/print_mask_preview.h"
#include "app/scan_document.h"
#include "phantom/fetal_phantom.h"

namespace {

struct App {
    fp::app::ScanDocument document;
    fp::app::PrintMaskPreview preview{&document};
    fp::app::ExportController exporter{&document};
    fp::app::PrintCheck check{&document, exporter.extractors()};
    fp::app::AutomaticPrintCheck automatic{&document, &check, &exporter};  // on only in its own benchmark
    QTemporaryDir folder;
    int threshold = 0;

    App()
    {
        const fp::Phantom phantom = fp::makeFetalPhantom({300, 1});
        threshold = phantom.suggested_threshold;
        document.setVolume(QStringLiteral("phantom-300.mha"), std::make_shared<const fp::Volume>(phantom.volume));
        document.setThreshold(threshold);
        waitForPreview();
        exporter.setFolder(folder.path());
        automatic.setEnabled(false);
        exporter.setPrintCheck(&check);
    }

    // Exports to name in the folder and runs the event loop until it ends; the outcome, or nothing if it failed.
    std::optional<fp::app::ExportOutcome> exportTo(const QString& name)
    {
        std::optional<fp::app::ExportOutcome> result;
        QEventLoop loop;
        const auto finished = QObject::connect(&exporter, &fp::app::ExportController::finished, &loop,
                                               [&](const fp::app::ExportOutcome& outcome) {
                                                   result = outcome;
                                                   loop.quit();
                                               });
        const auto failed = QObject::connect(&exporter, &fp::app::ExportController::failed, &loop, &QEventLoop::quit);
        exporter.start(folder.filePath(name));
        loop.exec();
        QObject::disconnect(finished);
        QObject::disconnect(failed);
        return result;
    }

    // Runs the event loop until the preview is idle with a mask for the document's current inputs.
    void waitForPreview()
    {
        QEventLoop loop;
        QObject::connect(&preview, &fp::app::PrintMaskPreview::idle, &loop, &QEventLoop::quit);
        if (preview.busy()) loop.exec();
    }
};

App& app()
{
    static App instance;
    return instance;
}

// range(0) = 1: with a crop box (the segmentation then thresholds, cuts and labels in separate passes).
void BM_AppPreviewAfterThresholdChange(benchmark::State& state)
{
    App& a = app();
    if (state.range(0) != 0) a.document.setCrop(fp::CropBox{{20, 20, 20}, {279, 279, 279}});
    int step = 0;
    int64_t kept = 0;
    for (auto _ : state) {
        a.document.setThreshold(a.threshold + (++step % 2));  // alternate between two thresholds
        a.waitForPreview();
        const auto segmentation = a.document.printSegmentationFor(a.document.pipelineOptions());
        if (!segmentation) {
            state.SkipWithError("no preview mask");
            break;
        }
        kept = segmentation->components.kept_voxels;
    }
    state.counters["kept_voxels"] = static_cast<double>(kept);
    a.document.setCrop(std::nullopt);
    a.document.setThreshold(a.threshold);
    a.waitForPreview();
    state.counters["settle_ms"] = fp::app::PrintMaskPreview::kSettleMs;
}

void BM_AppExportReusingThePreview(benchmark::State& state)
{
    App& a = app();
    int64_t triangles = 0;
    bool reused = true;
    for (auto _ : state) {
        const auto outcome = a.exportTo(QStringLiteral("export.stl"));
        if (!outcome) {
            state.SkipWithError("the export failed");
            break;
        }
        triangles = outcome->check.triangle_count;
        reused = reused && outcome->reused_preview_mask;
    }
    if (!reused) state.SkipWithError("the export segmented again instead of meshing the preview's mask");
    state.counters["triangles"] = static_cast<double>(triangles);
}

void BM_AppExportAfterTheAutomaticCheck(benchmark::State& state)
{
    App& a = app();
    a.automatic.setEnabled(true);
    int step = 0;
    bool reused = true;
    for (auto _ : state) {
        state.PauseTiming();
        a.document.setThreshold(a.threshold + (++step % 2));  // new inputs: the preview, then the check, run
        a.waitForPreview();
        {
            QEventLoop loop;
            QTimer poll;
            QObject::connect(&poll, &QTimer::timeout, &loop, [&] {
                if (a.check.currentResult()) loop.quit();
            });
            poll.start(5);
            loop.exec();
        }
        state.ResumeTiming();
        const auto outcome = a.exportTo(QStringLiteral("checked.stl"));
        if (!outcome) {
            state.SkipWithError("the export failed");
            break;
        }
        reused = reused && outcome->reused_check;
    }
    a.automatic.setEnabled(false);
    a.document.setThreshold(a.threshold);
    a.waitForPreview();
    if (!reused) state.SkipWithError("the export built the mesh instead of writing the checked one");
}

}  // namespace

BENCHMARK(BM_AppPreviewAfterThresholdChange)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_AppExportReusingThePreview)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);
BENCHMARK(BM_AppExportAfterTheAutomaticCheck)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);

int main(int argc, char** argv)
{
    qputenv("FETALPRINT_EXTRACTOR", "cpu");
    QCoreApplication application(argc, argv);
    benchmark::Initialize(&argc, argv);
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
