#pragma once
// Runs "Check print" by itself once the inputs have settled, so that the print summary, the 3D preview of the
// print and the mesh an export writes are ready before the user asks: kDelayMs after the preview's mask for the
// current inputs is installed or another print setting changes, when no check or export is running and the
// last check is not current (nor failed for these inputs). A check still running for inputs that have changed since is cancelled
// (the newest inputs win). The check's workers run below the GUI's priority (BackgroundTask).
#include <QObject>
#include <QTimer>

#include <optional>

#include "core/pipeline.h"

namespace fp::app {

class ExportController;
class PrintCheck;
class ScanDocument;

class AutomaticPrintCheck : public QObject {
    Q_OBJECT
public:
    /// How long the inputs must stay unchanged before a check starts.
    static constexpr int kDelayMs = 400;

    /// check and exporter must outlive this object.
    AutomaticPrintCheck(ScanDocument* document, PrintCheck* check, const ExportController* exporter,
                        QObject* parent = nullptr);

    bool enabled() const { return m_enabled; }
    /// Off: no check starts by itself (a running one is left to finish). On: one is scheduled.
    void setEnabled(bool enabled);
    /// A check is scheduled (the delay is running).
    bool pending() const { return m_timer.isActive(); }

signals:
    void enabledChanged(bool enabled);

private:
    void onInputsChanged();
    void startIfIdle();

    ScanDocument* m_document;
    PrintCheck* m_check;
    const ExportController* m_exporter;
    QTimer m_timer;
    bool m_enabled = true;
    // The inputs of the last check that failed (nothing to print, a cut that misses): not retried as they are.
    std::optional<std::pair<quint64, fp::PipelineOptions>> m_failed_for;
};

}  // namespace fp::app
