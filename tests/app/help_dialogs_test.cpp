// The Help menu: F1 opens the illustrated "How to make a print" page (its pictures load from the resources), and
// About names the versions and licenses of Qt and zlib as linked.
#include <QAction>
#include <QDialog>
#include <QTest>
#include <QTextBrowser>

#include <zlib.h>

#include "app/help_dialogs.h"
#include "app/main_window.h"
#include "app_test_support.h"

namespace fp::app::test {

class HelpDialogsTest : public QObject {
    Q_OBJECT
private slots:
    void f1OpensTheIllustratedHowTo()
    {
        TestWindow t;
        MainWindow& w = *t.window;
        w.activateWindow();
        QVERIFY(QTest::qWaitForWindowActive(&w));
        QTest::keyClick(&w, Qt::Key_F1);
        auto* dialog = w.findChild<QDialog*>(QStringLiteral("howToPrintDialog"));
        QVERIFY(dialog && dialog->isVisible());
        auto* browser = dialog->findChild<QTextBrowser*>(QStringLiteral("howToPrintBrowser"));
        const QString text = browser->toPlainText();
        for (const char* step : {"Open the scan", "Set the threshold", "Export the STL", "Print"})
            QVERIFY2(text.contains(QLatin1String(step)), step);
        for (const char* picture : {"threshold.png", "export.png"}) {
            const QVariant image = browser->document()->resource(QTextDocument::ImageResource,
                                                                 QUrl(QString::fromLatin1(picture)));
            QVERIFY2(image.isValid() && !image.value<QImage>().isNull(), picture);
        }
        QTest::keyClick(&w, Qt::Key_F1);  // a second F1 raises the same window
        QCOMPARE(w.findChildren<QDialog*>(QStringLiteral("howToPrintDialog")).size(), 1);
        dialog->close();
    }

    void aboutNamesVersionsAndLicenses()
    {
        const QString text = aboutText();
        QVERIFY2(text.contains(QString::fromLatin1(qVersion())) && text.contains(QStringLiteral("LGPL")), qPrintable(text));
        QVERIFY2(text.contains(QString::fromLatin1(zlibVersion())) && text.contains(QStringLiteral("zlib license")),
                 qPrintable(text));
        QVERIFY2(text.contains(QStringLiteral(FETALPRINT_VERSION_FOR_TESTS)), qPrintable(text));
    }
};

}  // namespace fp::app::test

using fp::app::test::HelpDialogsTest;
FP_APP_TEST(HelpDialogsTest);

#include "help_dialogs_test.moc"
