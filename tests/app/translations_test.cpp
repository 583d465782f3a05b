// The window in German: with the German locale's translations installed, no English text is left anywhere in
// the main window (labels, buttons, group titles, menus, tooltips, accessible names), before and after an export,
// and the longer German texts still fit the layout.
#include <QAbstractButton>
#include <QAction>
#include <QComboBox>
#include <QGroupBox>
#include <QLabel>
#include <QMenu>
#include <QRegularExpression>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>
#include <QTextDocumentFragment>

#include "app/elided_label.h"
#include "app/export_controller.h"
#include "app/main_window.h"
#include "app/translations.h"
#include "app_test_support.h"

namespace fp::app::test {
namespace {

// Words that only English text has (case-sensitive; "Export", "Scan", "was" and "will" are German too).
const QRegularExpression kEnglish(QStringLiteral(
    "\\b(the|and|of|to|is|not|with|here|Open|Save|Quit|Cancel|File|Help|View|threshold|Threshold|print|"
    "Print|saved|Saved|Surface|Smoothing|below|above|piece|folder|Change|Reading|Finding)\\b"));

QString plain(QString text)
{
    if (Qt::mightBeRichText(text)) text = QTextDocumentFragment::fromHtml(text).toPlainText();
    return text.remove(u'&');
}

void collect(const QWidget* w, QStringList& texts)
{
    texts << w->toolTip() << w->accessibleName() << w->accessibleDescription() << w->statusTip();
    if (const auto* label = qobject_cast<const ElidedLabel*>(w)) texts << label->fullText();
    else if (const auto* l = qobject_cast<const QLabel*>(w)) texts << l->text();
    if (const auto* b = qobject_cast<const QAbstractButton*>(w)) texts << b->text();
    if (const auto* g = qobject_cast<const QGroupBox*>(w)) texts << g->title();
    if (const auto* c = qobject_cast<const QComboBox*>(w))
        for (int i = 0; i < c->count(); ++i) texts << c->itemText(i);
    if (const auto* m = qobject_cast<const QMenu*>(w)) texts << m->title();
    for (const QAction* a : w->actions()) texts << a->text() << a->toolTip() << a->statusTip();
    for (const QObject* o : w->children())
        if (const auto* child = qobject_cast<const QWidget*>(o)) collect(child, texts);
}

QStringList englishLeft(const MainWindow& w)
{
    QStringList texts{w.windowTitle()};
    collect(&w, texts);
    QStringList english;
    for (const QString& t : texts) {
        const QString p = plain(t);
        if (p.contains(kEnglish)) english << p;
    }
    english.removeDuplicates();
    return english;
}

}  // namespace

class TranslationsTest : public QObject {
    Q_OBJECT
private slots:
    void cleanup()
    {
        QLocale::setDefault(QLocale(QLocale::English));
        installTranslations(QLocale(QLocale::English));
    }

    void englishIsDetected()  // the check below would catch an untranslated window
    {
        TestWindow t;
        QVERIFY(!englishLeft(*t.window).isEmpty());
    }

    void germanWindowHasNoEnglishLeft()
    {
        QLocale::setDefault(QLocale(QLocale::German, QLocale::Germany));
        QVERIFY(installTranslations(QLocale(QLocale::German, QLocale::Germany)));
        TestWindow t;
        MainWindow& w = *t.window;
        QStringList english = englishLeft(w);
        QVERIFY2(english.isEmpty(), qPrintable(english.join(u'\n')));

        QTemporaryDir dir, out;
        QVERIFY(openAndWait(w, writeSmallPhantom(dir.path(), QStringLiteral("scan.mha"))));
        QVERIFY(waitForPrintMask(w));
        w.exporter()->setFolder(out.path());
        QSignalSpy finished(&w, &MainWindow::exportFinished);
        w.startExport();
        QVERIFY(finished.wait(60000));
        w.document()->setThreshold(w.document()->threshold() + 3);  // the "out of date" banner
        english = englishLeft(w);
        QVERIFY2(english.isEmpty(), qPrintable(english.join(u'\n')));
        QVERIFY2(!t.dialogs->result_texts.front().contains(kEnglish), qPrintable(t.dialogs->result_texts.front()));

        w.resize(1024, 700);
        // Late texts (the preview of the new threshold) relayout the side panel; under load that settles later.
        const bool settled = QTest::qWaitFor([&w] { return layoutProblems(w).isEmpty(); }, 3000);
        Q_UNUSED(settled);  // the check below says what is wrong when it did not
        const QStringList problems = layoutProblems(w);
        QVERIFY2(problems.isEmpty(), qPrintable(problems.join(u'\n')));
    }
};

}  // namespace fp::app::test

using fp::app::test::TranslationsTest;
FP_APP_TEST(TranslationsTest);

#include "translations_test.moc"
