#pragma once
// The main window, the controller between the document and the widgets: the four-up views (ui/main_window.ui),
// the threshold and surface settings, opening (menu, recent files, drag and drop, command line) with the read
// off the GUI thread, and the export with its per-stage progress, Cancel and result.
#include <QMainWindow>

#include <memory>
#include <optional>

#include "app/app_settings.h"
#include "app/background_task.h"
#include "app/scan_document.h"

class QLabel;
class QProgressBar;

namespace Ui {
class MainWindow;
}

namespace fp::app {

class ExportController;
struct ExportOutcome;
class MeshView;
class PrintMaskPreview;
class PrintPrepPanel;
class RegionEditor;
class SliceView;
class UserDialogs;
class VolumeTextures;

class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    explicit MainWindow(QWidget* parent = nullptr);
    ~MainWindow() override;

    /// Opens a volume file as File → Open, a recent file, a drop or the command line do: read on a worker
    /// thread; on failure an error dialog, and the previous volume stays loaded.
    void openFile(const QString& path);
    /// Presses Export.
    void startExport();
    /// Replaces the dialogs (tests answer them without a modal loop).
    void setDialogs(std::unique_ptr<UserDialogs> dialogs);

    ScanDocument* document() const { return m_document; }
    SliceView* sliceView(SliceAxis axis) const;
    MeshView* meshView() const;
    ExportController* exporter() const { return m_exporter; }
    PrintMaskPreview* printMaskPreview() const { return m_preview; }
    RegionEditor* regionEditor() const { return m_region_editor; }
    PrintPrepPanel* printPrepPanel() const { return m_prep_panel; }
    const VolumeTextures& textures() const { return *m_textures; }
    bool loading() const { return m_load_task->running(); }

signals:
    void volumeLoaded(const QString& path);
    void loadFailed(const QString& path, const QString& message);
    void exportFinished(const QString& stl_path);
    void exportFailed(const QString& message);
    void exportCancelled();

protected:
    void dragEnterEvent(QDragEnterEvent* event) override;
    void dropEvent(QDropEvent* event) override;
    void closeEvent(QCloseEvent* event) override;
    void resizeEvent(QResizeEvent* event) override;

private:
    void setUpViews();
    void setUpSidePanel();
    void setUpStatusBar();
    void setUpMenus();
    void setUpPrintPreparation();
    /// The status bar's message (right side; the left shows the voxel under the mouse).
    void showMessage(const QString& text);
    void chooseFile();
    void onVolumeRead(const QString& path, std::shared_ptr<const fp::Volume> volume);
    void onVolumeChanged();
    void onCursorChanged();
    void showVoxelInfo(std::optional<Voxel> voxel);
    void onSmoothingMethodChosen();
    void saveSurfaceSettings();
    void updateRecentMenu();
    void updateBusy();
    void onExportFinished(const ExportOutcome& outcome);
    void onWriteFailed(const QString& path, const QString& message);

    std::unique_ptr<Ui::MainWindow> m_ui;
    ScanDocument* m_document;
    std::shared_ptr<VolumeTextures> m_textures;
    PrintMaskPreview* m_preview;
    ExportController* m_exporter;
    BackgroundTask* m_load_task;
    std::shared_ptr<std::shared_ptr<const fp::Volume>> m_load_result;
    QString m_loading_path;
    QString m_queued_path;
    std::unique_ptr<UserDialogs> m_dialogs;
    AppSettings m_settings;
    QLabel* m_voxel_label = nullptr;
    QLabel* m_message_label = nullptr;
    QString m_message;
    QProgressBar* m_load_progress = nullptr;
    RegionEditor* m_region_editor = nullptr;
    PrintPrepPanel* m_prep_panel = nullptr;
};

}  // namespace fp::app
