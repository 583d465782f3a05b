// BaseCutPanel driven as the user does: switching the flat base on, moving it (slider steps merge into one undo
// step), flipping the side, choosing another axis, undo and redo; the cut reaches the export (the file stands on
// z = 0 with a flat base, and is shorter than without the cut), the slice views hatch the removed side, and the
// choice comes back when the scan is opened again.
#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QPushButton>
#include <QSettings>
#include <QSignalSpy>
#include <QSlider>
#include <QTemporaryDir>
#include <QTest>

#include <algorithm>

#include "app/base_cut_panel.h"
#include "app/export_controller.h"
#include "app/main_window.h"
#include "app/print_prep_panel.h"
#include "app/region_editor.h"
#include "app/slice_view.h"
#include "app_test_support.h"
#include "core/io/stl.h"
#include "core/mesh/mesh_check.h"

namespace fp::app::test {
namespace {

ExportOutcome exportAndWait(MainWindow& w)
{
    QSignalSpy finished(w.exporter(), &ExportController::finished);
    w.startExport();
    if (!finished.wait(120000)) return {};
    return finished.takeFirst().at(0).value<ExportOutcome>();
}

}  // namespace

class BaseCutPanelTest : public QObject {
    Q_OBJECT
private slots:
    void init()
    {
        QSettings().remove(QStringLiteral("scans"));  // every test opens the same scan: no choice remembered
        m_window = std::make_unique<TestWindow>();
        QVERIFY(m_scans.isValid() && m_out.isValid());
        m_scan = writeSmallPhantom(m_scans.path(), QStringLiteral("base.mha"));
        QVERIFY(openAndWait(*m_window->window, m_scan));
        QVERIFY(waitForPrintMask(*m_window->window));
        m_window->window->exporter()->setFolder(m_out.path());
    }
    void cleanup() { m_window.reset(); }

    void controlsEditTheCutWithUndo()
    {
        MainWindow& w = *m_window->window;
        ScanDocument& doc = *w.document();
        BaseCutPanel* panel = w.printPrepPanel()->baseCutPanel();
        QUndoStack* stack = w.regionEditor()->undoStack();
        QVERIFY(!doc.baseCut());
        QVERIFY(!doc.pipelineOptions().cut_plane);  // off by default
        QVERIFY(!panel->depthSlider()->isEnabled());

        panel->enableBox()->click();
        QVERIFY(doc.baseCut().has_value());
        QCOMPARE(doc.baseCut()->axis, 2);
        QVERIFY(doc.pipelineOptions().cut_plane.has_value());
        QCOMPARE(doc.pipelineOptions().cut_plane->point[2],
                 doc.volume()->toPhysical(0, 0, doc.baseCut()->depth_mm / doc.volume()->spacing[2])[2]);
        QVERIFY(panel->depthSlider()->isEnabled());
        QCOMPARE(stack->count(), 1);

        const double spacing = doc.volume()->spacing[2];
        panel->depthSlider()->setValue(12);
        panel->depthSlider()->setValue(13);  // steps of a drag merge
        QCOMPARE(doc.baseCut()->depth_mm, 13 * spacing);
        QCOMPARE(panel->depthSpin()->value(), std::round(13 * spacing * 10) / 10);
        QCOMPARE(stack->count(), 2);
        panel->flipButton()->click();
        QVERIFY(!doc.baseCut()->keep_upper);
        QVERIFY(doc.pipelineOptions().cut_plane->normal[2] < 0);
        panel->axisCombo()->setCurrentIndex(panel->axisCombo()->findData(1));
        emit panel->axisCombo()->activated(panel->axisCombo()->currentIndex());
        QCOMPARE(doc.baseCut()->axis, 1);
        QVERIFY(!doc.baseCut()->keep_upper);  // the side chosen is kept across axes
        QCOMPARE(stack->count(), 4);

        stack->undo();
        QCOMPARE(doc.baseCut()->axis, 2);
        QCOMPARE(panel->axisCombo()->currentData().toInt(), 2);
        stack->undo();
        QVERIFY(doc.baseCut()->keep_upper);
        stack->undo();
        QCOMPARE(panel->depthSlider()->value(), static_cast<int>(std::lround(doc.baseCut()->depth_mm / spacing)));
        stack->undo();
        QVERIFY(!doc.baseCut());
        QVERIFY(!panel->enableBox()->isChecked());
        stack->redo();
        QVERIFY(doc.baseCut().has_value());
        QVERIFY(panel->enableBox()->isChecked());

        doc.setCursor({20, 20, 30});
        panel->atCrosshairButton()->click();
        QCOMPARE(doc.baseCut()->depth_mm, 30 * spacing);
        panel->enableBox()->click();
        QVERIFY(!doc.baseCut());
        panel->enableBox()->click();  // switched on again: the same cut comes back
        QCOMPARE(doc.baseCut()->depth_mm, 30 * spacing);
    }

    void theCutReachesTheExport()
    {
        MainWindow& w = *m_window->window;
        const ExportOutcome whole = exportAndWait(w);
        QVERIFY(!whole.path.isEmpty());
        QVERIFY(!whole.print.base);
        const double whole_height = whole.check.max[2] - whole.check.min[2];

        BaseCutPanel* panel = w.printPrepPanel()->baseCutPanel();
        panel->enableBox()->click();
        panel->depthSlider()->setValue(panel->depthSlider()->value() + 4);  // surely through the model
        QVERIFY(w.previewOutOfDate());
        const ExportOutcome cut = exportAndWait(w);
        QVERIFY2(!cut.path.isEmpty(), qPrintable(m_window->dialogs->errors.join(u'\n')));
        QVERIFY(cut.print.base.has_value());
        QVERIFY(cut.print.base->area_mm2 > 0.0);
        QVERIFY(cut.print.frame.printer_frame);

        const fp::TriangleMesh file = fp::weldByPosition(fp::readStl(cut.path.toStdString()));
        const fp::MeshCheck check = fp::checkMesh(file);
        QVERIFY2(check.printable(), check.problems().c_str());
        QCOMPARE(check.shell_count, 1);
        QCOMPARE(check.min[2], 0.0f);  // the base on the bed
        int64_t on_bed = 0;
        for (const auto& t : file.triangles)
            if (file.vertices[t[0]][2] == 0.0f && file.vertices[t[1]][2] == 0.0f && file.vertices[t[2]][2] == 0.0f) ++on_bed;
        QVERIFY(on_bed > 0);
        QVERIFY(check.max[2] - check.min[2] < whole_height);
        QVERIFY(std::abs((check.max[0] + check.min[0]) / 2) < 1e-3);  // centred on x = y = 0
        const QString details = m_window->dialogs->results.back();
        QVERIFY2(details.contains(QStringLiteral("Stands on a flat base")), qPrintable(details));
        shootWindow(w, QStringLiteral("flat-base-exported"), w.printPrepPanel()->baseCutPanel());
    }

    void theViewsHatchTheRemovedSide()
    {
        MainWindow& w = *m_window->window;
        SliceView* coronal = w.sliceView(SliceAxis::Coronal);
        w.document()->setCursor({20, 20, 20});
        QTest::qWait(100);
        const QImage before = coronal->grabFramebuffer();
        w.printPrepPanel()->baseCutPanel()->enableBox()->click();
        w.printPrepPanel()->baseCutPanel()->depthSlider()->setValue(20);  // half the scan removed
        QTest::qWait(100);
        const QImage after = coronal->grabFramebuffer();
        // Coronal: z up, so the lower part (below slice 20) is removed: dimmed and hatched; the rest is unchanged.
        const SliceGeometry g = coronal->sliceGeometry();
        const qreal dpr = after.devicePixelRatio();
        auto changed = [&](double z_from, double z_to) {
            int n = 0, differ = 0;
            for (double z_mm = z_from; z_mm < z_to; z_mm += 2.5) {
                for (double x_mm = 5; x_mm < 145; x_mm += 2.5) {
                    if (x_mm > 65 && x_mm < 90) continue;  // the crosshair's vertical line
                    const QPoint p = (g.widgetPos({x_mm, z_mm}) * dpr).toPoint();
                    const QColor a = before.pixelColor(p), b = after.pixelColor(p);
                    if (a.red() + a.green() + a.blue() < 30) continue;  // black stays black under the shade
                    ++n;
                    if (std::abs(a.red() - b.red()) + std::abs(a.green() - b.green()) + std::abs(a.blue() - b.blue()) >= 6)
                        ++differ;
                }
            }
            return static_cast<double>(differ) / n;
        };
        const double removed = changed(5.0, 65.0), kept = changed(90.0, 145.0);
        QVERIFY2(removed > 0.7 && kept < 0.02, qPrintable(QStringLiteral("%1 %2").arg(removed).arg(kept)));
        shootWindow(w, QStringLiteral("flat-base"), w.printPrepPanel()->baseCutPanel());
    }

    void rememberedWhenTheScanIsOpenedAgain()
    {
        {
            MainWindow& w = *m_window->window;
            w.printPrepPanel()->baseCutPanel()->enableBox()->click();
            w.printPrepPanel()->baseCutPanel()->flipButton()->click();
            w.close();  // saves the choices now
            const auto remembered = recallBaseCut(w.scanKey());
            QVERIFY2(remembered && *remembered, qPrintable(w.scanKey()));
        }
        const BaseCut chosen = *m_window->window->document()->baseCut();
        m_window.reset();
        m_window = std::make_unique<TestWindow>();
        QVERIFY(openAndWait(*m_window->window, m_scan));
        QVERIFY(m_window->window->document()->baseCut().has_value());
        QCOMPARE(*m_window->window->document()->baseCut(), chosen);
        QVERIFY(m_window->window->printPrepPanel()->baseCutPanel()->enableBox()->isChecked());
    }

private:
    std::unique_ptr<TestWindow> m_window;
    QTemporaryDir m_scans, m_out;
    QString m_scan;
};

}  // namespace fp::app::test

using fp::app::test::BaseCutPanelTest;
FP_APP_TEST(BaseCutPanelTest);

#include "base_cut_panel_test.moc"
