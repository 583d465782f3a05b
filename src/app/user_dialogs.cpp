#include "app/user_dialogs.h"

#include <QFileDialog>
#include <QMessageBox>

namespace fp::app {

void MessageBoxDialogs::showError(QWidget* parent, const QString& title, const QString& text)
{
    QMessageBox::warning(parent, title, text);
}

void MessageBoxDialogs::showResult(QWidget* parent, const QString& title, const QString& text)
{
    auto* box = new QMessageBox(QMessageBox::Information, title, text, QMessageBox::Ok, parent);
    box->setAttribute(Qt::WA_DeleteOnClose);
    box->setTextInteractionFlags(Qt::TextSelectableByMouse);
    box->setObjectName(QStringLiteral("exportResultBox"));
    box->open();
}

QString MessageBoxDialogs::askSaveAs(QWidget* parent, const QString& reason, const QString& suggested_path)
{
    const auto answer = QMessageBox::question(parent, QObject::tr("Choose where to save"),
                                              reason + QObject::tr("\n\nSave the STL somewhere else?"),
                                              QMessageBox::Save | QMessageBox::Cancel, QMessageBox::Save);
    if (answer != QMessageBox::Save) return {};
    return QFileDialog::getSaveFileName(parent, QObject::tr("Save STL as"), suggested_path,
                                        QObject::tr("STL files (*.stl)"));
}

}  // namespace fp::app
