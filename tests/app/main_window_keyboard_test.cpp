// The whole flow with the keyboard only: Ctrl+O opens a scan, Tab reaches the threshold, the arrow keys move it,
// Ctrl+E exports; every control has an accessible name, and the focused slice view's frame is highlighted.
#include <QAbstractButton>
#include <QAbstractSlider>
#include <QAbstractSpinBox>
#include <QComboBox>
#include <QFrame>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>

#include "app/export_controller.h"
#include "app/main_window.h"
#include "app/slice_view.h"
#include "app_test_support.h"

namespace fp::app::test {

class MainWindowKeyboardTest : public QObject {
    Q_OBJECT
private slots:
    void openThresholdExportWithKeysOnly()
    {
        TestWindow t;
        MainWindow& w = *t.window;
        QTemporaryDir dir, out;
        t.dialogs->open_answer = writeSmallPhantom(dir.path(), QStringLiteral("keys.mha"));
        w.exporter()->setFolder(out.path());
        w.activateWindow();
        QVERIFY(QTest::qWaitForWindowActive(&w));

        QSignalSpy loaded(&w, &MainWindow::volumeLoaded);
        QTest::keyClick(&w, Qt::Key_O, Qt::ControlModifier);
        QVERIFY(loaded.wait(20000));
        QVERIFY(waitForPrintMask(w));
        const int suggested = w.document()->threshold();

        QWidget* slider = w.findChild<QWidget*>(QStringLiteral("thresholdSlider"));
        for (int tab = 0; tab < 30 && QApplication::focusWidget() != slider; ++tab)
            QTest::keyClick(QApplication::focusWidget() ? QApplication::focusWidget() : &w, Qt::Key_Tab);
        QCOMPARE(QApplication::focusWidget(), slider);
        for (int i = 0; i < 3; ++i) QTest::keyClick(slider, Qt::Key_Right);
        QCOMPARE(w.document()->threshold(), suggested + 3);
        QVERIFY(waitForPrintMask(w));

        QSignalSpy finished(&w, &MainWindow::exportFinished);
        QTest::keyClick(slider, Qt::Key_E, Qt::ControlModifier);
        QVERIFY(finished.wait(60000));
        QVERIFY(finished.front().at(0).toString().startsWith(out.path()));
    }

    void everyControlHasAnAccessibleName()
    {
        TestWindow t;
        QStringList unnamed;
        for (QWidget* c : t.window->findChildren<QWidget*>()) {
            const bool control = qobject_cast<QAbstractButton*>(c) || qobject_cast<QAbstractSlider*>(c) ||
                                 qobject_cast<QAbstractSpinBox*>(c) || qobject_cast<QComboBox*>(c) ||
                                 qobject_cast<SliceView*>(c);
            // The window's own controls (named in ui/main_window.ui); Qt's scroll bars are named by Qt.
            if (!control || c->objectName().isEmpty() || c->objectName().startsWith(QLatin1String("qt_")) ||
                !c->isVisibleTo(t.window.get()))
                continue;
            const auto* button = qobject_cast<QAbstractButton*>(c);
            if (c->accessibleName().isEmpty() && !(button && !button->text().isEmpty()))
                unnamed << c->objectName();
        }
        QVERIFY2(unnamed.isEmpty(), qPrintable(unnamed.join(QStringLiteral(", "))));
    }

    void focusedViewIsHighlighted()
    {
        TestWindow t;
        MainWindow& w = *t.window;
        w.activateWindow();
        QVERIFY(QTest::qWaitForWindowActive(&w));
        auto* frame = w.findChild<QFrame*>(QStringLiteral("axialFrame"));
        w.findChild<QWidget*>(QStringLiteral("thresholdSlider"))->setFocus(Qt::TabFocusReason);
        QTRY_VERIFY(!frame->property("keyboardFocus").toBool());
        w.sliceView(SliceAxis::Axial)->setFocus(Qt::TabFocusReason);
        QTRY_VERIFY(frame->property("keyboardFocus").toBool());
        w.sliceView(SliceAxis::Coronal)->setFocus(Qt::TabFocusReason);
        QTRY_VERIFY(!frame->property("keyboardFocus").toBool());
    }
};

}  // namespace fp::app::test

using fp::app::test::MainWindowKeyboardTest;
FP_APP_TEST(MainWindowKeyboardTest);

#include "main_window_keyboard_test.moc"
