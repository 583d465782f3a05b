#include "app/main_window.h"

#include <QCloseEvent>
#include <QResizeEvent>
#include <QDir>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QLabel>
#include <QMenuBar>
#include <QMimeData>
#include <QProgressBar>
#include <QStatusBar>

#include "app/export_controller.h"
#include "app/export_naming.h"
#include "app/print_mask_preview.h"
#include "app/print_prep_panel.h"
#include "app/region_editor.h"
#include "app/user_dialogs.h"
#include "app/volume_textures.h"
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

}  // namespace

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
    setUpViews();
    setUpSidePanel();
    setUpStatusBar();
    setUpMenus();
    setUpPrintPreparation();
    onVolumeChanged();
    updateBusy();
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
        connect(view, &SliceView::hovered, this, &MainWindow::showVoxelInfo);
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
        showMessage(tr("Export failed: %1").arg(message));
        m_dialogs->showError(this, tr("Export failed"), tr("No STL was written.\n\n%1").arg(message));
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
    m_voxel_label = new QLabel(this);
    m_voxel_label->setObjectName(QStringLiteral("voxelLabel"));
    m_message_label = new QLabel(this);
    m_message_label->setObjectName(QStringLiteral("messageLabel"));
    m_load_progress = new QProgressBar(this);
    m_load_progress->setRange(0, 1000);
    m_load_progress->setMaximumWidth(180);
    m_load_progress->setFormat(tr("Reading %p%"));
    m_load_progress->hide();
    statusBar()->addWidget(m_voxel_label, 1);
    statusBar()->addPermanentWidget(m_message_label);
    statusBar()->addPermanentWidget(m_load_progress);
    connect(m_preview, &PrintMaskPreview::statusChanged, m_ui->printSummaryLabel, &QLabel::setText);
    connect(m_load_task, &BackgroundTask::progressed, this,
            [this](const QString&, double f) { m_load_progress->setValue(static_cast<int>(f * 1000)); });
}

void MainWindow::setUpMenus()
{
    connect(m_ui->openAction, &QAction::triggered, this, &MainWindow::chooseFile);
    connect(m_ui->quitAction, &QAction::triggered, this, &QWidget::close);
    updateRecentMenu();

    connect(m_load_task, &BackgroundTask::succeeded, this, [this] {
        onVolumeRead(m_loading_path, std::exchange(*m_load_result, nullptr));
    });
    connect(m_load_task, &BackgroundTask::failed, this, [this](const QString& message, bool) {
        const QString path = m_loading_path;
        showMessage(tr("Could not open %1").arg(QFileInfo(path).fileName()));
        QString text = tr("%1 could not be opened.\n\n%2").arg(QDir::toNativeSeparators(path), message);
        if (m_document->hasVolume())
            text += tr("\n\n%1 stays open.").arg(QFileInfo(m_document->path()).fileName());
        m_dialogs->showError(this, tr("Could not open scan"), text);
        emit loadFailed(path, message);
    });
    connect(m_load_task, &BackgroundTask::ended, this, [this] {
        m_load_progress->hide();
        updateBusy();
        if (!m_queued_path.isEmpty()) openFile(std::exchange(m_queued_path, QString()));
    });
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
}

void MainWindow::showMessage(const QString& text)
{
    m_message = text;
    m_message_label->setToolTip(text);
    // What the voxel read-out on the left leaves free; elided in the middle so the file name stays visible.
    const int width = std::max(200, statusBar()->width() - m_voxel_label->sizeHint().width() - 60);
    m_message_label->setText(m_message_label->fontMetrics().elidedText(text, Qt::ElideMiddle, width));
}

void MainWindow::resizeEvent(QResizeEvent* event)
{
    QMainWindow::resizeEvent(event);
    showMessage(m_message);
}

void MainWindow::chooseFile()
{
    const QString filter = tr("Volumes (%1);;All files (*)").arg(QString::fromLatin1(fp::volumeFilePatterns()));
    const QString start = m_settings.last_folder.isEmpty() ? QDir::homePath() : m_settings.last_folder;
    const QString path = QFileDialog::getOpenFileName(this, tr("Open scan"), start, filter);
    if (!path.isEmpty()) openFile(path);
}

void MainWindow::openFile(const QString& path)
{
    if (m_load_task->running()) {  // the newest request wins
        m_queued_path = path;
        m_load_task->cancel();
        return;
    }
    m_loading_path = path;
    m_load_result = std::make_shared<std::shared_ptr<const fp::Volume>>();
    auto result = m_load_result;
    showMessage(tr("Opening %1…").arg(QFileInfo(path).fileName()));
    m_load_progress->setValue(0);
    m_load_progress->show();
    const std::string file = QFile::encodeName(path).toStdString();
    m_load_task->start([result, file](const fp::Progress& progress) {
        *result = std::make_shared<const fp::Volume>(fp::readVolume(file, {}, progress));
    });
    updateBusy();
}

void MainWindow::onVolumeRead(const QString& path, std::shared_ptr<const fp::Volume> volume)
{
    m_document->setVolume(path, std::move(volume));
    m_settings.addRecentFile(QFileInfo(path).absoluteFilePath());
    m_settings.last_folder = QFileInfo(path).absolutePath();
    m_settings.save();
    updateRecentMenu();
    showMessage(tr("Opened %1").arg(QFileInfo(path).fileName()));
    emit volumeLoaded(path);
}

void MainWindow::onVolumeChanged()
{
    const auto volume = m_document->volume();
    if (!volume) {
        m_ui->histogram->clear();
        m_voxel_label->setText(tr("Open a scan: File → Open, drop a file on this window, or name it on the command line."));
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
    m_voxel_label->setText(text);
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
    const bool loading = m_load_task->running();
    const bool can_export = m_document->hasVolume() && !exporting && !loading;
    m_ui->exportButton->setEnabled(can_export);
    m_ui->exportAction->setEnabled(can_export);
    m_ui->cancelButton->setEnabled(exporting);
    m_ui->openAction->setEnabled(!exporting);
    m_ui->recentMenu->setEnabled(!exporting && !m_settings.recent_files.isEmpty());
    m_ui->surfaceGroup->setEnabled(!exporting);
    m_ui->exportButton->setText(exporting ? tr("Exporting…") : tr("Export STL"));
}

void MainWindow::startExport()
{
    if (!m_document->hasVolume() || m_exporter->running() || m_load_task->running()) return;
    m_ui->stageProgress->reset();
    m_ui->resultLabel->clear();
    m_ui->progressGroup->setTitle(tr("Export progress"));
    const QString folder = m_exporter->folder();
    if (!folderIsWritable(folder)) {
        const QString suggested = QDir(m_settings.last_folder.isEmpty() ? QDir::homePath() : m_settings.last_folder)
                                      .filePath(exportBaseName(m_document->path()) + QStringLiteral(".stl"));
        const QString path = m_dialogs->askSaveAs(
            this,
            tr("The STL cannot be saved next to the program: the folder %1 is not writable.")
                .arg(QDir::toNativeSeparators(folder)),
            suggested);
        if (path.isEmpty()) {
            showMessage(tr("Export not started: no writable folder chosen."));
            return;
        }
        m_exporter->start(path);
    } else {
        m_exporter->start();
    }
    showMessage(tr("Exporting…"));
    meshView()->setPlaceholderText(tr("Building the print…"));
    updateBusy();
}

void MainWindow::onWriteFailed(const QString& path, const QString& message)
{
    const QString suggested = QDir(m_settings.last_folder.isEmpty() ? QDir::homePath() : m_settings.last_folder)
                                  .filePath(QFileInfo(path).fileName());
    const QString chosen = m_dialogs->askSaveAs(
        this, tr("The STL could not be written to %1.\n\n%2").arg(QDir::toNativeSeparators(path), message), suggested);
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
    m_document->setMesh(outcome.mesh);
    m_ui->previewTitle->setText(viewTitle(kPreviewColour, tr("3D preview — %1").arg(QFileInfo(outcome.path).fileName())));
    m_ui->progressGroup->setTitle(tr("Export progress — surface by %1").arg(outcome.extractorName()));
    m_ui->resultLabel->setText(outcome.panelText());
    showMessage(outcome.statusLine());
    m_dialogs->showResult(this, tr("STL saved"), outcome.describe());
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
    m_exporter->cancel();
    m_load_task->cancel();
    m_settings.save();
    QMainWindow::closeEvent(event);
}

}  // namespace fp::app
