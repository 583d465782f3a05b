// MainWindow, opening scans: a malformed file shows an error and keeps the previous volume; drag and drop;
// the recent-files list and the surface settings persist in QSettings.
#include <QAction>
#include <QComboBox>
#include <QFile>
#include <QFileInfo>
#include <QLabel>
#include <QMenu>
#include <QMimeData>
#include <QSignalSpy>
#include <QSpinBox>
#include <QTemporaryDir>
#include <QTest>
#include <QUrl>

#include "app/app_settings.h"
#include "app/main_window.h"
#include "app/slice_view.h"
#include "app_test_support.h"

namespace fp::app::test {

class MainWindowOpenTest : public QObject {
    Q_OBJECT
private slots:
    void malformedFileShowsErrorAndKeepsVolume()
    {
        TestWindow t;
        MainWindow& w = *t.window;
        QTemporaryDir dir;
        const QString good = writeSmallPhantom(dir.path());
        QVERIFY(openAndWait(w, good));
        QVERIFY(waitForPrintMask(w));  // the tint is drawn before the picture to compare is taken
        const quint64 generation = w.document()->volumeGeneration();
        const QImage before = w.sliceView(SliceAxis::Axial)->grabFramebuffer();

        const QString bad = dir.filePath(QStringLiteral("broken.mha"));
        QFile file(bad);
        QVERIFY(file.open(QIODevice::WriteOnly));
        file.write("ObjectType = Image\nNDims = 3\nDimSize = 10 10\nElementType = MET_UCHAR\nElementDataFile = LOCAL\n");
        file.close();
        QSignalSpy failed(&w, &MainWindow::loadFailed);
        w.openFile(bad);
        QVERIFY(failed.wait(20000));
        QCOMPARE(t.dialogs->errors.size(), 1);
        QVERIFY2(t.dialogs->errors.front().contains(QStringLiteral("broken.mha")), qPrintable(t.dialogs->errors.front()));
        QVERIFY2(t.dialogs->errors.front().contains(QStringLiteral("phantom.mha stays open")),
                 qPrintable(t.dialogs->errors.front()));
        QCOMPARE(w.document()->path(), good);
        QCOMPARE(w.document()->volumeGeneration(), generation);
        QCOMPARE(w.sliceView(SliceAxis::Axial)->grabFramebuffer(), before);

        QVERIFY(!openAndWait(w, dir.filePath(QStringLiteral("missing.nrrd"))));
        QCOMPARE(t.dialogs->errors.size(), 2);
        QCOMPARE(w.document()->path(), good);
    }

    void statusBarShowsTheVoxelUnderTheMouse()
    {
        const QString ct = QStringLiteral(FETALPRINT_SHARED_DATA_DIR "/ct-headsq/headsq.nhdr");  // int16: mapped to 0-255
        if (!QFileInfo::exists(ct)) QSKIP("../shared/data is absent");
        TestWindow t;
        MainWindow& w = *t.window;
        QVERIFY(openAndWait(w, ct));
        QVERIFY(!w.document()->volume()->mapping.identity());
        SliceView* view = w.sliceView(SliceAxis::Axial);
        Voxel target = w.document()->cursor();
        target[0] = 20;
        target[1] = 30;
        // Let the background print-mask preview finish first: its result refreshes the read-out (crosshair).
        QVERIFY(waitForPrintMask(w));
        QVERIFY(QTest::qWaitForWindowExposed(view));
        QLabel* label = w.findChild<QLabel*>(QStringLiteral("voxelLabel"));
        const QString expected = QStringLiteral("(20, 30, %1)").arg(target[2]);
        QTest::mouseMove(view, view->sliceGeometry().widgetPosOf(target).toPoint());
        QTRY_VERIFY2_WITH_TIMEOUT(label->text().contains(expected), qPrintable(label->text()), 5000);
        const QString text = label->text();
        QVERIFY2(text.contains(QStringLiteral(" mm")) && text.contains(QStringLiteral("intensity")) &&
                     text.contains(QStringLiteral("file value")),
                 qPrintable(text));
    }

    void droppedFileIsOpened()
    {
        TestWindow t;
        MainWindow& w = *t.window;
        QTemporaryDir dir;
        const QString path = writeSmallPhantom(dir.path(), QStringLiteral("dropped.mha"));
        QMimeData mime;
        mime.setUrls({QUrl::fromLocalFile(path)});
        const QPoint at(w.width() / 2, w.height() / 2);
        QDragEnterEvent enter(at, Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
        QApplication::sendEvent(&w, &enter);
        QVERIFY(enter.isAccepted());
        QSignalSpy loaded(&w, &MainWindow::volumeLoaded);
        QDropEvent drop(QPointF(at), Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
        QApplication::sendEvent(&w, &drop);
        QVERIFY(loaded.wait(20000));
        QCOMPARE(w.document()->path(), path);
    }

    void recentFilesAndSettingsPersist()
    {
        QTemporaryDir dir;
        const QString path = writeSmallPhantom(dir.path(), QStringLiteral("recent.mha"));
        {
            TestWindow t;
            QVERIFY(openAndWait(*t.window, path));
            auto* smoothing = t.window->findChild<QComboBox*>(QStringLiteral("smoothingCombo"));
            smoothing->setCurrentIndex(smoothing->findData(static_cast<int>(fp::SmoothingMethod::Taubin)));
            emit smoothing->activated(smoothing->currentIndex());  // as a user's choice does
            QCOMPARE(t.window->findChild<QSpinBox*>(QStringLiteral("iterationsSpin"))->value(),
                     fp::defaultSmoothing(fp::SmoothingMethod::Taubin).iterations);
            auto* connectivity = t.window->findChild<QComboBox*>(QStringLiteral("connectivityCombo"));
            connectivity->setCurrentIndex(connectivity->findData(26));
            QCOMPARE(t.window->document()->connectivity(), fp::Connectivity::TwentySix);
            QCOMPARE(t.window->document()->smoothing().method, fp::SmoothingMethod::Taubin);
        }
        const AppSettings settings = AppSettings::load();
        QCOMPARE(settings.recent_files.value(0), QFileInfo(path).absoluteFilePath());
        QCOMPARE(settings.last_folder, QFileInfo(path).absolutePath());
        QCOMPARE(settings.smoothing_method, fp::SmoothingMethod::Taubin);
        QCOMPARE(settings.connectivity, fp::Connectivity::TwentySix);

        TestWindow again;  // a new session starts from the saved choices and lists the file
        QCOMPARE(again.window->document()->smoothing().method, fp::SmoothingMethod::Taubin);
        QCOMPARE(again.window->document()->connectivity(), fp::Connectivity::TwentySix);
        auto* recent = again.window->findChild<QMenu*>(QStringLiteral("recentMenu"));
        QVERIFY(!recent->actions().isEmpty());
        QAction* first = recent->actions().front();
        QCOMPARE(first->text(), QStringLiteral("recent.mha"));
        QSignalSpy loaded(again.window.get(), &MainWindow::volumeLoaded);
        first->trigger();
        QVERIFY(loaded.wait(20000));

        // Back to the thesis defaults for the other tests.
        AppSettings defaults;
        defaults.save();
    }
};

}  // namespace fp::app::test

using fp::app::test::MainWindowOpenTest;
FP_APP_TEST(MainWindowOpenTest);

#include "main_window_open_test.moc"
