#pragma once
// Every question and message the main window puts to the user, behind one interface so tests can answer
// them without a modal dialog (the default shows QMessageBox / QFileDialog).
#include <QString>

#include "app/user_messages.h"

class QWidget;

namespace fp::app {

class UserDialogs {
public:
    virtual ~UserDialogs() = default;
    /// A problem the user must read (e.g. the file could not be opened); returns when dismissed. details, when
    /// not empty, sits behind a "Show Details…" button.
    virtual void showError(QWidget* parent, const QString& title, const QString& text, const QString& details) = 0;
    void showError(QWidget* parent, const QString& title, const QString& text) { showError(parent, title, text, {}); }
    void showError(QWidget* parent, const UserMessage& m) { showError(parent, m.title, m.text, m.details); }
    /// A result the user should see (e.g. where the STL went); may return before it is dismissed.
    virtual void showResult(QWidget* parent, const QString& title, const QString& text, const QString& details) = 0;
    void showResult(QWidget* parent, const QString& title, const QString& text) { showResult(parent, title, text, {}); }
    void showResult(QWidget* parent, const UserMessage& m) { showResult(parent, m.title, m.text, m.details); }
    /// Asks for a file to save to, starting at suggested_path. Empty when the user declines.
    virtual QString askSaveAs(QWidget* parent, const QString& reason, const QString& suggested_path) = 0;
    /// Asks whether to go ahead with something that loses work (quitting during an export): true to go ahead.
    virtual bool confirm(QWidget* parent, const QString& title, const QString& text, const QString& go_ahead) = 0;
    /// Asks for a folder, starting at start. Empty when the user declines.
    virtual QString askFolder(QWidget* parent, const QString& title, const QString& start) = 0;
    /// Asks for a file to open, starting at start, with a QFileDialog name filter. Empty when the user declines.
    virtual QString askOpenFile(QWidget* parent, const QString& title, const QString& start, const QString& filter) = 0;
};

/// The interactive implementation: a modal QMessageBox for errors, a window-modal one for results, QFileDialog.
class MessageBoxDialogs : public UserDialogs {
public:
    using UserDialogs::showError;
    using UserDialogs::showResult;
    void showError(QWidget* parent, const QString& title, const QString& text, const QString& details) override;
    void showResult(QWidget* parent, const QString& title, const QString& text, const QString& details) override;
    QString askSaveAs(QWidget* parent, const QString& reason, const QString& suggested_path) override;
    bool confirm(QWidget* parent, const QString& title, const QString& text, const QString& go_ahead) override;
    QString askFolder(QWidget* parent, const QString& title, const QString& start) override;
    QString askOpenFile(QWidget* parent, const QString& title, const QString& start, const QString& filter) override;
};

}  // namespace fp::app
