// MainWindow keeps what it shows in step with the document: the status bar on every threshold change, the 3D
// preview marked out of date, Export disabled with the reason when nothing would print, a question before
// quitting during an export; it remembers the choices per scan (by content, not path), the window geometry and
// the export folder, and offers to open the folder after an export.
#include <QComboBox>
#include <QDesktopServices>
#include <QFile>
#include <QLabel>
#include <QPushButton>
#include <QSignalSpy>
#include <QSpinBox>
#include <QTemporaryDir>
#include <QTest>
#include <QUrl>

#include "app/app_settings.h"
#include "app/elided_label.h"
#include "app/export_controller.h"
#include "app/export_naming.h"
#include "app/main_window.h"
#include "app/print_mask_preview.h"
#include "app_test_support.h"

namespace fp::app::test {

/// Receives the URLs QDesktopServices::openUrl() is asked to open.
class UrlCatcher : public QObject {
    Q_OBJECT
public:
    QList<QUrl> urls;
public slots:
    void openUrl(const QUrl& url) { urls << url; }
};

class MainWindowStateTest : public QObject {
    Q_OBJECT
private:
    static bool exportAndWait(MainWindow& w)
    {
        QSignalSpy finished(&w, &MainWindow::exportFinished);
        w.startExport();
        return finished.wait(60000);
    }

private slots:
    void statusBarRefreshesOnEveryThresholdChange()
    {
        TestWindow t;
        MainWindow& w = *t.window;
        QTemporaryDir dir;
        QVERIFY(openAndWait(w, writeSmallPhantom(dir.path())));
        auto* label = w.findChild<ElidedLabel*>(QStringLiteral("voxelLabel"));
        const Voxel c = w.document()->cursor();
        const int value = w.document()->volume()->at(c[0], c[1], c[2]);
        w.document()->setThreshold(value + 1);
        QVERIFY2(label->fullText().endsWith(QStringLiteral("< threshold")), qPrintable(label->fullText()));
        w.document()->setThreshold(value);
        QVERIFY2(label->fullText().endsWith(QStringLiteral("≥ threshold")), qPrintable(label->fullText()));
    }

    void previewIsMarkedOutOfDateWhenTheSettingsChange()
    {
        TestWindow t;
        MainWindow& w = *t.window;
        QTemporaryDir dir, out;
        QVERIFY(openAndWait(w, writeSmallPhantom(dir.path())));
        w.exporter()->setFolder(out.path());
        auto* stale = w.findChild<QLabel*>(QStringLiteral("previewStaleLabel"));
        QVERIFY(exportAndWait(w));
        QVERIFY(!stale->isVisible() && !w.previewOutOfDate());
        const int threshold = w.document()->threshold();
        w.document()->setThreshold(threshold + 5);
        QVERIFY(stale->isVisible() && w.previewOutOfDate());
        QVERIFY2(stale->text().contains(QStringLiteral("export again")), qPrintable(stale->text()));
        w.document()->setThreshold(threshold);
        QVERIFY(!stale->isVisible());
        auto* smoothing = w.findChild<QComboBox*>(QStringLiteral("smoothingCombo"));
        smoothing->setCurrentIndex(smoothing->findData(static_cast<int>(fp::SmoothingMethod::None)));
        emit smoothing->activated(smoothing->currentIndex());
        QVERIFY(stale->isVisible());
    }

    void exportIsDisabledWithTheReasonWhenNothingWouldPrint()
    {
        TestWindow t;
        MainWindow& w = *t.window;
        auto* button = w.findChild<QPushButton*>(QStringLiteral("exportButton"));
        auto* reason = w.findChild<QLabel*>(QStringLiteral("exportReasonLabel"));
        QVERIFY(!button->isEnabled() && reason->isVisible() && !button->toolTip().isEmpty());  // no scan yet
        QTemporaryDir dir;
        QVERIFY(openAndWait(w, writeSmallPhantom(dir.path())));
        QVERIFY(waitForPrintMask(w));
        QVERIFY(button->isEnabled() && !reason->isVisible());
        const fp::Histogram& h = w.document()->histogram();
        int brightest = 255;
        while (brightest > 0 && h[brightest] == 0) --brightest;
        QVERIFY(brightest < 255);
        w.document()->setThreshold(brightest + 1);
        QTRY_VERIFY_WITH_TIMEOUT(!button->isEnabled(), 20000);
        QVERIFY(reason->isVisible());
        QVERIFY2(reason->text().contains(QStringLiteral("lower")), qPrintable(reason->text()));
        QCOMPARE(button->toolTip(), reason->text());
        w.document()->setThreshold(w.document()->suggestedThreshold());
        QVERIFY(button->isEnabled());
    }

    void quittingDuringAnExportAsksFirst()
    {
        TestWindow t;
        MainWindow& w = *t.window;
        QTemporaryDir out;
        QVERIFY(openAndWait(w, samplePath()));
        w.exporter()->setFolder(out.path());
        w.startExport();
        QVERIFY(w.exporter()->running());
        t.dialogs->confirm_answer = false;
        QVERIFY(!w.close());
        QCOMPARE(t.dialogs->confirmations.size(), 1);
        QVERIFY(w.isVisible() && w.exporter()->running());
        t.dialogs->confirm_answer = true;
        QSignalSpy cancelled(&w, &MainWindow::exportCancelled);
        QVERIFY(w.close());
        QVERIFY(cancelled.wait(30000));
        QVERIFY(QDir(out.path()).isEmpty());
        QVERIFY(w.close());  // nothing running: no question
        QCOMPARE(t.dialogs->confirmations.size(), 2);
    }

    void choicesAreRememberedPerScanByContent()
    {
        QTemporaryDir dir, copies;
        const QString first = writeSmallPhantom(dir.path(), QStringLiteral("a.mha"), 40);
        const QString other = writeSmallPhantom(dir.path(), QStringLiteral("b.mha"), 44);
        const QString copy = copies.filePath(QStringLiteral("renamed.mha"));
        QVERIFY(QFile::copy(first, copy));
        int chosen = 0;
        {
            TestWindow t;
            MainWindow& w = *t.window;
            QVERIFY(openAndWait(w, first));
            chosen = w.document()->suggestedThreshold() + 7;
            w.findChild<QSpinBox*>(QStringLiteral("thresholdSpin"))->setValue(chosen);
            auto* connectivity = w.findChild<QComboBox*>(QStringLiteral("connectivityCombo"));
            connectivity->setCurrentIndex(connectivity->findData(26));
            QVERIFY(openAndWait(w, other));  // a different scan starts from its own suggestion
            QCOMPARE(w.document()->threshold(), w.document()->suggestedThreshold());
        }
        TestWindow t;  // a new session, the same voxels under another name
        QVERIFY(openAndWait(*t.window, copy));
        QCOMPARE(t.window->document()->threshold(), chosen);
        QCOMPARE(t.window->document()->connectivity(), fp::Connectivity::TwentySix);
        AppSettings defaults;
        defaults.save();
    }

    void windowGeometryIsRestored()
    {
        {
            MainWindow w;
            w.show();
            QVERIFY(QTest::qWaitForWindowExposed(&w));
            w.resize(1111, 701);
            QTest::qWait(100);
            QVERIFY(w.close());
        }
        MainWindow again;
        QCOMPARE(again.size(), QSize(1111, 701));
    }

    void exportFolderIsChosenRememberedAndOpened()
    {
        TestWindow t;
        MainWindow& w = *t.window;
        QTemporaryDir dir, chosen;
        QVERIFY(openAndWait(w, writeSmallPhantom(dir.path(), QStringLiteral("scan.mha"))));
        t.dialogs->folder_answer = chosen.path();
        QTest::mouseClick(w.findChild<QPushButton*>(QStringLiteral("chooseFolderButton")), Qt::LeftButton);
        QCOMPARE(w.exporter()->folder(), chosen.path());
        QCOMPARE(AppSettings::load().export_folder, chosen.path());
        QVERIFY(exportAndWait(w));
        QVERIFY(QFile::exists(QDir(chosen.path()).filePath(exportFileBase(QStringLiteral("scan.mha")) + ".stl")));

        UrlCatcher catcher;
        QDesktopServices::setUrlHandler(QStringLiteral("file"), &catcher, "openUrl");
        auto* open = w.findChild<QPushButton*>(QStringLiteral("openFolderButton"));
        QVERIFY(open->isVisible());
        QTest::mouseClick(open, Qt::LeftButton);
        QDesktopServices::unsetUrlHandler(QStringLiteral("file"));
        QCOMPARE(catcher.urls.size(), 1);
        QCOMPARE(catcher.urls.front(), QUrl::fromLocalFile(chosen.path()));

        TestWindow again;  // the next session exports there too
        QCOMPARE(again.window->exporter()->folder(), chosen.path());
        AppSettings defaults;
        defaults.save();
    }
};

}  // namespace fp::app::test

using fp::app::test::MainWindowStateTest;
FP_APP_TEST(MainWindowStateTest);

#include "main_window_state_test.moc"
