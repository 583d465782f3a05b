#pragma once
// The Help menu's windows: "How to make a print" (an illustrated page from the resources, F1) and About with
// the versions and licenses of FetalPrint's libraries.
#include <QString>

class QWidget;

namespace fp::app {

/// The About text (rich text): FetalPrint's version, and each linked library's version and license.
QString aboutText();
/// Opens (or raises) the non-modal "How to make a print" window over parent.
void showHowToPrint(QWidget* parent);
/// The modal About box.
void showAbout(QWidget* parent);

}  // namespace fp::app
