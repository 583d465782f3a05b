// The export as the user runs it (the Export button): a valid, closed STL in the export folder, a second export
// beside it, Cancel leaving nothing, Save As when the folder is not writable, and a window that keeps
// processing events meanwhile.
#include <QComboBox>
#include <QDir>
#include <QElapsedTimer>
#include <QFileInfo>
#include <QPushButton>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>

#include "app/app_settings.h"
#include "app/export_controller.h"
#include "app/export_naming.h"
#include "app/main_window.h"
#include "app/mesh_view.h"
#include "app/stage_progress_widget.h"
#include "app_test_support.h"
#include "core/mesh/mesh_check.h"
#include "core/io/stl.h"
#include "core/io/threemf_writer.h"

namespace fp::app::test {
namespace {

fp::MeshCheck checkFile(const QString& path)
{
    return fp::checkMesh(fp::weldByPosition(fp::readStl(path.toStdString())));
}

QByteArray fileBytes(const QString& path)
{
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

}  // namespace

class ExportControllerTest : public QObject {
    Q_OBJECT
private slots:
    void exportWritesClosedStlAndNeverOverwrites()
    {
        TestWindow t;
        MainWindow& w = *t.window;
        QTemporaryDir scans, out;
        QVERIFY(openAndWait(w, writeSmallPhantom(scans.path(), QStringLiteral("scan.mha"))));
        w.exporter()->setFolder(out.path());
        auto* button = w.findChild<QPushButton*>(QStringLiteral("exportButton"));

        QSignalSpy finished(&w, &MainWindow::exportFinished);
        QTest::mouseClick(button, Qt::LeftButton);
        QVERIFY(finished.wait(60000));
        const QString base = exportFileBase(QStringLiteral("scan.mha"));  // scan-<today>
        const QString first = out.filePath(base + QStringLiteral(".stl"));
        QCOMPARE(finished.takeFirst().at(0).toString(), first);
        const fp::MeshCheck check = checkFile(first);
        QVERIFY2(check.printable(), check.problems().c_str());
        QCOMPARE(check.shell_count, 1);
        QVERIFY(w.meshView()->hasMesh());
        QCOMPARE(t.dialogs->results.size(), 1);
        const QString message = t.dialogs->results.front();
        QVERIFY2(message.contains(first) && message.contains(QStringLiteral("triangles")) &&
                     message.contains(QStringLiteral(" mm")) && message.contains(QStringLiteral("watertight")) &&
                     message.contains(QStringLiteral("Surface extracted by")) &&
                     message.contains(QStringLiteral("smoothing")),
                 qPrintable(message));
        // FETALPRINT_EXTRACTOR=gpu (set for this test in tests/CMakeLists.txt) forces the compute shaders even on
        // llvmpipe, so the GPU path is exercised here; without it a software renderer uses the CPU reference.
        const bool gpu = w.exporter()->extractors().gpuAvailable();
        QVERIFY2(message.contains(gpu ? QStringLiteral("GPU compute shaders") : QStringLiteral("CPU reference")),
                 qPrintable(message));
        const QByteArray first_bytes = fileBytes(first);

        QTest::mouseClick(button, Qt::LeftButton);
        QVERIFY(finished.wait(60000));
        QCOMPARE(finished.takeFirst().at(0).toString(), out.filePath(base + QStringLiteral("-2.stl")));
        QCOMPARE(fileBytes(first), first_bytes);
        QVERIFY(checkFile(out.filePath(base + QStringLiteral("-2.stl"))).printable());
        QCOMPARE(QDir(out.path()).entryList(QDir::Files | QDir::Hidden).size(), 2);  // no temporary left over
    }

    void exportMeshesThePreviewMaskInsteadOfSegmentingAgain()
    {
        TestWindow t;
        MainWindow& w = *t.window;
        QTemporaryDir scans, out;
        QVERIFY(openAndWait(w, writeSmallPhantom(scans.path(), QStringLiteral("scan.mha"))));
        QVERIFY(waitForPrintMask(w));
        const std::shared_ptr<const fp::BinaryMask> preview_mask = w.document()->printMask();
        w.exporter()->setFolder(out.path());
        QSignalSpy finished(w.exporter(), &ExportController::finished);
        w.startExport();
        QVERIFY(finished.wait(60000));
        const ExportOutcome reused = finished.takeFirst().at(0).value<ExportOutcome>();
        QVERIFY(reused.reused_preview_mask);
        QVERIFY(!fp::ranStage(reused.timings, fp::Stage::Threshold));
        QVERIFY(!fp::ranStage(reused.timings, fp::Stage::Components));
        QVERIFY(!fp::ranStage(reused.timings, fp::Stage::Cavities));
        QVERIFY(fp::ranStage(reused.timings, fp::Stage::Surface));
        QVERIFY(fp::ranStage(reused.timings, fp::Stage::Frame));  // the thin-part search at scan size is timed
        QVERIFY(fp::ranStage(reused.timings, fp::Stage::Verify));
        QCOMPARE(reused.segmentation.components.kept_voxels, w.document()->printMaskSummary().kept_voxels);
        QCOMPARE(w.document()->printMask(), preview_mask);  // the document keeps its mask

        // A threshold moved after the preview: the kept mask is stale, so the export segments itself.
        w.document()->setThreshold(w.document()->threshold() + 3);
        QVERIFY(!w.document()->printSegmentationFor(w.document()->pipelineOptions()));
        w.startExport();
        QVERIFY(finished.wait(60000));
        const ExportOutcome fresh = finished.takeFirst().at(0).value<ExportOutcome>();
        QVERIFY(!fresh.reused_preview_mask);
        QVERIFY(fp::ranStage(fresh.timings, fp::Stage::Threshold));
        QVERIFY(fp::ranStage(fresh.timings, fp::Stage::Cavities));
    }

    void threemfChosenNextToExportWritesAValid3mf()
    {
        TestWindow t;
        MainWindow& w = *t.window;
        QTemporaryDir scans, out;
        QVERIFY(openAndWait(w, writeSmallPhantom(scans.path(), QStringLiteral("scan.mha"))));
        w.exporter()->setFolder(out.path());
        auto* format = w.findChild<QComboBox*>(QStringLiteral("exportFormatCombo"));
        auto* button = w.findChild<QPushButton*>(QStringLiteral("exportButton"));
        QVERIFY(format && button);
        QCOMPARE(button->text(), QStringLiteral("Export STL"));
        format->setCurrentIndex(format->findText(QStringLiteral("3MF")));
        emit format->activated(format->currentIndex());
        QCOMPARE(button->text(), QStringLiteral("Export 3MF"));
        QSignalSpy finished(w.exporter(), &ExportController::finished);
        QTest::mouseClick(button, Qt::LeftButton);
        QVERIFY(finished.wait(60000));
        const ExportOutcome outcome = finished.takeFirst().at(0).value<ExportOutcome>();
        QCOMPARE(outcome.path, out.filePath(exportFileBase(QStringLiteral("scan.mha")) + QStringLiteral(".3mf")));
        const fp::ThreemfModel model = fp::readThreemf(outcome.path.toStdString());
        QCOMPARE(model.unit, std::string("millimeter"));
        QCOMPARE(QString::fromStdString(model.name), exportFileBase(QStringLiteral("scan.mha")));
        const fp::MeshCheck check = fp::checkMesh(model.mesh);
        QVERIFY2(check.printable(), check.problems().c_str());
        QCOMPARE(check.shell_count, 1);
        QCOMPARE(check.triangle_count, outcome.check.triangle_count);
        // The result's summary gives the 3MF's own size, not an STL's.
        const QString size = QString::number(static_cast<double>(QFileInfo(outcome.path).size()) / 1e6, 'f', 1);
        QVERIFY2(outcome.describe().contains(QStringLiteral(" triangles, 3MF file %1 MB").arg(size)), qPrintable(outcome.describe()));
        QCOMPARE(w.exporter()->nextPath(), out.filePath(exportFileBase(QStringLiteral("scan.mha")) + QStringLiteral("-2.3mf")));
    }

    void softwareRendererUsesTheCpuReferenceByDefault()
    {
        const QByteArray forced = qgetenv("FETALPRINT_EXTRACTOR");
        qunsetenv("FETALPRINT_EXTRACTOR");
        TestWindow t;
        MainWindow& w = *t.window;
        QTemporaryDir scans, out;
        QVERIFY(openAndWait(w, writeSmallPhantom(scans.path(), QStringLiteral("scan.mha"))));
        w.exporter()->setFolder(out.path());
        QSignalSpy finished(&w, &MainWindow::exportFinished);
        QTest::mouseClick(w.findChild<QPushButton*>(QStringLiteral("exportButton")), Qt::LeftButton);
        QVERIFY(finished.wait(60000));
        qputenv("FETALPRINT_EXTRACTOR", forced);
        QCOMPARE(t.dialogs->results.size(), 1);
        const QString message = t.dialogs->results.front();
        if (w.exporter()->extractors().gpuAvailable()) {
            // Under Xvfb the renderer is llvmpipe: the compute shaders would be slower than the CPU path.
            QVERIFY2(message.contains(QStringLiteral("CPU reference")) && message.contains(QStringLiteral("software renderer")),
                     qPrintable(message));
        }
    }

    void cancelLeavesNoFile()
    {
        TestWindow t;
        MainWindow& w = *t.window;
        QTemporaryDir out;
        QVERIFY(openAndWait(w, samplePath()));  // 128³: long enough to cancel in the middle
        w.exporter()->setFolder(out.path());
        auto* cancel = w.findChild<QPushButton*>(QStringLiteral("cancelButton"));
        QVERIFY(!cancel->isEnabled());
        connect(w.exporter(), &ExportController::progressed, this, [cancel](const QString&, double) {
            if (cancel->isEnabled()) QTest::mouseClick(cancel, Qt::LeftButton);
        });
        QSignalSpy cancelled(&w, &MainWindow::exportCancelled);
        QSignalSpy finished(&w, &MainWindow::exportFinished);
        w.startExport();
        QVERIFY(cancel->isEnabled());
        QVERIFY(cancelled.wait(60000));
        QVERIFY(finished.isEmpty());
        QVERIFY(QDir(out.path()).entryList(QDir::Files | QDir::Hidden).isEmpty());
        QVERIFY(!cancel->isEnabled());
        QVERIFY(w.findChild<QPushButton*>(QStringLiteral("exportButton"))->isEnabled());
    }

    void windowStaysResponsiveDuringExport()
    {
        TestWindow t;
        MainWindow& w = *t.window;
        QTemporaryDir out;
        QVERIFY(openAndWait(w, samplePath()));
        w.exporter()->setFolder(out.path());
        QElapsedTimer clock;
        qint64 last = 0, longest_gap = 0;
        int ticks = 0;
        QTimer timer;
        timer.setInterval(10);
        connect(&timer, &QTimer::timeout, this, [&] {
            const qint64 now = clock.elapsed();
            longest_gap = std::max(longest_gap, now - last);
            last = now;
            ++ticks;
        });
        QSignalSpy finished(&w, &MainWindow::exportFinished);
        QSignalSpy progressed(w.exporter(), &ExportController::progressed);
        clock.start();
        timer.start();
        w.startExport();
        QVERIFY(finished.wait(120000));
        timer.stop();
        const qint64 total = clock.elapsed();
        // The GUI thread only waits for events: the timer fired throughout (the mesh upload is the one pause).
        // On two shared cores the workers compete with the GUI thread, so ask for 10 ticks a second on average
        // (a 100 ms response) and no pause of half a second.
        // The one pause (the 3D preview's upload) is bounded below; outside it the timer keeps firing. An export
        // that now takes well under a second must not fail only because that pause is most of it.
        QVERIFY2(ticks >= (total - longest_gap) / 100,
                 qPrintable(QStringLiteral("%1 ticks in %2 ms (longest gap %3 ms)").arg(ticks).arg(total).arg(longest_gap)));
        QVERIFY2(longest_gap < 500, qPrintable(QStringLiteral("longest gap %1 ms").arg(longest_gap)));
        // Reports are coalesced to one per BackgroundTask::kProgressIntervalMs; a sub-second export still shows
        // several stages moving.
        QVERIFY2(progressed.size() >= 3, qPrintable(QString::number(progressed.size())));
        auto* stages = w.findChild<StageProgressWidget*>(QStringLiteral("stageProgress"));
        for (const QString& stage : StageProgressWidget::stages()) QCOMPARE(stages->fraction(stage), 1.0);
    }

    void unwritableFolderOffersSaveAs()
    {
        TestWindow t;
        MainWindow& w = *t.window;
        QTemporaryDir scans, chosen;
        QVERIFY(openAndWait(w, writeSmallPhantom(scans.path(), QStringLiteral("scan.mha"))));
        w.exporter()->setFolder(scans.filePath(QStringLiteral("no-such-folder")));
        t.dialogs->save_as_answer = chosen.filePath(QStringLiteral("elsewhere.stl"));
        QSignalSpy finished(&w, &MainWindow::exportFinished);
        w.startExport();
        QVERIFY(finished.wait(60000));
        QCOMPARE(t.dialogs->save_as_reasons.size(), 1);
        QVERIFY2(t.dialogs->save_as_reasons.front().contains(QStringLiteral("does not exist")),
                 qPrintable(t.dialogs->save_as_reasons.front()));
        QVERIFY(checkFile(t.dialogs->save_as_answer).printable());
        QCOMPARE(w.exporter()->folder(), chosen.path());  // later exports go to the folder chosen instead

        w.exporter()->setFolder(scans.filePath(QStringLiteral("no-such-folder")));
        t.dialogs->save_as_answer.clear();  // declining Save As starts nothing
        QSignalSpy started(w.exporter(), &ExportController::progressed);
        w.startExport();
        QTest::qWait(200);
        QVERIFY(started.isEmpty() && !w.exporter()->running());
        AppSettings defaults;  // forget the chosen folder for the other tests
        defaults.save();
    }

    void failedWriteOffersSaveAsWithoutRecomputing()
    {
        TestWindow t;
        MainWindow& w = *t.window;
        QTemporaryDir scans, chosen;
        QVERIFY(openAndWait(w, samplePath()));  // 128³: the folder goes long before the write starts
        const QString folder = scans.filePath(QStringLiteral("stick"));  // e.g. a USB stick pulled out mid-export
        QVERIFY(QDir().mkpath(folder));
        w.exporter()->setFolder(folder);
        bool removed = false;
        connect(w.exporter(), &ExportController::progressed, this, [&](const QString& stage, double) {
            if (!removed && stage != QLatin1String("write") && stage != QLatin1String("verify"))
                removed = QDir(folder).removeRecursively();
        });
        t.dialogs->save_as_answer = chosen.filePath(QStringLiteral("rescued.stl"));
        QSignalSpy write_failed(w.exporter(), &ExportController::writeFailed);
        QSignalSpy finished(&w, &MainWindow::exportFinished);
        w.startExport();
        QVERIFY(finished.wait(60000));
        QVERIFY(removed);
        QCOMPARE(write_failed.size(), 1);
        QCOMPARE(t.dialogs->save_as_reasons.size(), 1);
        QCOMPARE(finished.front().at(0).toString(), t.dialogs->save_as_answer);
        QVERIFY(checkFile(t.dialogs->save_as_answer).printable());
    }

    void exportFolderDefaultsToTheProgramsFolder()
    {
        qunsetenv("FETALPRINT_EXPORT_DIR");
        QCOMPARE(defaultExportFolder(), QCoreApplication::applicationDirPath());
        qputenv("FETALPRINT_EXPORT_DIR", "/tmp/somewhere");
        QCOMPARE(defaultExportFolder(), QStringLiteral("/tmp/somewhere"));
        qunsetenv("FETALPRINT_EXPORT_DIR");
    }
};

}  // namespace fp::app::test

using fp::app::test::ExportControllerTest;
FP_APP_TEST(ExportControllerTest);

#include "export_controller_test.moc"
