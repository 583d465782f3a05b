#include "app/automatic_print_check.h"

#include "app/export_controller.h"
#include "app/print_check.h"
#include "app/scan_document.h"

namespace fp::app {

AutomaticPrintCheck::AutomaticPrintCheck(ScanDocument* document, PrintCheck* check, const ExportController* exporter,
                                         QObject* parent)
    : QObject(parent), m_document(document), m_check(check), m_exporter(exporter)
{
    m_timer.setSingleShot(true);
    m_timer.setInterval(kDelayMs);
    connect(&m_timer, &QTimer::timeout, this, &AutomaticPrintCheck::startIfIdle);
    for (auto signal : {&ScanDocument::volumeChanged, &ScanDocument::voxelsChanged, &ScanDocument::optionsChanged,
                        &ScanDocument::regionChanged, &ScanDocument::printSizeChanged, &ScanDocument::baseCutChanged,
                        &ScanDocument::printMaskChanged})
        connect(m_document, signal, this, &AutomaticPrintCheck::onInputsChanged);
    connect(m_document, &ScanDocument::thresholdChanged, this, &AutomaticPrintCheck::onInputsChanged);
    // A check or export that ends leaves the machine idle: look again (the inputs may have moved meanwhile).
    for (auto signal : {&PrintCheck::finished, &PrintCheck::cancelled})
        connect(m_check, signal, this, &AutomaticPrintCheck::onInputsChanged);
    connect(m_check, &PrintCheck::failed, this, [this] {
        m_failed_for.emplace(m_document->volumeGeneration(), m_document->pipelineOptions());
    });
    connect(m_exporter, &ExportController::finished, this, &AutomaticPrintCheck::onInputsChanged);
    connect(m_exporter, &ExportController::cancelled, this, &AutomaticPrintCheck::onInputsChanged);
}

void AutomaticPrintCheck::setEnabled(bool enabled)
{
    if (enabled == m_enabled) return;
    m_enabled = enabled;
    if (enabled) m_timer.start();
    else m_timer.stop();
    emit enabledChanged(enabled);
}

void AutomaticPrintCheck::onInputsChanged()
{
    if (!m_enabled) return;
    // A check for inputs that are no longer the document's is wasted work on the cores the preview needs.
    if (m_check->running() && !m_check->runningForCurrentInputs()) m_check->cancel();
    m_timer.start();
}

void AutomaticPrintCheck::startIfIdle()
{
    if (!m_enabled || !m_document->hasVolume() || m_check->running() || m_exporter->running() ||
        m_check->currentResult())
        return;
    if (m_failed_for && m_failed_for->first == m_document->volumeGeneration() &&
        samePrint(m_failed_for->second, m_document->pipelineOptions()))
        return;
    // Only on the preview's mask: the check then meshes it instead of segmenting again, and a threshold still
    // being dragged (no mask for it yet) starts nothing. printMaskChanged() schedules the next look.
    if (!m_document->printSegmentationFor(m_document->pipelineOptions())) return;
    m_check->start();
}

}  // namespace fp::app
