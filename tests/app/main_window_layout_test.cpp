// MainWindow at the sizes of a clinic desk (1024×700 netbook to 1920×1080), before and after an export: no two
// visible sibling widgets overlap, none is squeezed below its minimum or cut by its parent, and every label's
// text fits its width (font metrics). FETALPRINT_LAYOUT_SHOTS=DIR saves a grab of each state for looking at.
#include <QApplication>
#include <QComboBox>
#include <QDir>
#include <QFontMetrics>
#include <QPushButton>
#include <QScrollArea>
#include <QScrollBar>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>
#include <QWheelEvent>

#include "app/elided_label.h"
#include "app/export_controller.h"
#include "app/main_window.h"
#include "app_test_support.h"

namespace fp::app::test {
class MainWindowLayoutTest : public QObject {
    Q_OBJECT
private:
    void checkAtSizes(MainWindow& w, const QString& state)
    {
        const QSize sizes[] = {{1024, 700}, {1366, 768}, {1920, 1080}, w.minimumSize()};
        for (const QSize& size : sizes) {
            w.resize(size);
            QTest::qWait(150);
            QCOMPARE(w.size(), size);
            const QString shots = qEnvironmentVariable("FETALPRINT_LAYOUT_SHOTS");
            if (!shots.isEmpty()) {
                QDir().mkpath(shots);
                w.grab().save(QDir(shots).filePath(QStringLiteral("%1-%2x%3.png").arg(state).arg(size.width()).arg(size.height())));
            }
            const QStringList problems = layoutProblems(w);
            const QString where = QStringLiteral("%1 at %2×%3").arg(state).arg(size.width()).arg(size.height());
            QVERIFY2(problems.isEmpty(), qPrintable(where + QStringLiteral(":\n") + problems.join(u'\n')));
        }
    }

private slots:
    void minimumSizeFitsASmallLaptop()
    {
        TestWindow t;
        const QSize min = t.window->minimumSize().expandedTo(t.window->minimumSizeHint());
        QVERIFY2(min.width() <= 1024 && min.height() <= 700 - 40,  // 1280×720 with a panel and a title bar
                 qPrintable(QStringLiteral("%1×%2").arg(min.width()).arg(min.height())));
    }

    void nothingOverlapsOrIsCutBeforeAndAfterAnExport()
    {
        TestWindow t;
        MainWindow& w = *t.window;
        QTemporaryDir scans, out;
        QVERIFY(openAndWait(w, writeSmallPhantom(scans.path(), QStringLiteral("clinic-scan-with-a-long-name-week-24.mha"))));
        QVERIFY(waitForPrintMask(w));
        checkAtSizes(w, QStringLiteral("before"));
        if (QTest::currentTestFailed()) return;

        w.exporter()->setFolder(out.path());
        QSignalSpy finished(&w, &MainWindow::exportFinished);
        w.startExport();
        QVERIFY2(finished.wait(60000), qPrintable(t.dialogs->errors.join(u'\n') + t.dialogs->save_as_reasons.join(u'\n')));
        QTest::qWait(200);
        checkAtSizes(w, QStringLiteral("after"));
        // The long "saved" line in the status bar is elided at a word, not cut.
        auto* message = w.findChild<ElidedLabel*>(QStringLiteral("messageLabel"));
        QVERIFY(message->fullText().startsWith(QStringLiteral("Saved ")));
        QVERIFY(message->text() == message->fullText() || message->text().endsWith(QStringLiteral("…")));
    }

    // The wheel over a setting in the side panel scrolls the panel; the setting changes only once it has focus.
    void wheelOverASettingScrollsThePanelInstead()
    {
        TestWindow t;
        MainWindow& w = *t.window;
        w.resize(1024, 700);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        auto* scroll = w.findChild<QScrollArea*>(QStringLiteral("sidePanelScroll"));
        auto* smoothing = w.findChild<QComboBox*>(QStringLiteral("smoothingCombo"));
        QVERIFY(scroll && smoothing);
        scroll->ensureWidgetVisible(smoothing, 0, 0);
        QTest::qWait(50);
        const int index = smoothing->currentIndex();
        const int position = scroll->verticalScrollBar()->value();
        QVERIFY(position < scroll->verticalScrollBar()->maximum());
        const auto wheelDown = [&] {
            const QPoint at = smoothing->rect().center();
            QWheelEvent wheel(at, smoothing->mapToGlobal(at), QPoint(), QPoint(0, -120), Qt::NoButton, Qt::NoModifier,
                              Qt::NoScrollPhase, false);
            QApplication::sendEvent(smoothing, &wheel);
        };
        wheelDown();
        QCOMPARE(smoothing->currentIndex(), index);
        QVERIFY(scroll->verticalScrollBar()->value() > position);
        QCOMPARE(smoothing->focusPolicy(), Qt::StrongFocus);
        w.activateWindow();
        QVERIFY(QTest::qWaitForWindowActive(&w));
        smoothing->setFocus();
        QVERIFY(smoothing->hasFocus());
        wheelDown();
        QVERIFY(smoothing->currentIndex() != index);  // focused: the wheel is the setting's
    }

    void elisionCutsAtAWord()
    {
        const QFontMetrics fm(QApplication::font());
        const QString text = QStringLiteral("Saved scan.stl (89.5 × 88.1 × 133.6 mm); it passed the print check.");
        QCOMPARE(elideAtWord(fm, text, fm.horizontalAdvance(text)), text);
        const QString cut = elideAtWord(fm, text, fm.horizontalAdvance(text) / 2);
        QVERIFY2(cut.endsWith(QStringLiteral("…")) && fm.horizontalAdvance(cut) <= fm.horizontalAdvance(text) / 2,
                 qPrintable(cut));
        const QString head = cut.chopped(1);
        QVERIFY2(text.startsWith(head) && (text.at(head.size()).isSpace() || text.at(head.size()).isPunct()),
                 qPrintable(cut));
    }
};

}  // namespace fp::app::test

using fp::app::test::MainWindowLayoutTest;
FP_APP_TEST(MainWindowLayoutTest);

#include "main_window_layout_test.moc"
