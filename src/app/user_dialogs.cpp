#include "app/user_dialogs.h"

#include <QFileDialog>
#include <QMessageBox>
#include <QPushButton>

namespace fp::app {

void MessageBoxDialogs::showError(QWidget* parent, const QString& title, const QString& text, const QString& details)
{
    QMessageBox box(QMessageBox::Warning, title, text, QMessageBox::Ok, parent);
    box.setObjectName(QStringLiteral("errorBox"));
    if (!details.isEmpty()) box.setDetailedText(details);
    box.exec();
}

void MessageBoxDialogs::showResult(QWidget* parent, const QString& title, const QString& text, const QString& details)
{
    auto* box = new QMessageBox(QMessageBox::Information, title, text, QMessageBox::Ok, parent);
    box->setAttribute(Qt::WA_DeleteOnClose);
    box->setTextInteractionFlags(Qt::TextSelectableByMouse);
    box->setObjectName(QStringLiteral("exportResultBox"));
    if (!details.isEmpty()) box->setDetailedText(details);
    box->open();
}

QString MessageBoxDialogs::askSaveAs(QWidget* parent, const QString& reason, const QString& suggested_path)
{
    const auto answer = QMessageBox::question(parent, QObject::tr("Choose where to save"),
                                              reason + QLatin1Char(' ') + QObject::tr("Save the STL somewhere else?"),
                                              QMessageBox::Save | QMessageBox::Cancel, QMessageBox::Save);
    if (answer != QMessageBox::Save) return {};
    return QFileDialog::getSaveFileName(parent, QObject::tr("Save STL as"), suggested_path,
                                        QObject::tr("STL files (*.stl)"));
}

bool MessageBoxDialogs::confirm(QWidget* parent, const QString& title, const QString& text, const QString& go_ahead)
{
    QMessageBox box(QMessageBox::Question, title, text, QMessageBox::NoButton, parent);
    QPushButton* yes = box.addButton(go_ahead, QMessageBox::DestructiveRole);
    QPushButton* no = box.addButton(QMessageBox::Cancel);
    box.setDefaultButton(no);
    box.exec();
    return box.clickedButton() == yes;
}

QString MessageBoxDialogs::askFolder(QWidget* parent, const QString& title, const QString& start)
{
    return QFileDialog::getExistingDirectory(parent, title, start);
}

QString MessageBoxDialogs::askOpenFile(QWidget* parent, const QString& title, const QString& start, const QString& filter)
{
    return QFileDialog::getOpenFileName(parent, title, start, filter);
}

}  // namespace fp::app
