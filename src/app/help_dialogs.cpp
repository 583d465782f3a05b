#include "app/help_dialogs.h"

#include <QCoreApplication>
#include <QDialog>
#include <QDialogButtonBox>
#include <QFile>
#include <QLocale>
#include <QMessageBox>
#include <QTextBrowser>
#include <QVBoxLayout>

#include <zlib.h>

namespace fp::app {

struct HelpDialogs {
    Q_DECLARE_TR_FUNCTIONS(HelpDialogs)
};

namespace {

// The page for the UI language if there is one (how_to_print_de.html), else the English one.
QString howToPage()
{
    const QString localized = QStringLiteral(":/help/how_to_print_%1.html").arg(QLocale().name().section(u'_', 0, 0));
    return QFile::exists(localized) ? localized : QStringLiteral(":/help/how_to_print.html");
}

}  // namespace

QString aboutText()
{
    const QString row = QStringLiteral("<tr><td>%1</td><td>%2</td><td>%3</td></tr>");
    QString libraries = row.arg(HelpDialogs::tr("Qt (Core, GUI, Widgets, OpenGL, Concurrent)"),
                                QString::fromLatin1(qVersion()), HelpDialogs::tr("LGPL 3.0"));
    libraries += row.arg(HelpDialogs::tr("zlib"), QString::fromLatin1(zlibVersion()), HelpDialogs::tr("zlib license"));
    libraries += row.arg(HelpDialogs::tr("OpenGL driver (Mesa or the graphics card's)"), HelpDialogs::tr("at run time"),
                         HelpDialogs::tr("MIT (Mesa)"));
    libraries += row.arg(HelpDialogs::tr("GNU C++ library"), QStringLiteral(__VERSION__),
                         HelpDialogs::tr("GPL 3.0 with the runtime exception"));
    return HelpDialogs::tr("<h3>FetalPrint %1</h3>"
                           "<p>Turns a fetal 3D ultrasound scan into a model for a 3D printer.</p>"
                           "<p>Libraries:</p><table cellspacing='6'>%2</table>")
        .arg(QCoreApplication::applicationVersion().toHtmlEscaped(), libraries);
}

void showHowToPrint(QWidget* parent)
{
    auto* existing = parent->findChild<QDialog*>(QStringLiteral("howToPrintDialog"));
    if (existing) {
        existing->show();
        existing->raise();
        existing->activateWindow();
        return;
    }
    auto* dialog = new QDialog(parent);
    dialog->setObjectName(QStringLiteral("howToPrintDialog"));
    dialog->setWindowTitle(HelpDialogs::tr("How to make a print"));
    auto* layout = new QVBoxLayout(dialog);
    auto* browser = new QTextBrowser(dialog);
    browser->setObjectName(QStringLiteral("howToPrintBrowser"));
    browser->setAccessibleName(HelpDialogs::tr("How to make a print"));
    browser->setOpenExternalLinks(true);
    browser->setSource(QUrl(QStringLiteral("qrc") + howToPage()));
    layout->addWidget(browser);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close, dialog);
    QObject::connect(buttons, &QDialogButtonBox::rejected, dialog, &QDialog::close);
    layout->addWidget(buttons);
    dialog->resize(760, 640);
    dialog->show();
}

void showAbout(QWidget* parent)
{
    QMessageBox::about(parent, HelpDialogs::tr("About FetalPrint"), aboutText());
}

}  // namespace fp::app
