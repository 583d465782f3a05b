#pragma once
// The "Before you print" panel: Check print runs the export's mesh stages without saving (PrintCheck), with
// progress and Cancel, then shows the print summary (size, volume, PLA, triangles, file size, base, support) and
// the thin parts as a warning, each with a Show link that moves the crosshair there. Marked out of date when a
// setting changes; after an export it shows the summary of the file saved. "Automatically" (on by default,
// remembered) lets AutomaticPrintCheck run the check whenever the settings rest.
#include <QGroupBox>

#include <memory>

#include "app/print_report_text.h"
#include "core/pipeline.h"

class QCheckBox;
class QLabel;
class QProgressBar;
class QPushButton;

namespace fp::app {

class AutomaticPrintCheck;
class ExportController;
class PrintCheck;
class ScanDocument;
struct ExportOutcome;

class PrintCheckPanel : public QGroupBox {
    Q_OBJECT
public:
    PrintCheckPanel(ScanDocument* document, PrintCheck* check, ExportController* exporter, QWidget* parent = nullptr);

    /// Shows the "Automatically" box, which switches automatic; automatic must outlive the panel.
    void setAutomatic(AutomaticPrintCheck* automatic);

    QPushButton* checkButton() const { return m_check_button; }
    QCheckBox* automaticBox() const { return m_automatic_box; }
    QPushButton* cancelButton() const { return m_cancel; }
    QLabel* reportLabel() const { return m_report; }
    QLabel* stateLabel() const { return m_state; }

private:
    void startCheck();
    void onStarted();
    void showReport(const fp::PrintReport& report, const QString& heading);
    void showThinPart(const QString& link);
    void refresh();
    void setRunning(bool running);
    void settleLayout();

    ScanDocument* m_document;
    PrintCheck* m_print_check;
    ExportController* m_exporter;
    QPushButton* m_check_button = nullptr;
    QPushButton* m_cancel = nullptr;
    QCheckBox* m_automatic_box = nullptr;
    AutomaticPrintCheck* m_automatic = nullptr;
    QProgressBar* m_progress = nullptr;
    QLabel* m_state = nullptr;
    QLabel* m_report = nullptr;
    std::shared_ptr<const fp::PrintReport> m_shown;  // the report in m_report (its thin parts' links)
    fp::PipelineOptions m_shown_options;  // what m_shown was made with
    bool m_shown_is_export = false;
    SummaryFile m_shown_file;  // when m_shown is an export's: the file it saved
};

}  // namespace fp::app
