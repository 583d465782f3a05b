#pragma once
// What the user reads when something happens: one plain line saying what happened and what to do, and the
// technical detail (file, field, value, renderer, topology) kept apart for a "Details" disclosure.
#include <QString>

namespace fp::app {

struct ExportOutcome;

struct UserMessage {
    QString title;
    QString text;     ///< one or two plain sentences: what happened, what to do
    QString details;  ///< the technical detail; may be empty
};

/// Why a scan could not be opened, from the file's state on disk and the reader's one-line error.
/// still_open: the name of the scan that stays loaded, or empty.
UserMessage openFailedMessage(const QString& path, const QString& technical, const QString& still_open);
/// Why an export made no file, from the pipeline's one-line error (threshold too high or too low, check failed).
UserMessage exportFailedMessage(const QString& technical);
/// The success message: where the file is, its print size and that it passed the print check.
UserMessage exportSucceededMessage(const ExportOutcome& outcome);
/// The reason nothing would print at the current settings, in plain words, from the print-mask preview's error.
QString nothingToPrintReason(const QString& technical);
/// Why folder cannot take the STL: it does not exist, is not a folder, or is not writable. Empty when it can.
QString folderProblem(const QString& folder);

}  // namespace fp::app
