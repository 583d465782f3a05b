// PrintCheckPanel: Check print shows the core's own numbers for the current options (size at print scale,
// volume, PLA, triangles, STL size) before anything is saved, is marked out of date when a setting changes,
// warns of thin parts with a Show link that moves the crosshair there, can be cancelled, and an export right
// after it writes the checked mesh without building it again.
#include <QComboBox>
#include <QDir>
#include <QLabel>
#include <QPushButton>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>
#include <QTextDocumentFragment>

#include "app/export_controller.h"
#include "app/main_window.h"
#include "app/mesh_view.h"
#include "app/print_check.h"
#include "app/print_check_panel.h"
#include "app/print_report_text.h"
#include "app_test_support.h"
#include "core/io/stl.h"
#include "core/mesh/mesh_check.h"

namespace fp::app::test {
namespace {

// The panel's rounding: one more decimal under 10.
QString rounded(double value, int decimals) { return QString::number(value, 'f', value < 10.0 ? decimals + 1 : decimals); }

QString plainText(const QLabel* label) { return QTextDocumentFragment::fromHtml(label->text()).toPlainText(); }

}  // namespace

class PrintCheckPanelTest : public QObject {
    Q_OBJECT
private slots:
    void init()
    {
        m_window = std::make_unique<TestWindow>();
        QVERIFY(openAndWait(*m_window->window, writeSmallPhantom(m_scans.path(), QStringLiteral("check.mha"))));
        QVERIFY(waitForPrintMask(*m_window->window));
        m_window->window->exporter()->setFolder(m_out.path());
        m_panel = m_window->window->findChild<PrintCheckPanel*>(QStringLiteral("printCheckPanel"));
        m_check = m_window->window->findChild<PrintCheck*>();
        QVERIFY(m_panel && m_check);
    }
    void cleanup() { m_window.reset(); }

    void summaryIsTheCoresBeforeSaving()
    {
        ScanDocument& doc = *m_window->window->document();
        doc.setPrintSize({PrintSize::Mode::LongestSideMm, 60.0});
        QSignalSpy finished(m_check, &PrintCheck::finished);
        QTest::mouseClick(m_panel->checkButton(), Qt::LeftButton);
        QVERIFY(m_panel->cancelButton()->isVisible());
        shootWindow(*m_window->window, QStringLiteral("print-check-running"), m_panel);
        QVERIFY(!finished.isEmpty() || finished.wait(60000));
        QVERIFY(!m_panel->cancelButton()->isVisible());
        QCOMPARE(QDir(m_out.path()).entryList(QDir::Files).size(), 0);  // nothing saved
        QVERIFY(m_window->window->meshView()->hasMesh());  // the checked print in the 3D preview
        QCOMPARE(static_cast<int64_t>(doc.mesh()->triangles.size()), m_check->result()->print.print.summary.triangles);
        QVERIFY(!m_window->window->previewOutOfDate());

        fp::PrintMesh expected = fp::buildPrintMesh(*doc.volume(), doc.pipelineOptions());
        findScanSizeThinParts(expected, {});
        const fp::PrintSummary& s = expected.print.summary;
        const fp::PrintSummary& shown = m_check->result()->print.print.summary;
        QCOMPARE(shown.triangles, s.triangles);
        QCOMPARE(shown.volume_cm3, s.volume_cm3);
        const double longest = std::max({s.size_mm[0], s.size_mm[1], s.size_mm[2]});
        QVERIFY(std::abs(longest - 60.0) < 0.05);
        const QString text = plainText(m_panel->reportLabel());
        for (const QString& number :
             {QString::number(s.size_mm[0], 'f', 1), QString::number(s.size_mm[1], 'f', 1),
              QString::number(s.size_mm[2], 'f', 1), rounded(s.volume_cm3, 1),
              rounded(s.filament_infill_g, 0) + QStringLiteral(" g"), rounded(s.filament_solid_g, 0) + QStringLiteral(" g solid"),
              QLocale().toString(static_cast<qlonglong>(s.triangles)),
              QString::number(static_cast<double>(s.stl_bytes) / 1e6, 'f', 1) + QStringLiteral(" MB")})
            QVERIFY2(text.contains(number), qPrintable(number + QStringLiteral(" not in: ") + text));
        QVERIFY2(text.contains(QStringLiteral("15 % infill")), qPrintable(text));
        QVERIFY2(text.contains(QStringLiteral("STL file")), qPrintable(text));
        QVERIFY(m_panel->stateLabel()->text().contains(QStringLiteral("If you export now")));
        shootWindow(*m_window->window, QStringLiteral("print-check"), m_panel);

        // 3MF chosen: the size line names it; a zipped file's size is not known before it is written.
        auto* format = m_window->window->findChild<QComboBox*>(QStringLiteral("exportFormatCombo"));
        QVERIFY(format);
        const auto choose = [format](const QString& name) {
            format->setCurrentIndex(format->findText(name));
            emit format->activated(format->currentIndex());
        };
        choose(QStringLiteral("3MF"));
        const QString threemf = plainText(m_panel->reportLabel());
        QVERIFY2(threemf.contains(QStringLiteral("3MF file (zipped: under the ")) && !threemf.contains(QStringLiteral("STL file")),
                 qPrintable(threemf));
        shootWindow(*m_window->window, QStringLiteral("print-check-3mf"), m_panel);
        choose(QStringLiteral("STL"));
        QVERIFY(plainText(m_panel->reportLabel()).contains(QStringLiteral("STL file")));

        doc.setThreshold(doc.threshold() + 2);
        QVERIFY(m_panel->stateLabel()->text().contains(QStringLiteral("check again")));
        QVERIFY(m_window->window->previewOutOfDate());
        QVERIFY(!m_panel->reportLabel()->isEnabled());
        doc.setThreshold(doc.threshold() - 2);
        QVERIFY(m_panel->reportLabel()->isEnabled());
    }

    void exportAfterACheckWritesTheCheckedMesh()
    {
        MainWindow& w = *m_window->window;
        QSignalSpy checked(m_check, &PrintCheck::finished);
        m_panel->checkButton()->click();
        QVERIFY(checked.wait(60000));
        const int64_t triangles = m_check->result()->print.print.summary.triangles;
        QSignalSpy exported(w.exporter(), &ExportController::finished);
        w.startExport();
        QVERIFY(exported.wait(60000));
        const ExportOutcome outcome = exported.takeFirst().at(0).value<ExportOutcome>();
        QVERIFY(outcome.reused_check);
        QVERIFY(!fp::ranStage(outcome.timings, fp::Stage::Surface));
        QVERIFY(fp::ranStage(outcome.timings, fp::Stage::Verify));
        QCOMPARE(outcome.check.triangle_count, triangles);
        QVERIFY(fp::checkMesh(fp::weldByPosition(fp::readStl(outcome.path.toStdString()))).printable());
        QVERIFY(m_panel->stateLabel()->text().contains(QStringLiteral("The file saved")));
        const QString details = m_window->dialogs->results.back();
        QVERIFY2(details.contains(QStringLiteral("Print summary")) && details.contains(QStringLiteral("PLA about")) &&
                     details.contains(QStringLiteral("thinner than")),
                 qPrintable(details));
        const QString text = m_window->dialogs->result_texts.back();
        QCOMPARE(text.contains(QStringLiteral("thinner than 0.8 mm")), !outcome.print.thin_parts.empty());

        // Another setting: the export builds the mesh itself again.
        w.document()->setSmoothing(fp::defaultSmoothing(fp::SmoothingMethod::Taubin));
        w.startExport();
        QVERIFY(exported.wait(60000));
        QVERIFY(!exported.takeFirst().at(0).value<ExportOutcome>().reused_check);
    }

    // The size line names the file: an STL's size is known before saving; a saved file's is its size on disk.
    void summaryFileLineNamesTheFormatAndTheSizeSaved()
    {
        fp::PrintReport report;
        report.summary.triangles = 1000;
        report.summary.stl_bytes = 84 + 50 * 1000;
        const auto line = [&](const SummaryFile& file) { return printSummaryLines(report, file).at(2); };
        const QString triangles = QLocale().toString(1000);
        QCOMPARE(line({}), triangles + QStringLiteral(" triangles, STL file 0.1 MB"));
        QCOMPARE(line({ExportFormat::Threemf, -1}), triangles + QStringLiteral(" triangles, 3MF file (zipped: under the 0.1 MB of an STL)"));
        QCOMPARE(line({ExportFormat::Threemf, 2'345'678}), triangles + QStringLiteral(" triangles, 3MF file 2.3 MB"));
        QCOMPARE(line({ExportFormat::Stl, 50'084}), triangles + QStringLiteral(" triangles, STL file 0.1 MB"));
    }

    void thinPartsAreAWarningWithWhereTheyAre()
    {
        ScanDocument& doc = *m_window->window->document();
        doc.setPrintSize({PrintSize::Mode::LongestSideMm, kMinLongestSideMm});  // 10 mm: limbs under 0.8 mm
        QSignalSpy finished(m_check, &PrintCheck::finished);
        m_panel->checkButton()->click();
        QVERIFY(finished.wait(60000));
        const fp::PrintReport& report = m_check->result()->print.print;
        QVERIFY(report.thin_parts_checked);
        QVERIFY(!report.thin_parts.empty());
        const QString text = plainText(m_panel->reportLabel());
        QVERIFY2(text.contains(QStringLiteral("thinner than 0.8 mm")), qPrintable(text));
        const fp::ThinPartWarning& first = report.thin_parts.front();
        QVERIFY2(text.contains(QString::number(first.part.median_thickness_mm, 'f', 2) + QStringLiteral(" mm thick")),
                 qPrintable(text));
        QVERIFY(m_panel->reportLabel()->text().contains(QStringLiteral("href='thin:0'")));
        shootWindow(*m_window->window, QStringLiteral("print-check-thin-parts"), m_panel);
        emit m_panel->reportLabel()->linkActivated(QStringLiteral("thin:0"));
        const Voxel at = nearestVoxel(*doc.volume(), first.scan_centroid_mm);
        QCOMPARE(doc.cursor(), at);
        const auto mm = doc.volume()->toPhysical(at[0], at[1], at[2]);
        for (int a = 0; a < 3; ++a)
            QVERIFY(std::abs(mm[a] - first.scan_centroid_mm[a]) <= doc.volume()->spacing[a] / 2 + 1e-9);
    }

    void aCutThatMissesTheModelSaysSo()
    {
        ScanDocument& doc = *m_window->window->document();
        // Keeps only what lies past the last slice (the head does not reach the top): nothing.
        doc.setBaseCut(BaseCut{2, baseCutMaxDepthMm(2, *doc.volume()), true});
        QSignalSpy failed(m_check, &PrintCheck::failed);
        QSignalSpy finished(m_check, &PrintCheck::finished);
        m_panel->checkButton()->click();
        QVERIFY(failed.wait(60000) || !finished.isEmpty());
        QCOMPARE(failed.size(), 1);
        const QString text = m_panel->stateLabel()->text();
        QVERIFY2(text.startsWith(QStringLiteral("The check failed: ")) && text.contains(QStringLiteral("flat base")),
                 qPrintable(text));
        QVERIFY(m_panel->reportLabel()->text().isEmpty());
        QVERIFY(m_panel->checkButton()->isEnabled());
    }

    void cancelLeavesNoResult()
    {
        QSignalSpy cancelled(m_check, &PrintCheck::cancelled);
        m_panel->checkButton()->click();
        m_panel->cancelButton()->click();
        QVERIFY(cancelled.wait(30000));
        QVERIFY(!m_check->result());
        QVERIFY(m_panel->checkButton()->isEnabled());
        QVERIFY(!m_panel->cancelButton()->isVisible());
    }

private:
    std::unique_ptr<TestWindow> m_window;
    QTemporaryDir m_scans, m_out;
    PrintCheckPanel* m_panel = nullptr;
    PrintCheck* m_check = nullptr;
};

}  // namespace fp::app::test

using fp::app::test::PrintCheckPanelTest;
FP_APP_TEST(PrintCheckPanelTest);

#include "print_check_panel_test.moc"
