#pragma once
// The user interface in the system's language: FetalPrint's own translations (ui/translations/*.ts, built with
// lrelease and embedded under :/i18n) and Qt's (qtbase_*.qm from Debian's qt6-translations-l10n).
class QLocale;

namespace fp::app {

/// Installs FetalPrint's and Qt's translators for locale on the running application, replacing any installed
/// before. English needs none; a language without a translation stays English. Returns whether FetalPrint's own
/// translation was found.
bool installTranslations(const QLocale& locale);

}  // namespace fp::app
