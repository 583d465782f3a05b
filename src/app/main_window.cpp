#include "app/main_window.h"

#include <QApplication>
#include <QCloseEvent>
#include <QDesktopServices>
#include <QDir>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFileInfo>
#include <QLabel>
#include <QMenuBar>
#include <QMimeData>
#include <QProgressBar>
#include <QScrollBar>
#include <QSettings>
#include <QStatusBar>
#include <QStyle>
#include <QTimer>
#include <QUrl>

#include "app/automatic_print_check.h"
#include "app/elided_label.h"
#include "app/export_controller.h"
#include "app/export_format_combo.h"
#include "app/export_naming.h"
#include "app/help_dialogs.h"
#include "app/print_check.h"
#include "app/print_check_panel.h"
#include "app/print_mask_preview.h"
#include "app/print_prep_panel.h"
#include "app/region_editor.h"
#include "app/scan_panel.h"
#include "app/scan_memory.h"
#include "app/user_dialogs.h"
#include "app/volume_textures.h"
#include "app/voxel_source.h"
#include "app/wheel_guard.h"
#include "core/io/volume_reader.h"
#include "ui_main_window.h"

#include <algorithm>

namespace fp::app {
namespace {

// A view's title: its identity colour (the colour of the crosshair line that marks its slice elsewhere) and text.
QString viewTitle(const QColor& colour, const QString& text)
{
    return QStringLiteral("<span style='color:%1'>&#9632;</span>&nbsp;<b>%2</b>").arg(colour.name(), text.toHtmlEscaped());
}

const QColor kPreviewColour(0xf0, 0xc0, 0x90);

QString swatch(const QString& colour, const QString& text)
{
    return QStringLiteral("<span style='background:%1'>&nbsp;&nbsp;&nbsp;&nbsp;</span>&nbsp;%2").arg(colour, text);
}

const QString kGeometryKey = QStringLiteral("window/geometry");
constexpr int kRememberDelayMs = 500;

}  // namespace

struct MainWindow::LoadResult {
    std::shared_ptr<const fp::Volume> volume;
    QString key;
};

MainWindow::MainWindow(QWidget* parent)
    : QMainWindow(parent),
      m_ui(std::make_unique<Ui::MainWindow>()),
      m_document(new ScanDocument(this)),
      m_textures(std::make_shared<VolumeTextures>(m_document)),
      m_preview(new PrintMaskPreview(m_document, this)),
      m_exporter(new ExportController(m_document, this)),
      m_load_task(new BackgroundTask(this)),
      m_dialogs(std::make_unique<MessageBoxDialogs>()),
      m_settings(AppSettings::load())
{
    m_ui->setupUi(this);
    m_remember_timer = new QTimer(this);
    m_remember_timer->setSingleShot(true);
    m_remember_timer->setInterval(kRememberDelayMs);
    connect(m_remember_timer, &QTimer::timeout, this, &MainWindow::rememberChoices);
    if (qEnvironmentVariableIsEmpty("FETALPRINT_EXPORT_DIR") && !m_settings.export_folder.isEmpty())
        m_exporter->setFolder(m_settings.export_folder);
    setUpViews();
    setUpSidePanel();
    setUpStatusBar();
    setUpMenus();
    setUpPrintPreparation();
    setUpScanPanel();
    fitSidePanel();
    onVolumeChanged();
    updateBusy();
    restoreGeometry(QSettings().value(kGeometryKey).toByteArray());
    // A visible keyboard focus on the GL views too: their frame is drawn in the highlight colour.
    for (QFrame* frame : {m_ui->axialFrame, m_ui->coronalFrame, m_ui->sagittalFrame, m_ui->previewFrame})
        frame->setStyleSheet(QStringLiteral("QFrame#%1[keyboardFocus=\"true\"] { border: 2px solid palette(highlight); }")
                                 .arg(frame->objectName()));
    connect(qApp, &QApplication::focusChanged, this, [this](QWidget*, QWidget* now) {
        for (QFrame* frame : {m_ui->axialFrame, m_ui->coronalFrame, m_ui->sagittalFrame, m_ui->previewFrame}) {
            const bool focused = now && frame->isAncestorOf(now) && !qobject_cast<QSlider*>(now);
            if (frame->property("keyboardFocus").toBool() == focused) continue;
            frame->setProperty("keyboardFocus", focused);
            frame->style()->unpolish(frame);
            frame->style()->polish(frame);
        }
    });
}

MainWindow::~MainWindow() = default;

SliceView* MainWindow::sliceView(SliceAxis axis) const
{
    switch (axis) {
    case SliceAxis::Axial: return m_ui->axialView;
    case SliceAxis::Coronal: return m_ui->coronalView;
    case SliceAxis::Sagittal: return m_ui->sagittalView;
    }
    return nullptr;
}

MeshView* MainWindow::meshView() const { return m_ui->previewView; }

void MainWindow::setDialogs(std::unique_ptr<UserDialogs> dialogs) { m_dialogs = std::move(dialogs); }

void MainWindow::setUpViews()
{
    const std::pair<SliceAxis, QSlider*> sliders[] = {{SliceAxis::Axial, m_ui->axialSlider},
                                                      {SliceAxis::Coronal, m_ui->coronalSlider},
                                                      {SliceAxis::Sagittal, m_ui->sagittalSlider}};
    for (const auto& [axis, slider] : sliders) {
        SliceView* view = sliceView(axis);
        view->setAxis(axis);
        view->setDocument(m_document, m_textures);
        connect(view, &SliceView::hovered, this, [this](std::optional<Voxel> voxel) {
            m_hovered = voxel;
            showVoxelInfo(voxel);
        });
        connect(slider, &QSlider::valueChanged, m_document, [this, a = axis](int v) { m_document->setSlice(a, v); });
    }
    m_ui->previewTitle->setText(viewTitle(kPreviewColour, tr("3D preview")));
    connect(m_document, &ScanDocument::volumeChanged, this, &MainWindow::onVolumeChanged);
    connect(m_document, &ScanDocument::cursorChanged, this, &MainWindow::onCursorChanged);
    connect(m_document, &ScanDocument::meshChanged, this, [this] { meshView()->setMesh(m_document->mesh()); });
    connect(m_ui->resetViewsAction, &QAction::triggered, this, [this] {
        for (SliceAxis a : {SliceAxis::Axial, SliceAxis::Coronal, SliceAxis::Sagittal}) sliceView(a)->resetView();
    });
}

void MainWindow::setUpSidePanel()
{
    Ui::MainWindow& ui = *m_ui;
    connect(ui.thresholdSlider, &QSlider::valueChanged, m_document, &ScanDocument::setThreshold);
    connect(ui.thresholdSpin, &QSpinBox::valueChanged, m_document, &ScanDocument::setThreshold);
    connect(ui.histogram, &HistogramWidget::thresholdPicked, m_document, &ScanDocument::setThreshold);
    connect(ui.autoThresholdButton, &QPushButton::clicked, this,
            [this] { m_document->setThreshold(m_document->suggestedThreshold()); });
    connect(m_document, &ScanDocument::thresholdChanged, this, [this](int t) {
        m_ui->thresholdSlider->setValue(t);
        m_ui->thresholdSpin->setValue(t);
        m_ui->histogram->setThreshold(t);
        m_nothing_to_print.clear();
        refreshVoxelInfo();
        updatePreviewStale();
        updateBusy();
        m_remember_timer->start();
    });
    connect(m_document, &ScanDocument::optionsChanged, this, [this] {
        updatePreviewStale();
        m_remember_timer->start();
    });
    connect(m_preview, &PrintMaskPreview::failed, this, [this](const QString& message) {
        m_nothing_to_print = nothingToPrintReason(message);
        updateBusy();
    });
    ui.legendLabel->setText(swatch(QStringLiteral("#3a6ff0"), tr("below the threshold (fluid)")) + QStringLiteral("<br>") +
                            swatch(QStringLiteral("#f0a040"), tr("will print (largest piece)")) + QStringLiteral("<br>") +
                            swatch(QStringLiteral("#a03030"), tr("above the threshold, left out")));

    ui.smoothingCombo->addItem(tr("Laplacian"), static_cast<int>(fp::SmoothingMethod::Laplacian));
    ui.smoothingCombo->addItem(tr("Taubin"), static_cast<int>(fp::SmoothingMethod::Taubin));
    ui.smoothingCombo->addItem(tr("None"), static_cast<int>(fp::SmoothingMethod::None));
    ui.connectivityCombo->addItem(tr("6 (faces)"), static_cast<int>(fp::Connectivity::Six));
    ui.connectivityCombo->addItem(tr("18 (faces, edges)"), static_cast<int>(fp::Connectivity::Eighteen));
    ui.connectivityCombo->addItem(tr("26 (faces, edges, corners)"), static_cast<int>(fp::Connectivity::TwentySix));
    ui.smoothingCombo->setCurrentIndex(ui.smoothingCombo->findData(static_cast<int>(m_settings.smoothing_method)));
    ui.iterationsSpin->setValue(m_settings.smoothing_iterations);
    ui.connectivityCombo->setCurrentIndex(ui.connectivityCombo->findData(static_cast<int>(m_settings.connectivity)));
    saveSurfaceSettings();  // into the document
    connect(ui.smoothingCombo, &QComboBox::activated, this, &MainWindow::onSmoothingMethodChosen);
    connect(ui.iterationsSpin, &QSpinBox::valueChanged, this, &MainWindow::saveSurfaceSettings);
    connect(ui.connectivityCombo, &QComboBox::currentIndexChanged, this, &MainWindow::saveSurfaceSettings);

    connect(ui.exportButton, &QPushButton::clicked, this, &MainWindow::startExport);
    connect(ui.exportAction, &QAction::triggered, this, &MainWindow::startExport);
    connect(ui.cancelButton, &QPushButton::clicked, m_exporter, &ExportController::cancel);
    connect(m_exporter, &ExportController::progressed, ui.stageProgress, &StageProgressWidget::setProgress);
    connect(m_exporter, &ExportController::finished, this, &MainWindow::onExportFinished);
    connect(m_exporter, &ExportController::writeFailed, this, &MainWindow::onWriteFailed);
    connect(m_exporter, &ExportController::failed, this, [this](const QString& message) {
        updateBusy();
        m_ui->stageProgress->reset();
        const UserMessage m = exportFailedMessage(message);
        showMessage(m.text);
        m_dialogs->showError(this, m);
        meshView()->setPlaceholderText(tr("Press Export to see the print here"));
        emit exportFailed(message);
    });
    connect(m_exporter, &ExportController::cancelled, this, [this] {
        updateBusy();
        m_ui->stageProgress->reset();
        showMessage(tr("Export cancelled; no file was written."));
        meshView()->setPlaceholderText(tr("Press Export to see the print here"));
        emit exportCancelled();
    });
}

void MainWindow::setUpStatusBar()
{
    m_voxel_label = new ElidedLabel(this);
    m_voxel_label->setObjectName(QStringLiteral("voxelLabel"));
    m_voxel_label->setAccessibleName(tr("Voxel read-out"));
    m_message_label = new ElidedLabel(this);
    m_message_label->setObjectName(QStringLiteral("messageLabel"));
    m_message_label->setAccessibleName(tr("Last message"));
    m_message_label->setAlignment(Qt::AlignRight | Qt::AlignVCenter);
    m_load_progress = new QProgressBar(this);
    m_load_progress->setRange(0, 1000);
    m_load_progress->setMaximumWidth(180);
    m_load_progress->setFormat(tr("Reading %p%"));
    m_load_progress->hide();
    statusBar()->addWidget(m_voxel_label, 3);
    statusBar()->addPermanentWidget(m_message_label, 2);
    statusBar()->addPermanentWidget(m_load_progress);
    connect(m_preview, &PrintMaskPreview::statusChanged, m_ui->printSummaryLabel, &QLabel::setText);
    connect(m_load_task, &BackgroundTask::progressed, this,
            [this](const QString&, double f) { m_load_progress->setValue(static_cast<int>(f * 1000)); });
}

void MainWindow::setUpMenus()
{
    connect(m_ui->openAction, &QAction::triggered, this, &MainWindow::chooseFile);
    connect(m_ui->openFolderAction, &QAction::triggered, this, &MainWindow::chooseScanFolder);
    connect(m_ui->exportFolderAction, &QAction::triggered, this, &MainWindow::chooseExportFolder);
    connect(m_ui->chooseFolderButton, &QPushButton::clicked, this, &MainWindow::chooseExportFolder);
    m_ui->exportFolderLabel->setElideMiddle(true);
    connect(m_ui->openFolderButton, &QPushButton::clicked, this, [this] {
        QDesktopServices::openUrl(QUrl::fromLocalFile(m_last_export_folder));
    });
    connect(m_ui->quitAction, &QAction::triggered, this, &QWidget::close);
    connect(m_ui->howToAction, &QAction::triggered, this, [this] { showHowToPrint(this); });
    connect(m_ui->aboutAction, &QAction::triggered, this, [this] { showAbout(this); });
    connect(m_ui->aboutQtAction, &QAction::triggered, qApp, &QApplication::aboutQt);
    updateRecentMenu();

    connect(m_load_task, &BackgroundTask::succeeded, this, [this] {
        const std::shared_ptr<LoadResult> result = std::exchange(m_load_result, nullptr);
        onVolumeRead(m_loading_path, result->volume, result->key);
    });
    connect(m_load_task, &BackgroundTask::failed, this, [this](const QString& message, bool) {
        const QString path = m_loading_path;
        const UserMessage m = openFailedMessage(
            path, message, m_document->hasVolume() ? QFileInfo(m_document->path()).fileName() : QString());
        showMessage(tr("Could not open %1").arg(QFileInfo(path).fileName()));
        m_dialogs->showError(this, m);
        emit loadFailed(path, message);
    });
    connect(m_load_task, &BackgroundTask::ended, this, [this] {
        m_load_progress->hide();
        updateBusy();
        if (!m_queued_path.isEmpty()) openFile(std::exchange(m_queued_path, QString()));
    });
}

// The side panel is as wide as its widest row needs (German labels are longer), so nothing in it is cut; it
// scrolls vertically. Called once every group is in it.
void MainWindow::fitSidePanel()
{
    Ui::MainWindow& ui = *m_ui;
    const int needed = ui.sidePanel->minimumSizeHint().width() +
                       ui.sidePanelScroll->verticalScrollBar()->sizeHint().width() + 2 * ui.sidePanelScroll->frameWidth();
    ui.sidePanelScroll->setMinimumWidth(std::max(ui.sidePanelScroll->minimumWidth(), needed));
    ui.sidePanelScroll->setMaximumWidth(std::max(ui.sidePanelScroll->maximumWidth(), needed));
    if (auto* column = findChild<QWidget*>(QStringLiteral("sideColumn"))) {  // the panel with Export under it
        column->setMinimumWidth(ui.sidePanelScroll->minimumWidth());
        column->setMaximumWidth(ui.sidePanelScroll->maximumWidth());
    }
}

// The crop box and scissors: the panel under the surface settings, the views' overlay, Edit → Undo / Redo.
void MainWindow::setUpPrintPreparation()
{
    m_region_editor = new RegionEditor(m_document, this);
    m_prep_panel = new PrintPrepPanel(m_region_editor, this);
    QWidget* anchor = m_ui->surfaceGroup;
    if (auto* box = qobject_cast<QBoxLayout*>(anchor->parentWidget()->layout()))
        box->insertWidget(box->indexOf(anchor) + 1, m_prep_panel);
    else
        anchor->parentWidget()->layout()->addWidget(m_prep_panel);
    for (SliceAxis a : {SliceAxis::Axial, SliceAxis::Coronal, SliceAxis::Sagittal})
        sliceView(a)->setRegionEditor(m_region_editor);
    auto* edit = new QMenu(tr("&Edit"), this);
    edit->setObjectName(QStringLiteral("editMenu"));
    QAction* undo = m_region_editor->undoStack()->createUndoAction(edit, tr("&Undo"));
    undo->setShortcuts(QKeySequence::Undo);
    QAction* redo = m_region_editor->undoStack()->createRedoAction(edit, tr("&Redo"));
    redo->setShortcuts({QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Z), QKeySequence(Qt::CTRL | Qt::Key_Y)});
    edit->addAction(undo);
    edit->addAction(redo);
    menuBar()->insertMenu(m_ui->viewMenu->menuAction(), edit);

    // "Before you print" under the preparation panel; the file format next to Export.
    auto* check = new PrintCheck(m_document, m_exporter->extractors(), this);
    m_exporter->setPrintCheck(check);
    auto* check_panel = new PrintCheckPanel(m_document, check, m_exporter, this);
    m_automatic_check = new AutomaticPrintCheck(m_document, check, m_exporter, this);
    m_automatic_check->setEnabled(m_settings.automatic_check);
    check_panel->setAutomatic(m_automatic_check);
    connect(m_automatic_check, &AutomaticPrintCheck::enabledChanged, this, [this](bool enabled) {
        m_settings.automatic_check = enabled;
        m_settings.save();
    });
    auto* side = static_cast<QBoxLayout*>(m_ui->sidePanel->layout());
    side->insertWidget(side->indexOf(m_prep_panel) + 1, check_panel);
    connect(check, &PrintCheck::finished, this, [this, check] {  // the checked print in the 3D preview
        const std::shared_ptr<const CheckedPrint> result = check->result();
        m_exported_with = ExportedWith{result->volume_generation, result->options};
        m_document->setMesh(std::shared_ptr<const fp::TriangleMesh>(result, &result->print.mesh));
        m_ui->previewTitle->setToolTip(tr("Checked, not saved yet"));
        updatePreviewStale();
    });
    auto* format = new ExportFormatCombo(m_exporter, this);
    format->setMinimumHeight(m_ui->exportButton->minimumHeight());
    connect(format, &ExportFormatCombo::formatChosen, this, &MainWindow::updateBusy);
    // The format and Export (and why Export is off) stay in view under the scrolling side panel: at 1024×700 the
    // panel is taller than the window, and Export must not be below the fold.
    side->removeWidget(m_ui->exportButton);
    side->removeWidget(m_ui->exportReasonLabel);
    new WheelGuard(m_ui->sidePanelScroll);
    auto* column = new QWidget(m_ui->sidePanelScroll->parentWidget());
    column->setObjectName(QStringLiteral("sideColumn"));
    auto* column_layout = new QVBoxLayout(column);
    column_layout->setContentsMargins(0, 0, 0, 0);
    if (QLayout* outer = m_ui->sidePanelScroll->parentWidget()->layout())
        delete outer->replaceWidget(m_ui->sidePanelScroll, column);
    column_layout->addWidget(m_ui->sidePanelScroll, 1);
    auto* row = new QHBoxLayout;
    row->addWidget(format);
    row->addWidget(m_ui->exportButton, 1);
    column_layout->addLayout(row);
    column_layout->addWidget(m_ui->exportReasonLabel);
    auto* export_3mf = new QAction(tr("Export &3MF"), this);
    export_3mf->setObjectName(QStringLiteral("export3mfAction"));
    m_ui->fileMenu->insertAction(m_ui->exportFolderAction, export_3mf);
    connect(export_3mf, &QAction::triggered, this, [this, format] {
        format->choose(ExportFormat::Threemf);
        startExport();
    });
    connect(m_document, &ScanDocument::baseCutChanged, this, [this] {
        updatePreviewStale();
        m_remember_timer->start();
    });
    connect(m_document, &ScanDocument::printSizeChanged, this, &MainWindow::updatePreviewStale);
}

// The 4D frame and the speckle filter: the panel above the threshold; the views follow the voxels it installs.
void MainWindow::setUpScanPanel()
{
    m_voxel_source = new VoxelSource(m_document, this);
    m_scan_panel = new ScanPanel(m_voxel_source, this);
    QWidget* anchor = m_ui->thresholdGroup;
    if (auto* box = qobject_cast<QBoxLayout*>(anchor->parentWidget()->layout()))
        box->insertWidget(box->indexOf(anchor), m_scan_panel);
    connect(m_document, &ScanDocument::voxelsChanged, this, [this] {
        m_ui->histogram->setHistogram(m_document->histogram(), m_document->suggestedThreshold());
        m_ui->histogram->setThreshold(m_document->threshold());
        m_nothing_to_print.clear();
        refreshVoxelInfo();
        updatePreviewStale();
        showMessage(m_scan_panel->shownText());
        m_remember_timer->start();
    });
    connect(m_voxel_source, &VoxelSource::aboutToReplaceScan, this, [this] {
        if (m_remember_timer->isActive()) rememberChoices();  // the last choice for the series opened
        m_remember_timer->stop();
        m_scan_key.clear();  // what is remembered is for the series opened (the one shown when it is opened again)
    });
    connect(m_voxel_source, &VoxelSource::scanReplaced, this, [this] { showMessage(m_scan_panel->shownText()); });
    connect(m_voxel_source, &VoxelSource::busyChanged, this, &MainWindow::updateBusy);
    connect(m_voxel_source, &VoxelSource::failed, this, [this](const QString& message) {
        showMessage(tr("The scan could not be filtered or read again: %1").arg(message));
    });
}

void MainWindow::showMessage(const QString& text) { m_message_label->setFullText(text); }

void MainWindow::chooseFile()
{
    const QString filter = tr("Volumes (%1);;All files (*)").arg(QString::fromLatin1(fp::volumeFilePatterns()));
    const QString start = m_settings.last_folder.isEmpty() ? QDir::homePath() : m_settings.last_folder;
    const QString path = m_dialogs->askOpenFile(this, tr("Open scan"), start, filter);
    if (!path.isEmpty()) openFile(path);
}

void MainWindow::chooseScanFolder()
{
    const QString start = m_settings.last_folder.isEmpty() ? QDir::homePath() : m_settings.last_folder;
    const QString folder = m_dialogs->askFolder(this, tr("Open a DICOM series folder"), start);
    if (!folder.isEmpty()) openFile(folder);
}

void MainWindow::chooseExportFolder()
{
    const QString folder = m_dialogs->askFolder(this, tr("Choose the folder for STL files"), m_exporter->folder());
    if (folder.isEmpty()) return;
    m_settings.export_folder = folder;
    m_settings.save();
    m_exporter->setFolder(folder);
    showExportFolder();
}

void MainWindow::showExportFolder()
{
    const QString folder = QDir::toNativeSeparators(m_exporter->folder());
    m_ui->exportFolderLabel->setFullText(tr("Saves to %1").arg(folder));
    m_ui->exportFolderLabel->setAccessibleName(tr("Export folder: %1").arg(folder));
}

void MainWindow::openFile(const QString& path)
{
    if (m_load_task->running()) {  // the newest request wins
        m_queued_path = path;
        m_load_task->cancel();
        return;
    }
    m_loading_path = path;
    m_load_result = std::make_shared<LoadResult>();
    auto result = m_load_result;
    showMessage(tr("Opening %1…").arg(QFileInfo(path).fileName()));
    m_load_progress->setValue(0);
    m_load_progress->show();
    const std::string file = QFile::encodeName(path).toStdString();
    m_load_task->start([result, file](const fp::Progress& progress) {
        result->volume = std::make_shared<const fp::Volume>(fp::readVolume(file, {}, progress));
        result->key = scanContentKey(*result->volume);
    });
    updateBusy();
}

void MainWindow::onVolumeRead(const QString& path, std::shared_ptr<const fp::Volume> volume, const QString& key)
{
    if (m_remember_timer->isActive()) {  // the previous scan's last choice
        m_remember_timer->stop();
        rememberChoices();
    }
    m_scan_key.clear();  // setVolume() resets the threshold: not a choice to remember
    m_exported_with.reset();
    m_document->setVolume(path, std::move(volume));
    m_scan_key = key;
    applyRememberedChoices();
    m_remember_timer->stop();
    m_settings.addRecentFile(QFileInfo(path).absoluteFilePath());
    m_settings.last_folder = QFileInfo(path).absolutePath();
    m_settings.save();
    updateRecentMenu();
    showMessage(tr("Opened %1").arg(QFileInfo(path).fileName()));
    emit volumeLoaded(path);
}

void MainWindow::applyRememberedChoices()
{
    if (const auto cut = recallBaseCut(m_scan_key)) m_document->setBaseCut(*cut);
    const std::optional<ScanChoices> choices = recallScanChoices(m_scan_key);
    if (!choices) return;
    Ui::MainWindow& ui = *m_ui;
    {
        const QSignalBlocker block_method(ui.smoothingCombo), block_iterations(ui.iterationsSpin),
            block_connectivity(ui.connectivityCombo);
        ui.smoothingCombo->setCurrentIndex(ui.smoothingCombo->findData(static_cast<int>(choices->smoothing_method)));
        ui.iterationsSpin->setValue(choices->smoothing_iterations);
        ui.connectivityCombo->setCurrentIndex(ui.connectivityCombo->findData(static_cast<int>(choices->connectivity)));
    }
    saveSurfaceSettings();
    m_document->setThreshold(choices->threshold);
    m_voxel_source->setFilter(choices->speckle_filter);
}

void MainWindow::rememberChoices()
{
    if (m_scan_key.isEmpty() || !m_document->hasVolume()) return;
    ScanChoices c;
    c.threshold = m_document->threshold();
    c.connectivity = m_document->connectivity();
    c.smoothing_method = m_document->smoothing().method;
    c.smoothing_iterations = m_document->smoothing().iterations;
    c.speckle_filter = m_document->speckleFilter();
    rememberScanChoices(m_scan_key, c);
    rememberBaseCut(m_scan_key, m_document->baseCut());
}

bool MainWindow::previewOutOfDate() const
{
    return m_exported_with && m_document->mesh() &&
           (m_exported_with->volume_generation != m_document->volumeGeneration() ||
            !samePrint(m_exported_with->options, m_document->pipelineOptions()));
}

void MainWindow::updatePreviewStale()
{
    const bool stale = previewOutOfDate();
    m_ui->previewStaleLabel->setText(tr("Out of date — export again: the settings changed since this print was made."));
    m_ui->previewStaleLabel->setVisible(stale);
    m_ui->previewTitle->setText(viewTitle(kPreviewColour, stale ? tr("3D preview (out of date)") : tr("3D preview")));
}

void MainWindow::onVolumeChanged()
{
    const auto volume = m_document->volume();
    if (!volume) {
        m_ui->histogram->clear();
        m_voxel_label->setFullText(tr("Open a scan: File → Open, drop a file on this window, or name it on the command line."));
        setWindowTitle(tr("FetalPrint"));
        return;
    }
    setWindowTitle(tr("%1 — FetalPrint").arg(QFileInfo(m_document->path()).fileName()));
    m_ui->histogram->setHistogram(m_document->histogram(), m_document->suggestedThreshold());
    m_ui->histogram->setThreshold(m_document->threshold());
    const std::pair<SliceAxis, QSlider*> sliders[] = {{SliceAxis::Axial, m_ui->axialSlider},
                                                      {SliceAxis::Coronal, m_ui->coronalSlider},
                                                      {SliceAxis::Sagittal, m_ui->sagittalSlider}};
    for (const auto& [axis, slider] : sliders) {
        const QSignalBlocker block(slider);
        slider->setRange(0, m_document->sliceCount(axis) - 1);
    }
    meshView()->setPlaceholderText(tr("Press Export to see the print here"));
    m_ui->previewTitle->setText(viewTitle(kPreviewColour, tr("3D preview")));
    m_ui->previewTitle->setToolTip({});
    m_ui->previewStaleLabel->hide();
    m_ui->openFolderButton->hide();
    m_nothing_to_print.clear();
    m_ui->resultLabel->clear();
    m_ui->stageProgress->reset();
    onCursorChanged();
    updateBusy();
}

void MainWindow::onCursorChanged()
{
    const std::tuple<SliceAxis, QSlider*, QLabel*, const char*> views[] = {
        {SliceAxis::Axial, m_ui->axialSlider, m_ui->axialTitle, "z"},
        {SliceAxis::Coronal, m_ui->coronalSlider, m_ui->coronalTitle, "y"},
        {SliceAxis::Sagittal, m_ui->sagittalSlider, m_ui->sagittalTitle, "x"}};
    for (const auto& [axis, slider, title, letter] : views) {
        const QSignalBlocker block(slider);
        slider->setValue(m_document->slice(axis));
        const QString text = m_document->hasVolume() ? tr("%1 · %2 = %3 (0–%4)")
                                                           .arg(sliceAxisName(axis), QLatin1String(letter))
                                                           .arg(m_document->slice(axis))
                                                           .arg(m_document->sliceCount(axis) - 1)
                                                     : sliceAxisName(axis);
        title->setText(viewTitle(sliceAxisColour(axis), text));
    }
    showVoxelInfo(std::nullopt);
}

void MainWindow::refreshVoxelInfo() { showVoxelInfo(m_hovered); }

void MainWindow::showVoxelInfo(std::optional<Voxel> voxel)
{
    const auto volume = m_document->volume();
    if (!volume) return;
    const bool at_cursor = !voxel;
    const Voxel v = voxel.value_or(m_document->cursor());
    const auto mm = volume->toPhysical(v[0], v[1], v[2]);
    const int value = volume->at(v[0], v[1], v[2]);
    QString text = tr("%1 (%2, %3, %4)  %5, %6, %7 mm  intensity %8")
                       .arg(at_cursor ? tr("Crosshair") : tr("Mouse"))
                       .arg(v[0]).arg(v[1]).arg(v[2])
                       .arg(mm[0], 0, 'f', 1).arg(mm[1], 0, 'f', 1).arg(mm[2], 0, 'f', 1)
                       .arg(value);
    if (!volume->mapping.identity())
        text += tr(" (file value %1)").arg(volume->mapping.toSource(value), 0, 'g', 6);
    text += value < m_document->threshold() ? tr(" < threshold") : tr(" ≥ threshold");
    m_voxel_label->setFullText(text);
}

void MainWindow::onSmoothingMethodChosen()
{
    const auto method = static_cast<fp::SmoothingMethod>(m_ui->smoothingCombo->currentData().toInt());
    const QSignalBlocker block(m_ui->iterationsSpin);
    m_ui->iterationsSpin->setValue(fp::defaultSmoothing(method).iterations);
    saveSurfaceSettings();
}

void MainWindow::saveSurfaceSettings()
{
    const auto method = static_cast<fp::SmoothingMethod>(m_ui->smoothingCombo->currentData().toInt());
    fp::SmoothingOptions smoothing = fp::defaultSmoothing(method);
    smoothing.iterations = m_ui->iterationsSpin->value();
    m_ui->iterationsSpin->setEnabled(method != fp::SmoothingMethod::None);
    m_document->setSmoothing(smoothing);
    m_document->setConnectivity(static_cast<fp::Connectivity>(m_ui->connectivityCombo->currentData().toInt()));
    m_settings.smoothing_method = method;
    m_settings.smoothing_iterations = smoothing.iterations;
    m_settings.connectivity = m_document->connectivity();
    m_settings.save();
}

void MainWindow::updateRecentMenu()
{
    QMenu* menu = m_ui->recentMenu;
    menu->clear();
    for (const QString& path : m_settings.recent_files) {
        QAction* action = menu->addAction(QFileInfo(path).fileName());
        action->setToolTip(QDir::toNativeSeparators(path));
        action->setStatusTip(QDir::toNativeSeparators(path));
        connect(action, &QAction::triggered, this, [this, path] { openFile(path); });
    }
    if (!m_settings.recent_files.isEmpty()) {
        menu->addSeparator();
        connect(menu->addAction(tr("Clear List")), &QAction::triggered, this, [this] {
            m_settings.recent_files.clear();
            m_settings.save();
            updateRecentMenu();
        });
    }
    menu->setEnabled(!m_settings.recent_files.isEmpty());
}

void MainWindow::updateBusy()
{
    const bool exporting = m_exporter->running();
    const QString blocked = exportBlockedReason();
    const bool can_export = blocked.isEmpty();
    m_ui->exportButton->setEnabled(can_export);
    m_ui->exportAction->setEnabled(can_export);
    const bool threemf = m_exporter->format() == ExportFormat::Threemf;
    m_ui->exportButton->setToolTip(can_export ? (threemf ? tr("Build the print and save it as a 3MF file (Ctrl+E)")
                                                         : tr("Build the print and save it as an STL file (Ctrl+E)"))
                                              : blocked);
    m_ui->exportReasonLabel->setText(blocked);
    m_ui->exportReasonLabel->setVisible(!blocked.isEmpty() && !exporting);
    m_ui->cancelButton->setEnabled(exporting);
    m_ui->openAction->setEnabled(!exporting);
    m_ui->openFolderAction->setEnabled(!exporting);
    m_ui->exportFolderAction->setEnabled(!exporting);
    m_ui->chooseFolderButton->setEnabled(!exporting);
    showExportFolder();
    m_ui->recentMenu->setEnabled(!exporting && !m_settings.recent_files.isEmpty());
    m_ui->surfaceGroup->setEnabled(!exporting);
    m_ui->exportButton->setText(exporting ? tr("Exporting…") : threemf ? tr("Export 3MF") : tr("Export STL"));
}

QString MainWindow::exportBlockedReason() const
{
    if (m_exporter->running()) return tr("An export is running.");
    if (m_load_task->running()) return tr("Wait until the scan is open.");
    if (m_voxel_source->busy()) return tr("Wait until the scan is updated.");
    if (!m_document->hasVolume()) return tr("Open a scan first (File → Open).");
    if (!m_nothing_to_print.isEmpty()) return tr("Nothing would print: %1").arg(m_nothing_to_print);
    return {};
}

void MainWindow::startExport()
{
    if (!exportBlockedReason().isEmpty()) return;
    m_ui->sidePanelScroll->ensureWidgetVisible(m_ui->progressGroup, 0, 0);  // the stages and Cancel in view
    m_ui->stageProgress->reset();
    m_ui->resultLabel->clear();
    m_ui->openFolderButton->hide();
    m_ui->progressGroup->setTitle(tr("Export progress"));
    const QString folder = m_exporter->folder();
    const QString problem = folderProblem(folder);
    const fp::PipelineOptions options = m_document->pipelineOptions();
    if (!problem.isEmpty()) {
        const QString start = m_settings.export_folder.isEmpty()
                                  ? (m_settings.last_folder.isEmpty() ? QDir::homePath() : m_settings.last_folder)
                                  : m_settings.export_folder;
        const QString path = m_dialogs->askSaveAs(
            this, problem, QDir(start).filePath(exportFileBase(m_document->path()) + exportExtension(m_exporter->format())));
        if (path.isEmpty()) {
            showMessage(tr("Export not started: no folder chosen."));
            return;
        }
        // The folder chosen instead is where later exports go.
        m_settings.export_folder = QFileInfo(path).absolutePath();
        m_settings.save();
        m_exporter->setFolder(m_settings.export_folder);
        m_exporter->start(path);
    } else {
        m_exporter->start();
    }
    m_exporting_with = ExportedWith{m_document->volumeGeneration(), options};
    showMessage(tr("Exporting…"));
    meshView()->setPlaceholderText(tr("Building the print…"));
    updateBusy();
}

void MainWindow::onWriteFailed(const QString& path, const QString& message)
{
    const QString suggested = QDir(m_settings.last_folder.isEmpty() ? QDir::homePath() : m_settings.last_folder)
                                  .filePath(QFileInfo(path).fileName());
    QString reason = folderProblem(QFileInfo(path).absolutePath());
    if (reason.isEmpty()) reason = tr("The STL could not be saved as %1.").arg(QDir::toNativeSeparators(path));
    const QString chosen = m_dialogs->askSaveAs(this, reason, suggested);
    if (chosen.isEmpty()) {
        updateBusy();
        m_ui->stageProgress->reset();
        showMessage(tr("Export not saved: %1").arg(message));
        meshView()->setPlaceholderText(tr("Press Export to see the print here"));
        emit exportFailed(message);
        return;
    }
    m_exporter->retryWrite(chosen);
    updateBusy();
}

void MainWindow::onExportFinished(const ExportOutcome& outcome)
{
    updateBusy();
    m_ui->stageProgress->setFinished(outcome.timings);
    m_exported_with = std::exchange(m_exporting_with, std::nullopt);
    m_document->setMesh(outcome.mesh);
    updatePreviewStale();
    m_ui->previewTitle->setToolTip(QDir::toNativeSeparators(outcome.path));
    m_ui->progressGroup->setToolTip(tr("Surface made by %1").arg(outcome.extractorName()));
    const QFileInfo file(outcome.path);
    m_last_export_folder = file.absolutePath();
    m_ui->resultLabel->setText(tr("Saved %1\nPrint size %2\nPassed the print check.").arg(file.fileName(), outcome.printSize()));
    m_ui->resultLabel->setToolTip(QDir::toNativeSeparators(outcome.path));
    m_ui->openFolderButton->show();
    showMessage(tr("Saved %1 (%2); it passed the print check.").arg(file.fileName(), outcome.printSize()));
    m_dialogs->showResult(this, exportSucceededMessage(outcome));
    emit exportFinished(outcome.path);
}

void MainWindow::dragEnterEvent(QDragEnterEvent* event)
{
    const QList<QUrl> urls = event->mimeData()->urls();
    if (!urls.isEmpty() && urls.front().isLocalFile()) event->acceptProposedAction();
}

void MainWindow::dropEvent(QDropEvent* event)
{
    const QList<QUrl> urls = event->mimeData()->urls();
    if (urls.isEmpty() || !urls.front().isLocalFile()) return;
    event->acceptProposedAction();
    openFile(urls.front().toLocalFile());
}

void MainWindow::closeEvent(QCloseEvent* event)
{
    if (m_exporter->running() &&
        !m_dialogs->confirm(this, tr("Quit during the export?"),
                            tr("An export is running. If you quit now, no STL is saved."), tr("&Quit Anyway"))) {
        event->ignore();
        return;
    }
    m_exporter->cancel();
    m_load_task->cancel();
    if (m_remember_timer->isActive()) {
        m_remember_timer->stop();
        rememberChoices();
    }
    m_settings.save();
    QSettings().setValue(kGeometryKey, saveGeometry());
    QMainWindow::closeEvent(event);
}

}  // namespace fp::app
