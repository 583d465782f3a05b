// SliceRegionTool: crop faces dragged with the mouse in a slice view, the scissors tool (clicks, double-click,
// Enter, Backspace, Esc, the inside/outside toggle), undo and redo from the keyboard, and that the print mask the
// preview installs honours each state. With FETALPRINT_TEST_SCREENSHOTS=DIR each state is saved as a PNG.
#include <QAction>
#include <QLabel>
#include <QMenu>
#include <QPushButton>
#include <QRadioButton>
#include <QScreen>
#include <QTest>

#include "app/main_window.h"
#include "app/print_prep_panel.h"
#include "app/region_editor.h"
#include "app/slice_view.h"
#include "app_test_support.h"

namespace fp::app::test {
namespace {

void saveScreenshot(QWidget& window, const QString& name)
{
    const QString folder = qEnvironmentVariable("FETALPRINT_TEST_SCREENSHOTS");
    if (folder.isEmpty()) return;
    QTest::qWait(200);
    window.screen()->grabWindow(0).copy(window.frameGeometry()).save(folder + QLatin1Char('/') + name);
}

int64_t setVoxelsWith(const fp::BinaryMask& mask, const std::function<bool(int64_t, int64_t, int64_t)>& where)
{
    int64_t n = 0;
    for (int64_t z = 0; z < mask.dims[2]; ++z)
        for (int64_t y = 0; y < mask.dims[1]; ++y)
            for (int64_t x = 0; x < mask.dims[0]; ++x) n += mask.at(x, y, z) && where(x, y, z) ? 1 : 0;
    return n;
}

// Where a voxel-index point (u, v) of the view's plane is drawn.
QPoint widgetPoint(const SliceView& view, double u, double v)
{
    const SliceGeometry g = view.sliceGeometry();
    return g.widgetPos({(u + 0.5) * g.spacing[g.axes.u], (v + 0.5) * g.spacing[g.axes.v]}).toPoint();
}

}  // namespace

class SliceRegionToolTest : public QObject {
    Q_OBJECT
private slots:
    void init()
    {
        m_window = std::make_unique<TestWindow>();
        m_window->window->activateWindow();  // window shortcuts (Ctrl+Z) need the active window
        QVERIFY(QTest::qWaitForWindowActive(m_window->window.get()));
        QVERIFY(openAndWait(*m_window->window, samplePath()));
        QVERIFY(waitForPrintMask(*m_window->window));
    }
    void cleanup() { m_window.reset(); }

    void draggingACropFaceCutsThePrintAndUndoBringsItBack()
    {
        MainWindow& w = *m_window->window;
        SliceView* view = w.sliceView(SliceAxis::Axial);
        const auto dims = w.document()->volume()->dims;
        const int64_t beyond_before = setVoxelsWith(*w.document()->printMask(), [](int64_t x, int64_t, int64_t) { return x >= 64; });
        QVERIFY(beyond_before > 1000);

        // The right face (x = 128 boundary) at mid height, dragged to the boundary before voxel 64.
        const SliceGeometry g = view->sliceGeometry();
        const QPointF right = g.widgetPos({static_cast<double>(dims[0]) * g.spacing[0], 64 * g.spacing[1]});
        const QPointF to = g.widgetPos({64 * g.spacing[0], 64 * g.spacing[1]});
        QTest::mousePress(view, Qt::LeftButton, {}, right.toPoint());
        QTest::mouseMove(view, ((right + to) / 2).toPoint());
        QTest::mouseMove(view, to.toPoint());
        QVERIFY(w.regionEditor()->draggingCrop());
        QTest::mouseRelease(view, Qt::LeftButton, {}, to.toPoint());
        QVERIFY(w.document()->crop().has_value());
        QCOMPARE(w.document()->crop()->last[0], 63);
        QCOMPARE(w.document()->crop()->first[0], 0);
        QCOMPARE(w.document()->crop()->last[1], dims[1] - 1);  // the other faces stay
        QCOMPARE(w.document()->cursor()[0], static_cast<int>(dims[0] / 2));  // a face drag does not move the cursor
        QCOMPARE(w.regionEditor()->undoStack()->count(), 1);  // one drag, one step
        QVERIFY(waitForPrintMask(w));
        QCOMPARE(setVoxelsWith(*w.document()->printMask(), [](int64_t x, int64_t, int64_t) { return x >= 64; }), 0);
        saveScreenshot(*w.window(), QStringLiteral("crop-dragged.png"));
        // The overlay as drawn: the box's outline in the axial view; the sagittal slice (x = 64) lies outside the
        // box, so that whole view is shaded, its empty margin darker than without the crop (checked after undo).
        const QImage axial = view->grabFramebuffer();
        const QPointF edge = view->sliceGeometry().widgetPos({64 * g.spacing[0], 20 * g.spacing[1]}) * view->devicePixelRatioF();
        const QColor outline = axial.pixelColor(static_cast<int>(edge.x()), static_cast<int>(edge.y()));
        QVERIFY2(outline.blue() > 200 && outline.green() > 150 && outline.red() < 150, qPrintable(outline.name()));
        const int shaded = qGray(w.sliceView(SliceAxis::Sagittal)->grabFramebuffer().pixel(2, 2));

        view->setFocus();
        QTest::keyClick(view, Qt::Key_Z, Qt::ControlModifier);
        QVERIFY(!w.document()->crop().has_value());
        QVERIFY(waitForPrintMask(w));
        QCOMPARE(setVoxelsWith(*w.document()->printMask(), [](int64_t x, int64_t, int64_t) { return x >= 64; }),
                 beyond_before);
        const int plain = qGray(w.sliceView(SliceAxis::Sagittal)->grabFramebuffer().pixel(2, 2));
        QVERIFY2(shaded + 6 < plain, qPrintable(QStringLiteral("%1 vs %2").arg(shaded).arg(plain)));
        QTest::keyClick(view, Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
        QVERIFY(w.document()->crop().has_value());
        QCOMPARE(w.document()->crop()->last[0], 63);
    }

    void aCornerDragsTwoFacesAndClicksAwayFromTheFacesStillMoveTheCursor()
    {
        MainWindow& w = *m_window->window;
        SliceView* view = w.sliceView(SliceAxis::Coronal);  // x right, z up
        const SliceGeometry g = view->sliceGeometry();
        const QPointF corner = g.widgetPos({0, 0});  // x = 0, z = 0: bottom left
        const QPointF to = g.widgetPos({20 * g.spacing[0], 30 * g.spacing[2]});
        QTest::mousePress(view, Qt::LeftButton, {}, corner.toPoint());
        QTest::mouseMove(view, to.toPoint());
        QTest::mouseRelease(view, Qt::LeftButton, {}, to.toPoint());
        QVERIFY(w.document()->crop().has_value());
        QCOMPARE(w.document()->crop()->first[0], 20);
        QCOMPARE(w.document()->crop()->first[2], 30);

        Voxel target = w.document()->cursor();
        target[0] = 70;
        target[2] = 80;
        QTest::mouseClick(view, Qt::LeftButton, {}, g.widgetPosOf(target).toPoint());
        QCOMPARE(w.document()->cursor(), target);
        QCOMPARE(w.regionEditor()->undoStack()->count(), 1);
    }

    void scissorsPolygonRemovesThroughTheWholeDepth()
    {
        MainWindow& w = *m_window->window;
        const int64_t before = w.document()->printMask()->countSet();
        w.printPrepPanel()->scissorsButton()->click();
        QCOMPARE(w.regionEditor()->tool(), RegionEditor::Tool::Scissors);
        SliceView* view = w.sliceView(SliceAxis::Sagittal);  // y right, z up: the cut runs along x
        // The upper half of the sagittal plane: z from 64 up.
        QTest::mouseClick(view, Qt::LeftButton, {}, widgetPoint(*view, 2, 64));
        QTest::mouseClick(view, Qt::LeftButton, {}, widgetPoint(*view, 125, 64));
        QTest::mouseClick(view, Qt::LeftButton, {}, widgetPoint(*view, 125, 125));
        QTest::mouseMove(view, widgetPoint(*view, 60, 110));
        QCOMPARE(view->regionTool().pendingPolygon().size(), size_t{3});
        saveScreenshot(*w.window(), QStringLiteral("scissors-drawing.png"));
        QTest::mouseDClick(view, Qt::LeftButton, {}, widgetPoint(*view, 2, 125));
        QVERIFY(view->regionTool().pendingPolygon().empty());
        QCOMPARE(w.document()->scissors().size(), size_t{1});
        const fp::ScissorsCut cut = w.document()->scissors().front();
        QCOMPARE(cut.axis, 0);
        QVERIFY(cut.remove_inside);
        QCOMPARE(cut.polygon.size(), size_t{4});  // the double-click's own point is not doubled

        QVERIFY(waitForPrintMask(w));
        const auto dims = w.document()->volume()->dims;
        const std::vector<uint8_t> inside = fp::fillPolygon(cut.polygon, dims[1], dims[2]);
        const auto in_cut = [&](int64_t, int64_t y, int64_t z) { return inside[static_cast<size_t>(z * dims[1] + y)] != 0; };
        QCOMPARE(setVoxelsWith(*w.document()->printMask(), in_cut), 0);
        QVERIFY(w.document()->printMask()->countSet() < before);
        QCOMPARE(w.findChild<QLabel*>(QStringLiteral("cutCountLabel"))->text(), QStringLiteral("1 scissors cut"));
        saveScreenshot(*w.window(), QStringLiteral("scissors-cut.png"));

        view->setFocus();
        QTest::keyClick(view, Qt::Key_Z, Qt::ControlModifier);
        QVERIFY(w.document()->scissors().empty());
        QVERIFY(waitForPrintMask(w));
        QCOMPARE(w.document()->printMask()->countSet(), before);
    }

    void keepInsideEnterBackspaceAndEscape()
    {
        MainWindow& w = *m_window->window;
        SliceView* view = w.sliceView(SliceAxis::Axial);
        w.printPrepPanel()->scissorsButton()->click();
        w.findChild<QRadioButton*>(QStringLiteral("keepInsideRadio"))->click();
        QVERIFY(!w.regionEditor()->removeInside());
        view->setFocus();
        // Esc drops a half-drawn outline; a second Esc leaves the tool.
        QTest::mouseClick(view, Qt::LeftButton, {}, widgetPoint(*view, 10, 10));
        QTest::mouseClick(view, Qt::LeftButton, {}, widgetPoint(*view, 50, 10));
        QTest::keyClick(view, Qt::Key_Escape);
        QVERIFY(view->regionTool().pendingPolygon().empty());
        QVERIFY(w.document()->scissors().empty());
        QCOMPARE(w.regionEditor()->tool(), RegionEditor::Tool::Scissors);

        // A triangle around the middle, a stray fourth point taken back with Backspace, closed with Enter.
        QTest::mouseClick(view, Qt::LeftButton, {}, widgetPoint(*view, 30, 30));
        QTest::mouseClick(view, Qt::LeftButton, {}, widgetPoint(*view, 100, 40));
        QTest::mouseClick(view, Qt::LeftButton, {}, widgetPoint(*view, 60, 105));
        QTest::mouseClick(view, Qt::LeftButton, {}, widgetPoint(*view, 5, 120));
        QTest::keyClick(view, Qt::Key_Backspace);
        QTest::keyClick(view, Qt::Key_Return);
        QCOMPARE(w.document()->scissors().size(), size_t{1});
        const fp::ScissorsCut cut = w.document()->scissors().front();
        QCOMPARE(cut.axis, 2);
        QVERIFY(!cut.remove_inside);
        QCOMPARE(cut.polygon.size(), size_t{3});
        QVERIFY(waitForPrintMask(w));
        const auto dims = w.document()->volume()->dims;
        const std::vector<uint8_t> inside = fp::fillPolygon(cut.polygon, dims[0], dims[1]);
        const auto outside = [&](int64_t x, int64_t y, int64_t) { return inside[static_cast<size_t>(y * dims[0] + x)] == 0; };
        QCOMPARE(setVoxelsWith(*w.document()->printMask(), outside), 0);
        QVERIFY(w.document()->printMask()->countSet() > 0);
        saveScreenshot(*w.window(), QStringLiteral("scissors-keep-inside.png"));

        QTest::keyClick(view, Qt::Key_Escape);
        QCOMPARE(w.regionEditor()->tool(), RegionEditor::Tool::Navigate);
        QVERIFY(!w.printPrepPanel()->scissorsButton()->isChecked());
    }

    void theEditMenuHoldsUndoAndRedoWithTheirShortcuts()
    {
        MainWindow& w = *m_window->window;
        auto* edit = w.findChild<QMenu*>(QStringLiteral("editMenu"));
        QVERIFY(edit);
        const QList<QAction*> actions = edit->actions();
        QCOMPARE(actions.size(), 2);
        QCOMPARE(actions[0]->shortcut(), QKeySequence(QKeySequence::Undo));
        QCOMPARE(actions[1]->shortcut(), QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Z));
        QVERIFY(!actions[0]->isEnabled());
        w.regionEditor()->setCrop(fp::CropBox{{1, 2, 3}, {100, 100, 100}});
        QVERIFY(actions[0]->isEnabled());
        actions[0]->trigger();
        QVERIFY(!w.document()->crop());
        QVERIFY(actions[1]->isEnabled());
    }

private:
    std::unique_ptr<TestWindow> m_window;
};

}  // namespace fp::app::test

using fp::app::test::SliceRegionToolTest;
FP_APP_TEST(SliceRegionToolTest);

#include "slice_region_tool_test.moc"
