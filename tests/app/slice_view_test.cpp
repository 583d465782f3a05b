// SliceView: the threshold and print-mask tints as rendered, slice navigation, click-to-navigate, zoom, and
// that none of it re-uploads the volume. Uses the bundled sample, opened as the user opens it.
#include <QSignalSpy>
#include <QSlider>
#include <QSpinBox>
#include <QTemporaryDir>
#include <QTest>

#include <algorithm>

#include "core/io/metaimage_writer.h"

#include "app/main_window.h"
#include "app/slice_view.h"
#include "app/volume_textures.h"
#include "app_test_support.h"

namespace fp::app::test {

class SliceViewTest : public QObject {
    Q_OBJECT
private slots:
    void init()
    {
        m_window = std::make_unique<TestWindow>();
        QVERIFY(openAndWait(*m_window->window, samplePath()));
    }
    void cleanup() { m_window.reset(); }

    void belowThresholdIsBlueAboveIsNot()
    {
        MainWindow& w = *m_window->window;
        const int threshold = 100;
        w.findChild<QSpinBox*>(QStringLiteral("thresholdSpin"))->setValue(threshold);
        QCOMPARE(w.document()->threshold(), threshold);
        const fp::Volume& volume = *w.document()->volume();
        auto value = [&](const Voxel& v) { return volume.at(v[0], v[1], v[2]); };
        const auto fluid = findVoxelOnSlice(w, SliceAxis::Axial, 2, [&](const Voxel& v) {
            return value(v) > 0 && value(v) < threshold - 20;
        });
        const auto tissue = findVoxelOnSlice(w, SliceAxis::Axial, 2, [&](const Voxel& v) { return value(v) >= threshold + 20; });
        QVERIFY(fluid && tissue);

        SliceView* view = w.sliceView(SliceAxis::Axial);
        const QImage frame = view->grabFramebuffer();  // before the print mask is ready: tissue is plain grey
        const QColor below = pixelAt(frame, *view, *fluid);
        const QColor above = pixelAt(frame, *view, *tissue);
        QVERIFY2(looksBlue(below), qPrintable(below.name()));
        QVERIFY2(!looksBlue(above), qPrintable(above.name()));
        QVERIFY2(std::abs(above.red() - above.blue()) < 12, qPrintable(above.name()));
    }

    void outsideTheScanIsNeutralNotFluid()
    {
        // A scan-converted fan: 0 outside the scanned region, dark fluid and bright tissue inside it.
        fp::Volume volume;
        volume.dims = {48, 48, 48};
        volume.voxels.resize(48 * 48 * 48);
        for (int64_t z = 0; z < 48; ++z)
            for (int64_t y = 0; y < 48; ++y)
                for (int64_t x = 0; x < 48; ++x)
                    volume.voxels[volume.index(x, y, z)] = x < 16 ? 0 : (x < 32 || y < 12 || y >= 36) ? 30 : 190;
        const QTemporaryDir folder;
        const QString path = folder.filePath(QStringLiteral("fan.mha"));
        fp::writeMetaImage(path.toStdString(), volume, true);
        MainWindow& w = *m_window->window;
        QVERIFY(openAndWait(w, path));
        w.findChild<QSpinBox*>(QStringLiteral("thresholdSpin"))->setValue(100);
        const fp::Volume& shown = *w.document()->volume();
        auto value = [&](const Voxel& v) { return shown.at(v[0], v[1], v[2]); };
        const auto outside = findVoxelOnSlice(w, SliceAxis::Axial, 2, [&](const Voxel& v) { return value(v) == 0; });
        const auto fluid = findVoxelOnSlice(w, SliceAxis::Axial, 2, [&](const Voxel& v) { return value(v) == 30; });
        QVERIFY(outside && fluid);

        SliceView* view = w.sliceView(SliceAxis::Axial);
        const QImage frame = view->grabFramebuffer();
        const QColor zero = pixelAt(frame, *view, *outside);
        const QColor dark = pixelAt(frame, *view, *fluid);
        QVERIFY2(looksBlue(dark), qPrintable(dark.name()));
        QVERIFY2(!looksBlue(zero), qPrintable(zero.name()));
        QVERIFY2(std::max({zero.red(), zero.green(), zero.blue()}) - std::min({zero.red(), zero.green(), zero.blue()}) < 8,
                 qPrintable(zero.name()));
    }

    void printMaskIsAmberDiscardedTissueIsNot()
    {
        MainWindow& w = *m_window->window;
        const int threshold = w.document()->threshold();
        QVERIFY(waitForPrintMask(w));
        const fp::Volume& volume = *w.document()->volume();
        const fp::BinaryMask& mask = *w.document()->printMask();
        auto value = [&](const Voxel& v) { return volume.at(v[0], v[1], v[2]); };
        auto printed = [&](const Voxel& v) { return mask.at(v[0], v[1], v[2]) != 0; };
        // The sagittal midline slice holds the face (prints) and the maternal wall and placenta (left out).
        const auto print = findVoxelOnSlice(w, SliceAxis::Sagittal, 2, [&](const Voxel& v) {
            return printed(v) && value(v) >= threshold + 20;
        });
        const auto discarded = findVoxelOnSlice(w, SliceAxis::Sagittal, 2, [&](const Voxel& v) {
            return !printed(v) && value(v) >= threshold + 20;
        });
        QVERIFY(print && discarded);
        SliceView* view = w.sliceView(SliceAxis::Sagittal);
        const QImage frame = view->grabFramebuffer();
        const QColor amber = pixelAt(frame, *view, *print);
        QVERIFY2(looksAmber(amber), qPrintable(amber.name()));
        const QPointF centre = view->sliceGeometry().widgetPosOf(*discarded);
        for (int dx = -3; dx <= 3; ++dx) {  // every pixel of the hatching, stripe or gap, is not the print tint
            const QColor c = frame.pixelColor(static_cast<int>(centre.x()) + dx, static_cast<int>(centre.y()));
            QVERIFY2(!looksAmber(c) && !looksBlue(c), qPrintable(c.name()));
        }
    }

    void thresholdAndSliceChangesNeverReupload()
    {
        MainWindow& w = *m_window->window;
        SliceView* view = w.sliceView(SliceAxis::Axial);
        view->grabFramebuffer();
        const int uploads = w.textures().volumeUploads();
        QCOMPARE(uploads, 1);
        for (int t : {60, 120, 180}) {
            w.document()->setThreshold(t);
            view->grabFramebuffer();
        }
        w.document()->setSlice(SliceAxis::Axial, 10);
        view->grabFramebuffer();
        w.sliceView(SliceAxis::Coronal)->grabFramebuffer();
        w.sliceView(SliceAxis::Sagittal)->grabFramebuffer();
        QCOMPARE(w.textures().volumeUploads(), uploads);  // three views, many changes, one upload
    }

    void pageUpAndWheelMoveTheSlice()
    {
        MainWindow& w = *m_window->window;
        SliceView* view = w.sliceView(SliceAxis::Axial);
        const int start = w.document()->slice(SliceAxis::Axial);
        const QImage before = view->grabFramebuffer();
        view->setFocus();
        for (int i = 0; i < 12; ++i) QTest::keyClick(view, Qt::Key_PageUp);
        QCOMPARE(w.document()->slice(SliceAxis::Axial), start + 12);
        QCOMPARE(w.findChild<QSlider*>(QStringLiteral("axialSlider"))->value(), start + 12);
        const QImage after = view->grabFramebuffer();
        QVERIFY(before != after);

        QWheelEvent wheel(QPointF(50, 50), view->mapToGlobal(QPointF(50, 50)), {}, QPoint(0, -240), Qt::NoButton,
                          Qt::NoModifier, Qt::NoScrollPhase, false);
        QApplication::sendEvent(view, &wheel);
        QCOMPARE(w.document()->slice(SliceAxis::Axial), start + 10);
        QTest::keyClick(view, Qt::Key_Down);
        QCOMPARE(w.document()->slice(SliceAxis::Axial), start + 9);

        w.findChild<QSlider*>(QStringLiteral("coronalSlider"))->setValue(20);
        QCOMPARE(w.document()->slice(SliceAxis::Coronal), 20);
    }

    void clickMovesTheOtherViews()
    {
        MainWindow& w = *m_window->window;
        SliceView* axial = w.sliceView(SliceAxis::Axial);
        Voxel target = w.document()->cursor();
        target[0] = 30;
        target[1] = 90;
        const QImage sagittal_before = w.sliceView(SliceAxis::Sagittal)->grabFramebuffer();
        QTest::mouseClick(axial, Qt::LeftButton, {}, axial->sliceGeometry().widgetPosOf(target).toPoint());
        QCOMPARE(w.document()->cursor(), target);  // z (the axial slice) unchanged
        QCOMPARE(w.document()->slice(SliceAxis::Sagittal), 30);
        QCOMPARE(w.document()->slice(SliceAxis::Coronal), 90);
        QCOMPARE(w.findChild<QSlider*>(QStringLiteral("sagittalSlider"))->value(), 30);
        QVERIFY(w.sliceView(SliceAxis::Sagittal)->grabFramebuffer() != sagittal_before);
    }

    void ctrlWheelZoomsAboutTheMouse()
    {
        MainWindow& w = *m_window->window;
        SliceView* view = w.sliceView(SliceAxis::Coronal);
        const QPointF mouse(view->width() * 0.3, view->height() * 0.6);
        const auto before = view->sliceGeometry().planeMm(mouse);
        QWheelEvent wheel(mouse, view->mapToGlobal(mouse), {}, QPoint(0, 360), Qt::NoButton, Qt::ControlModifier,
                          Qt::NoScrollPhase, false);
        QApplication::sendEvent(view, &wheel);
        QVERIFY(view->zoom() > 1.7);
        const auto after = view->sliceGeometry().planeMm(mouse);
        QVERIFY(std::abs(before.x() - after.x()) < 1e-6 && std::abs(before.y() - after.y()) < 1e-6);
        QTest::mousePress(view, Qt::RightButton, {}, QPoint(100, 100));
        QTest::mouseMove(view, QPoint(130, 110));
        QTest::mouseRelease(view, Qt::RightButton, {}, QPoint(130, 110));
        QVERIFY(view->pan() != QPointF(0, 0));
        QTest::keyClick(view, Qt::Key_Home);
        QCOMPARE(view->zoom(), 1.0);
        QCOMPARE(view->pan(), QPointF(0, 0));
    }

private:
    std::unique_ptr<TestWindow> m_window;
};

}  // namespace fp::app::test

using fp::app::test::SliceViewTest;
FP_APP_TEST(SliceViewTest);

#include "slice_view_test.moc"
