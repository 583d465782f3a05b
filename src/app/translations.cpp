#include "app/translations.h"

#include <QCoreApplication>
#include <QLibraryInfo>
#include <QLocale>
#include <QTranslator>

namespace fp::app {

bool installTranslations(const QLocale& locale)
{
    static QTranslator* qt_translator = nullptr;
    static QTranslator* app_translator = nullptr;
    for (QTranslator** t : {&qt_translator, &app_translator}) {
        if (*t) QCoreApplication::removeTranslator(*t);
        delete *t;
        *t = new QTranslator(QCoreApplication::instance());
    }
    if (qt_translator->load(locale, QStringLiteral("qtbase"), QStringLiteral("_"),
                            QLibraryInfo::path(QLibraryInfo::TranslationsPath)))
        QCoreApplication::installTranslator(qt_translator);
    const bool found =
        app_translator->load(locale, QStringLiteral("fetalprint"), QStringLiteral("_"), QStringLiteral(":/i18n"));
    if (found) QCoreApplication::installTranslator(app_translator);
    return found;
}

}  // namespace fp::app
