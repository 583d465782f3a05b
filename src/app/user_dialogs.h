#pragma once
// Every question and message the main window puts to the user, behind one interface so tests can answer
// them without a modal dialog (the default shows QMessageBox / QFileDialog).
#include <QString>

class QWidget;

namespace fp::app {

class UserDialogs {
public:
    virtual ~UserDialogs() = default;
    /// A problem the user must read (e.g. the file could not be opened); returns when dismissed.
    virtual void showError(QWidget* parent, const QString& title, const QString& text) = 0;
    /// A result the user should see (e.g. where the STL went); may return before it is dismissed.
    virtual void showResult(QWidget* parent, const QString& title, const QString& text) = 0;
    /// Asks for a file to save to, starting at suggested_path. Empty when the user declines.
    virtual QString askSaveAs(QWidget* parent, const QString& reason, const QString& suggested_path) = 0;
};

/// The interactive implementation: a modal QMessageBox for errors, a window-modal one for results, QFileDialog.
class MessageBoxDialogs : public UserDialogs {
public:
    void showError(QWidget* parent, const QString& title, const QString& text) override;
    void showResult(QWidget* parent, const QString& title, const QString& text) override;
    QString askSaveAs(QWidget* parent, const QString& reason, const QString& suggested_path) override;
};

}  // namespace fp::app
