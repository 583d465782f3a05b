#include "app/print_check_panel.h"

#include <QCheckBox>
#include <QCoreApplication>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QVBoxLayout>

#include "app/automatic_print_check.h"
#include "app/export_controller.h"
#include "app/print_check.h"
#include "app/print_report_text.h"
#include "app/scan_document.h"
#include "app/stage_progress_widget.h"
#include "app/user_messages.h"

namespace fp::app {

PrintCheckPanel::PrintCheckPanel(ScanDocument* document, PrintCheck* check, ExportController* exporter, QWidget* parent)
    : QGroupBox(tr("Before you print"), parent), m_document(document), m_print_check(check), m_exporter(exporter)
{
    setObjectName(QStringLiteral("printCheckPanel"));
    auto* layout = new QVBoxLayout(this);
    layout->setSpacing(4);
    auto* row = new QHBoxLayout;
    m_check_button = new QPushButton(tr("Check print"), this);
    m_check_button->setObjectName(QStringLiteral("checkPrintButton"));
    m_check_button->setToolTip(tr("Build the print without saving it: size, filament, file size and thin parts"));
    m_cancel = new QPushButton(tr("Cancel"), this);
    m_cancel->setObjectName(QStringLiteral("cancelCheckButton"));
    m_cancel->setAccessibleName(tr("Cancel the print check"));
    m_cancel->hide();
    m_automatic_box = new QCheckBox(tr("Automatically"), this);
    m_automatic_box->setObjectName(QStringLiteral("automaticCheckBox"));
    m_automatic_box->setToolTip(tr("Check the print by itself whenever the settings rest, so that Export only "
                                   "has to save it"));
    m_automatic_box->hide();
    row->addWidget(m_check_button, 1);
    row->addWidget(m_cancel);
    row->addWidget(m_automatic_box);
    layout->addLayout(row);
    m_progress = new QProgressBar(this);
    m_progress->setObjectName(QStringLiteral("checkProgress"));
    m_progress->setRange(0, 100);
    m_progress->hide();
    layout->addWidget(m_progress);
    m_state = new QLabel(this);
    m_state->setObjectName(QStringLiteral("checkStateLabel"));
    m_state->setWordWrap(true);
    layout->addWidget(m_state);
    m_report = new QLabel(this);
    m_report->setObjectName(QStringLiteral("printReportLabel"));
    m_report->setWordWrap(true);
    m_report->setTextFormat(Qt::RichText);
    m_report->setTextInteractionFlags(Qt::TextBrowserInteraction);
    layout->addWidget(m_report);

    connect(m_check_button, &QPushButton::clicked, this, &PrintCheckPanel::startCheck);
    connect(m_cancel, &QPushButton::clicked, m_print_check, &PrintCheck::cancel);
    connect(m_report, &QLabel::linkActivated, this, &PrintCheckPanel::showThinPart);
    connect(m_print_check, &PrintCheck::started, this, &PrintCheckPanel::onStarted);
    connect(m_print_check, &PrintCheck::progressed, this, [this](const QString& stage, double fraction) {
        m_progress->setValue(static_cast<int>(fraction * 100.0));
        m_progress->setFormat(StageProgressWidget::stageTitle(stage) + QStringLiteral(" %p %"));
    });
    connect(m_print_check, &PrintCheck::finished, this, [this] {
        setRunning(false);
        m_shown_is_export = false;
        m_shown = std::shared_ptr<const fp::PrintReport>(m_print_check->result(), &m_print_check->result()->print.print);
        m_shown_options = m_print_check->result()->options;
        refresh();
    });
    connect(m_print_check, &PrintCheck::failed, this, [this](const QString& message) {
        setRunning(false);
        m_shown.reset();
        m_report->clear();
        m_state->setText(tr("The check failed: %1").arg(nothingToPrintReason(message)));
        m_state->setToolTip(message);
    });
    connect(m_print_check, &PrintCheck::cancelled, this, [this] {
        setRunning(false);
        refresh();
    });
    connect(m_exporter, &ExportController::finished, this, [this](const ExportOutcome& outcome) {
        m_shown_is_export = true;
        m_shown_file = {exportFormatOf(outcome.path), QFileInfo(outcome.path).size()};
        m_shown = std::make_shared<const fp::PrintReport>(outcome.print);
        m_shown_options = outcome.options;
        refresh();
    });
    connect(m_exporter, &ExportController::formatChanged, this, &PrintCheckPanel::refresh);
    connect(m_document, &ScanDocument::thresholdChanged, this, &PrintCheckPanel::refresh);
    for (auto signal : {&ScanDocument::optionsChanged, &ScanDocument::regionChanged, &ScanDocument::printSizeChanged,
                        &ScanDocument::baseCutChanged, &ScanDocument::printMaskChanged})
        connect(m_document, signal, this, &PrintCheckPanel::refresh);
    connect(m_document, &ScanDocument::volumeChanged, this, [this] {
        m_shown.reset();
        refresh();
    });
    refresh();
}

void PrintCheckPanel::setAutomatic(AutomaticPrintCheck* automatic)
{
    m_automatic = automatic;
    m_automatic_box->setChecked(automatic->enabled());
    m_automatic_box->show();
    connect(m_automatic_box, &QCheckBox::toggled, automatic, &AutomaticPrintCheck::setEnabled);
    connect(automatic, &AutomaticPrintCheck::enabledChanged, this, [this](bool enabled) {
        m_automatic_box->setChecked(enabled);
        refresh();
    });
    refresh();
}

void PrintCheckPanel::startCheck()
{
    if (m_print_check->running() || !m_document->hasVolume()) return;
    m_print_check->start();
}

void PrintCheckPanel::onStarted()
{
    m_progress->setValue(0);
    m_progress->setFormat(tr("Starting…"));
    setRunning(true);
    m_state->setText(tr("Building the print to check it; nothing is saved."));
}

void PrintCheckPanel::setRunning(bool running)
{
    m_progress->setVisible(running);
    m_cancel->setVisible(running);
    m_check_button->setEnabled(!running && m_document->hasVolume());
    m_check_button->setText(running ? tr("Checking…") : tr("Check print"));
}

void PrintCheckPanel::refresh()
{
    const bool running = m_print_check->running();
    m_check_button->setEnabled(!running && m_document->hasVolume());
    if (running) return;
    m_state->setToolTip({});
    if (!m_document->hasVolume()) {
        m_state->clear();
        m_report->clear();
        return;
    }
    if (!m_shown) {
        m_state->setText(m_automatic && m_automatic->enabled()
                             ? tr("The print is checked by itself when the settings rest: the size, the filament, "
                                  "the file size and any parts too thin to print, before you save.")
                             : tr("Check print shows the size, the filament, the file size and any parts too thin "
                                  "to print, before you save."));
        m_report->clear();
        settleLayout();
        return;
    }
    const bool stale = !samePrint(m_shown_options, m_document->pipelineOptions());
    m_state->setText(stale ? tr("Settings changed since this summary; check again.")
                     : m_shown_is_export ? tr("The file saved:")
                                         : tr("If you export now:"));
    m_report->setEnabled(!stale);
    m_report->setText(printReportHtml(*m_shown, 5, m_shown_is_export ? m_shown_file : SummaryFile{m_exporter->format(), -1}));
    settleLayout();
}

void PrintCheckPanel::settleLayout()
{
    // The report grows the side panel by several lines; lay it out now, not a round of posted events per layout
    // level later, each behind the views' (software GL) repaints, so the panel is never drawn squeezed.
    QCoreApplication::sendPostedEvents(nullptr, QEvent::LayoutRequest);
}

void PrintCheckPanel::showThinPart(const QString& link)
{
    if (!m_shown || !m_document->hasVolume() || !link.startsWith(QLatin1String("thin:"))) return;
    bool ok = false;
    const int index = link.mid(5).toInt(&ok);
    if (!ok || index < 0 || index >= static_cast<int>(m_shown->thin_parts.size())) return;
    m_document->setCursor(nearestVoxel(*m_document->volume(), m_shown->thin_parts[static_cast<size_t>(index)].scan_centroid_mm));
}

}  // namespace fp::app
